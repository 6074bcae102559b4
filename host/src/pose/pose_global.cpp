// The global construction of an animated mesh: buildG1Patches' stages with every decision taken
// at the rest pose.
//
// Normals, tangent directions and lengths come from the local construction's passes
// (g1_local_pose.cpp) over the same kind of plan, and the rest pose's X snaps are replayed on the
// directions (the same pairs made exactly opposite the same way, so mu = 0 holds exactly at every
// pose, and the X vertices and quadratic edges never change). Then, per
// pose: default points, scalar functions, equations (the same ones every pose), and the solve on
// the pattern analysed once (g1::PoseSolver): refactorised, or preconditioned by the previous
// pose's factorisation. The whole mesh is solved at once (the solve in parts would need its
// partition frozen as well).
#include <cstdio>

#include "g1/g1_internal.h"
#include "g1/g1_local.h"
#include "pose_internal.h"

namespace quintess::pose {

namespace {

constexpr double kMaxResidual = 1e-9;  // as buildG1Patches

class PlannedGlobal final : public GlobalPose {
  public:
    PlannedGlobal(const G1Options& options, const PoseOptions& poseOptions)
        : options_(options), solver_(poseOptions.solve == PoseSolve::Reuse) {
        options_.progress = nullptr;
    }

    Status plan(const TriangleMesh& rest, G1BuildReport* report);
    const PatchTable& restTable() const override { return rest_; }
    bool needsNormals() const override { return needsNormals_; }
    Status update(std::span<const glm::dvec3> positions, std::span<const glm::dvec3> cornerNormals,
                  PatchTable& table, PoseReport* report) override;

  private:
    Status pose(const glm::dvec3* cornerNormals, PatchTable& table, PoseReport* report, G1BuildReport* built);

    G1Options options_;
    g1::PoseSolver solver_;
    TriangleMesh mesh_;   ///< the rest mesh; its positions are the current pose's
    MeshTopology topo_;
    g1::Layout layout_;
    g1::LocalPlan plan_;
    g1::PoseScratch scratch_;
    g1::Tangents tangents_;
    PatchTable rest_;
    bool needsNormals_ = false, loop_ = false;
    std::vector<glm::dvec3> normals_;  ///< per corner, the pose's
};

Status PlannedGlobal::plan(const TriangleMesh& rest, G1BuildReport* report) {
    mesh_ = rest;
    Result<MeshTopology> topo = buildTopology(mesh_);
    if (!topo) return topo.error();
    topo_ = std::move(*topo);
    g1::PlanDecisions decisions;
    Result<g1::LocalPlan> plan = g1::planLocal(mesh_, topo_, options_, &decisions, &tangents_);
    if (!plan) return plan.error();
    plan_ = std::move(*plan);
    layout_ = g1::makeLayout(mesh_, topo_);
    g1::makeScratch(plan_, scratch_);
    loop_ = options_.normals == NormalMode::Loop;
    needsNormals_ = plan_.normals == g1::PoseNormals::Given && !loop_;
    // the table's indices and adjacency (the points are the pose's, below)
    G1BuildReport unused;
    const std::vector<glm::dvec3> zero(layout_.pointCount(), glm::dvec3(0.0));
    std::vector<glm::dvec3> normals(3 * mesh_.triangles.size(), glm::dvec3(0.0, 0.0, 1.0));
    rest_ = g1::patchTable(mesh_, topo_, layout_, plan_.crease, normals, zero, zero, unused);
    const glm::dvec3* given = nullptr;
    if (needsNormals_) {
        Result<std::vector<glm::dvec3>> file = computeCornerNormals(mesh_, topo_, NormalMode::File, plan_.crease);
        if (!file) return file.error();
        normals_ = std::move(*file);
        given = normals_.data();
    }
    G1BuildReport built;
    Status posed = pose(given, rest_, nullptr, &built);
    if (!posed) return posed;
    built.tiltedNormals = decisions.tiltedSectors;
    built.foldedVertices = uint32_t(decisions.foldedVertices.size());
    built.firstFoldedVertex = decisions.foldedVertices.empty() ? 0u : decisions.foldedVertices.front();
    built.spreadFans = tangents_.spreadFans;
    built.creaseKinks = decisions.kinkedVertices;
    if (report) *report = built;
    return {};
}

Status PlannedGlobal::update(std::span<const glm::dvec3> positions, std::span<const glm::dvec3> cornerNormals,
                             PatchTable& table, PoseReport* report) {
    std::copy(positions.begin(), positions.end(), mesh_.positions.begin());
    return pose(needsNormals_ ? cornerNormals.data() : nullptr, table, report, nullptr);
}

Status PlannedGlobal::pose(const glm::dvec3* cornerNormals, PatchTable& table, PoseReport* report,
                           G1BuildReport* built) {
    const glm::dvec3* positions = mesh_.positions.data();
    if (loop_) {
        Result<std::vector<glm::dvec3>> loop = computeCornerNormals(mesh_, topo_, NormalMode::Loop, plan_.crease);
        if (!loop) return loop.error();
        normals_ = std::move(*loop);
        cornerNormals = normals_.data();
    }
    g1::poseSectors(plan_, positions, cornerNormals, scratch_, 0, plan_.sectorCount);
    if (plan_.fitted) g1::poseVertexFit(plan_, positions, scratch_, 0, plan_.vertexCount);
    g1::poseEndDirections(plan_, positions, scratch_, 0, 2 * plan_.edgeCount);
    // the rest pose's snaps, in their order: mu = 0 stays exact at every pose
    for (const g1::Tangents::Snap& snap : tangents_.snaps) {
        glm::dvec3& dm = scratch_.direction[snap.m];
        glm::dvec3& dp = scratch_.direction[snap.p];
        if (snap.mode == 0) {
            const glm::dvec3 t = glm::normalize(dm - dp);
            dm = t, dp = -t;
        } else if (snap.mode == 1) {
            dm = -dp;
        } else if (snap.mode == 2) {
            dp = -dm;
        }
    }
    g1::poseEndLengths(plan_, positions, scratch_, 0, 2 * plan_.edgeCount);
    tangents_.atEnd = scratch_.tangent;

    const std::vector<glm::dvec3> defaults = g1::defaultPoints(mesh_, topo_, layout_, tangents_);
    Result<g1::ScalarResult> scalars = g1::computeScalars(mesh_, topo_, layout_, plan_.crease, tangents_, defaults);
    if (!scalars) return scalars.error();
    std::vector<g1::Equation> equations;
    const g1::SolveInput in = g1::solveInput(mesh_, topo_, layout_, scalars->edges, equations);
    bool refactorised = false;
    const g1::SolveOutput solved = solver_.solve(in, defaults, options_, refactorised);
    if (!(solved.residual <= kMaxResidual)) {
        const uint32_t h = layout_.canonical[equations[solved.worstEquation].edge];
        char residual[32];
        std::snprintf(residual, sizeof residual, "%.2e", solved.residual);
        return Error{"pose: the G1 equations of the edge between vertices " + std::to_string(halfedgeOrigin(mesh_, h)) +
                     " and " + std::to_string(halfedgeTarget(mesh_, h)) + " could not be satisfied (relative residual " +
                     residual + ", 1e-09 needed)"};
    }
    for (size_t i = 0; i < solved.points.size(); ++i) table.controlPoints[i] = glm::dvec4(solved.points[i], 1.0);
    std::copy(mesh_.positions.begin(), mesh_.positions.end(), table.source.points.begin());
    for (size_t c = 0; c < table.source.cornerNormals.size(); ++c)
        table.source.cornerNormals[c] = scratch_.sectorNormal[plan_.cornerSector[c]];
    if (report) {
        const g1::PoseFolds folds = g1::poseFolds(plan_, positions, scratch_, 0, plan_.sectorCount);
        report->foldedCorners = folds.count;
        report->firstFoldedVertex = folds.count ? folds.firstVertex : 0u;
        report->iterations = solved.iterations;
        report->g1Residual = solved.residual;
        report->refactorised = refactorised;
    }
    if (built) {
        G1BuildReport measured;
        g1::patchTable(mesh_, topo_, layout_, plan_.crease, table.source.cornerNormals, solved.points, defaults, measured);
        *built = measured;
        for (uint8_t u : in.isUnknown) built->unknowns += u;
        built->equations = uint32_t(equations.size());
        built->xVertices = tangents_.xCount;
        built->quadraticEdges = scalars->quadraticEdges;
        built->iterations = solved.iterations;
        built->solveParts = 1;
        built->g1Residual = solved.residual;
    }
    return {};
}

} // namespace

Result<std::unique_ptr<GlobalPose>> planGlobal(const TriangleMesh& rest, const G1Options& options,
                                               const PoseOptions& poseOptions, G1BuildReport* report) {
    auto global = std::make_unique<PlannedGlobal>(options, poseOptions);
    Status planned = global->plan(rest, report);
    if (!planned) return planned.error();
    return std::unique_ptr<GlobalPose>(std::move(global));
}

} // namespace quintess::pose
