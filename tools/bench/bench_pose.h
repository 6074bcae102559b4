// quintess-bench's per-pose stage (bench_pose.cpp): the update of an animated mesh's patches,
// ours (PosePlan, local and global construction) against OpenSubdiv's per-frame stencils, on
// the same poses of the same mesh.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quintess/mesh.h"

namespace quintess::bench {

struct PoseArgs {
    unsigned threads = 1;          ///< threads of the local update (all: the bench's --threads)
    size_t maxGlobalFaces = 0;     ///< the global construction's poses only up to this many faces
    int osdLevel = 2;
    int poses = 6;                 ///< distinct poses, timed round after round
    double budget = 0.3;           ///< seconds of timed updates per method and mesh (beyond two rounds)
    bool gpu = true;
};

/// One mesh's per-pose figures: median seconds per pose (0: not measured; see the *Error strings).
struct PoseRow {
    std::string mesh;
    size_t faces = 0, vertices = 0;
    uint32_t irregularVertices = 0;   ///< valence other than 6
    size_t samples = 0;               ///< timed poses of the method timed most (local or OpenSubdiv)
    double localPlanSec = 0.0;        ///< PosePlan::create (local), once
    double localSec = 0.0, local1Sec = 0.0; ///< update() on all threads, on one thread
    double local1CpuSec = 0.0, osdCpuSec = 0.0; ///< CPU time of the one-thread methods (load-independent)
    std::string localError;
    uint32_t foldedCorners = 0;       ///< the most of any pose (the poses should fold nothing)
    double globalReuseSec = 0.0, globalRefactoriseSec = 0.0;
    double globalPlanSec = 0.0;       ///< PosePlan::create (global, Reuse), once
    uint32_t globalReuseRefactorised = 0, globalSamples = 0; ///< Reuse poses that refactorised anyway
    double globalReuseIterations = 0.0, globalRefactoriseIterations = 0.0; ///< mean per pose
    std::string globalError;
    double osdBuildSec = 0.0;         ///< refiner, adaptive patch table, stencil table, once
    double osdSec = 0.0;              ///< Osd::CpuEvaluator::EvalStencils of every patch point
    size_t osdStencils = 0, osdWeights = 0;
    double lavapipeSec = 0.0, lavapipeCopySec = 0.0; ///< the compute construction; vkCmdCopyBuffer of its bytes
    double lavapipeBytes = 0.0;       ///< bytes the compute construction reads and writes per pose
    std::string lavapipeWhy;          ///< why lavapipe was not measured

    bool irregular() const { return irregularVertices * 2 > vertices; }
};

/// Plans and poses `mesh` with every method (a few seconds at most, except the global
/// construction, which solves the whole mesh per pose: capped by PoseArgs::maxGlobalFaces).
PoseRow measurePose(const std::string& name, const TriangleMesh& mesh, const PoseArgs& args);

/// The contract keys (docs/PERFORMANCE.md) into `j`, then the per-mesh rows as j["poses"].
void poseJson(const std::vector<PoseRow>& rows, nlohmann::ordered_json& j);

/// The per-pose table on stdout.
void printPose(const std::vector<PoseRow>& rows, const PoseArgs& args);

} // namespace quintess::bench
