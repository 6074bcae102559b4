// Internal: what PosePlan holds (pose_plan.cpp), and the global construction's per-pose solve
// (pose_global.cpp).
#pragma once

#include <memory>
#include <span>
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
