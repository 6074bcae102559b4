// The edge table of a patch table (vk_internal.h, layout in quintess_shared.h): which patch and
// local edge lies across each patch edge, so that the tessellation evaluation stage can take an
// edge point's normal from one canonical side and a corner's from one canonical patch of its
// smooth sector.
#include <array>
#include <map>
#include <vector>

#include "quintess_shared.h"
#include "vk_internal.h"

namespace quintess::vk {
namespace {

constexpr uint32_t kEntriesPerPatch = 4;

uint32_t entry(uint32_t patch, uint32_t edge, bool crease) {
    return (patch << QUINTESS_EDGE_PATCH_SHIFT) | (crease ? QUINTESS_EDGE_CREASE : 0u) | edge;
}

// BB surface edge e in its direction (corner e to corner e + 1 of (0,0) (1,0) (1,1) (0,1)): the
// 4 points of the matching boundary row or column (BB(0) = (0,1,0,0), BB(1) = (0,0,1,0)).
constexpr uint32_t kQuadEdge[4][4] = {{4, 5, 6, 7}, {2, 6, 10, 14}, {11, 10, 9, 8}, {13, 9, 5, 1}};

// BB grids share their boundary rows' points (stored once), so a row of control indices, read in
// the direction of its lower end, names an edge; two patches naming the same one are neighbours.
void matchQuadEdges(const PatchTable& t, std::vector<uint32_t>& out) {
    std::map<std::array<uint32_t, 4>, std::vector<uint32_t>> sides; // patch * 4 + edge
    for (uint32_t p = 0; p < t.patchCount(); ++p)
        for (uint32_t e = 0; e < 4; ++e) {
            std::array<uint32_t, 4> key;
            for (uint32_t m = 0; m < 4; ++m) key[m] = t.controlIndices[size_t(p) * 16 + kQuadEdge[e][m]];
            if (key[1] > key[2]) key = {key[3], key[2], key[1], key[0]};
            sides[key].push_back(p * kEntriesPerPatch + e);
        }
    for (const auto& [key, list] : sides) {
        if (list.size() != 2) continue; // a boundary, or not manifold: each side on its own
        out[list[0]] = entry(list[1] / kEntriesPerPatch, list[1] % kEntriesPerPatch, false);
        out[list[1]] = entry(list[0] / kEntriesPerPatch, list[0] % kEntriesPerPatch, false);
    }
}

} // namespace

std::vector<uint32_t> patchEdgeTable(const PatchTable& t) {
    const uint32_t n = t.patchCount();
    std::vector<uint32_t> out(size_t(n) * kEntriesPerPatch, QUINTESS_EDGE_NONE);
    if (n >= (1u << (32 - QUINTESS_EDGE_PATCH_SHIFT))) return out; // not encodable: no sharing of normals
    if (isTrianglePatch(t.type) && t.edges.size() == size_t(n) * 3) {
        for (uint32_t p = 0; p < n; ++p)
            for (uint32_t e = 0; e < 3; ++e) {
                const PatchEdge& pe = t.edges[size_t(p) * 3 + e];
                if (pe.neighbourPatch < n && pe.neighbourEdge < 3 && !(pe.flags & kEdgeBoundary))
                    out[size_t(p) * kEntriesPerPatch + e] = entry(pe.neighbourPatch, pe.neighbourEdge, pe.flags & kEdgeCrease);
            }
    } else if (t.type == PatchType::BBSurface) {
        matchQuadEdges(t, out);
    }
    return out;
}

} // namespace quintess::vk
