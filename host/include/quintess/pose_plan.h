// quintess — G1 patches of an animated mesh: plan once from the rest mesh, pose every frame.
//
// Like OpenSubdiv's refine-once, evaluate-stencils-per-frame split: PosePlan::create takes every
// discrete decision of the construction (topology, creases and sectors, tilted normals, spread
// fans, kinked creases; for the global construction also X vertices, scalar function degrees
// and the solve's structure) at the rest pose, and update() recomputes only the numbers of a
// pose. Nothing is decided again, so the patches move continuously with the vertices and cannot
// pop between frames.
//
//   Result<PosePlan> plan = PosePlan::create(rest, options);
//   PatchTable table = plan->restTable();             // indices and adjacency never change
//   for (each frame) plan->update(posedPositions, table);
//
// The local construction (G1Construction::Local) updates in O(1) work per face, on all cores,
// without allocating; the same passes run on the GPU (vk_pose.h). The global construction
// refactorises its solve per pose.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "quintess/g1_quintic.h"
#include "quintess/patch_table.h"
#include "quintess/status.h"

namespace quintess {

/// How the global construction solves each pose.
enum class PoseSolve : uint32_t {
    Refactorise = 0, ///< a numeric factorisation of the pose's system on the planned pattern
    Reuse = 1,       ///< the previous pose's factorisation as the preconditioner (refactorised
                     ///< when the refinement does not converge)
};

/// Options of PosePlan::create beyond the construction's own (G1Options).
struct PoseOptions {
    /// Threads of update() in all, the calling thread included (0: one per hardware thread).
    unsigned threads = 0;
    /// The global construction's per-pose solve.
    PoseSolve solve = PoseSolve::Reuse;
};

/// What one update measured.
struct PoseReport {
    /// Corners whose triangle faces away from their normal at this pose: the patch folds over
    /// there (the pose deforms a fan past what its planned normals allow).
    uint32_t foldedCorners = 0;
    /// The vertex of the first folded corner (meaningful when foldedCorners > 0).
    uint32_t firstFoldedVertex = 0;
    /// Global construction: iterations of the solve.
    uint32_t iterations = 0;
    /// Global construction: the solve's relative G1 residual.
    double g1Residual = 0.0;
    /// Global construction: whether the pose was factorised anew.
    bool refactorised = false;
};

/// The construction of an animated mesh, planned from its rest pose.
class PosePlan {
  public:
    /// Plans the construction of `rest` with `options` (G1Options::construction picks local or
    /// global). Errors as buildG1Patches. `report` receives the rest pose's build report.
    static Result<PosePlan> create(const TriangleMesh& rest, const G1Options& options = {},
                                   const PoseOptions& poseOptions = {}, G1BuildReport* report = nullptr);

    /// Plans move; they are not copied (a plan owns worker threads and scratch).
    PosePlan(PosePlan&&) noexcept;
    /// Plans move; they are not copied.
    PosePlan& operator=(PosePlan&&) noexcept;
    ~PosePlan();

    /// The construction planned (G1Options::construction).
    G1Construction construction() const;
    /// Vertices of the rest mesh: every pose has this many positions.
    uint32_t vertexCount() const;
    /// Triangles of the rest mesh: one patch each.
    uint32_t triangleCount() const;
    /// True when poses must supply their corner normals (the plan uses the mesh's file normals).
    bool needsNormals() const;

    /// The patches of the rest pose: every update writes into a copy of this table.
    const PatchTable& restTable() const;

    /// Checks that `pose` has the rest mesh's vertex count and triangles; the error names the
    /// first difference.
    Status matches(const TriangleMesh& pose) const;

    /// Poses the patches at `positions` (one per vertex): rewrites the control points and the
    /// source data (points, corner normals) of `table`, which must be a copy of restTable().
    /// `cornerNormals` (3 per triangle) are required when needsNormals(), ignored otherwise.
    /// Errors: wrong sizes, a non-finite position or normal (naming the vertex), a table that
    /// does not come from this plan, a global solve that fails. The local construction never
    /// allocates here. Folds are reported, not errors.
    Status update(std::span<const glm::dvec3> positions, PatchTable& table, PoseReport* report = nullptr);
    /// update() with the pose's corner normals (3 per triangle), for plans that needsNormals().
    Status update(std::span<const glm::dvec3> positions, std::span<const glm::dvec3> cornerNormals,
                  PatchTable& table, PoseReport* report = nullptr);

    /// Internal: the planned data (for the Vulkan compute construction).
    struct Impl;
    /// Internal: the planned data (for the Vulkan compute construction).
    const Impl& impl() const { return *impl_; }

  private:
    explicit PosePlan(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace quintess
