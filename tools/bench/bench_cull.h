// quintess-bench's culling stage (bench_cull.cpp): the tessellated draw of a closed G1 mesh with
// the control stage's culling off, frustum culling with half the mesh off screen, back-face
// culling, and both, as ratios of draw time and of evaluation-stage vertices against the
// unculled draw of the same camera in the same run; and that draw in the batches of CPU devices
// (the lavapipe workaround) against one unbatched vkCmdDraw.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "quintess/patch_table.h"

namespace quintess::bench {

/// One draw configuration: the fastest of a few submissions, and the vertices the evaluation
/// stage ran (its capture counter).
struct CullDraw {
    double seconds = 0.0;
    uint64_t vertices = 0;
};

struct CullRow {
    bool available = false;
    std::string why;                     ///< when not available
    std::string mesh;
    uint32_t patches = 0, size = 0;      ///< patch count; the square target's side in pixels
    float level = 0.0f;                  ///< uniform level
    CullDraw none, back;                 ///< the mesh framed: no culling; back faces culled
    CullDraw noneHalf, frustumHalf, bothHalf; ///< half the mesh off screen: none, frustum, both
    /// The framed, unculled draw forced into `batchedDraws` batches (what CPU devices get), and
    /// as one vkCmdDraw (lavapipe draws its picture wrongly): the workaround's cost.
    CullDraw batched, unbatched;
    uint32_t batchedDraws = 0;
    bool libraryBatches = false; ///< batchesTessellatedDraws on this device
};

/// Draws `table` (a closed surface, outward normals) at uniform `level` into a size^2 target.
CullRow measureCulling(const std::string& name, const PatchTable& table, float level, uint32_t size);

/// The contract keys (docs/PERFORMANCE.md) into `j`.
void cullJson(const CullRow& row, nlohmann::ordered_json& j);

/// The culling lines on stdout.
void printCulling(const CullRow& row);

} // namespace quintess::bench
