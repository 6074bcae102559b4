// Internal: what PosePlan holds (pose_plan.cpp), the global construction's per-pose solve
// (pose_global.cpp), and the checks of a pose's inputs that the CPU and the Vulkan construction
// (vk_pose.cpp) share.
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "g1/g1_local.h"
#include "quintess/mesh_topology.h"
#include "quintess/pose_plan.h"
#include "worker_pool.h"

namespace quintess {
namespace pose {

/// The global construction, planned: every decision of the rest pose's build, replayed per pose.
class GlobalPose {
  public:
    virtual ~GlobalPose() = default;
    virtual const PatchTable& restTable() const = 0;
    virtual bool needsNormals() const = 0;
    virtual Status update(std::span<const glm::dvec3> positions, std::span<const glm::dvec3> cornerNormals,
                          PatchTable& table, PoseReport* report) = 0;
};

Result<std::unique_ptr<GlobalPose>> planGlobal(const TriangleMesh& rest, const G1Options& options,
                                               const PoseOptions& poseOptions, G1BuildReport* report);

inline bool finite(const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

/// The inputs of one pose of a plan of `vertexCount` vertices and `triangles`: one finite
/// position per vertex and, where the plan `needsNormals`, one finite nonzero normal per corner
/// (3 per triangle). The error names the vertex. Inline, so that the Vulkan construction uses it
/// without linking this folder.
inline Status checkPoseInputs(uint32_t vertexCount, std::span<const std::array<uint32_t, 3>> triangles,
                              bool needsNormals, std::span<const glm::dvec3> positions,
                              std::span<const glm::dvec3> cornerNormals) {
    if (positions.size() != vertexCount)
        return Error{"pose: " + std::to_string(positions.size()) + " positions for a plan of " +
                     std::to_string(vertexCount) + " vertices"};
    for (size_t v = 0; v < positions.size(); ++v)
        if (!finite(positions[v])) return Error{"pose: vertex " + std::to_string(v) + " has a non-finite position"};
    if (!needsNormals) return {};
    const size_t corners = 3 * triangles.size();
    if (cornerNormals.size() != corners)
        return Error{"pose: the plan uses the mesh's normals, so every pose needs " + std::to_string(corners) +
                     " corner normals (3 per triangle); got " + std::to_string(cornerNormals.size())};
    for (size_t c = 0; c < corners; ++c)
        if (!finite(cornerNormals[c]) || !(glm::length(cornerNormals[c]) > 0.0))
            return Error{"pose: the normal of corner " + std::to_string(c % 3) + " of triangle " +
                         std::to_string(c / 3) + " (vertex " + std::to_string(triangles[c / 3][c % 3]) +
                         ") is zero or not finite"};
    return {};
}

} // namespace pose

struct PosePlan::Impl {
    G1Construction construction = G1Construction::Local;
    uint32_t vertexCount = 0;
    std::vector<std::array<uint32_t, 3>> triangles;
    PatchTable rest;
    bool needsNormals = false;
    // local construction
    g1::LocalPlan local;
    g1::PoseScratch scratch;
    std::unique_ptr<pose::WorkerPool> pool;
    // Loop normals, recomputed per pose on the CPU (OpenSubdiv's limit tangents)
    bool loopNormals = false;
    TriangleMesh loopMesh;
    MeshTopology loopTopology;
    std::vector<glm::dvec3> loopScratch;
    Status loopPoseNormals(std::span<const glm::dvec3> positions);
    // global construction
    std::unique_ptr<pose::GlobalPose> global;
};

} // namespace quintess
