// Test helpers: independent checks of a MeshTopology.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "quintess/mesh_topology.h"

namespace quintess::test {

/// Triangles around v by the fan walk (asserting it terminates).
inline uint32_t fanSize(const MeshTopology& topo, uint32_t v) {
    const uint32_t start = topo.vertexHalfedge[v];
    if (start == kNoHalfedge) return 0;
    uint32_t n = 0, h = start;
    do {
        ++n;
        h = topo.nextAroundOrigin(h);
    } while (h != kNoHalfedge && h != start && n < 100000);
    return n;
}

inline uint32_t boundaryHalfedgeCount(const MeshTopology& topo) {
    return uint32_t(std::count(topo.twin.begin(), topo.twin.end(), kNoHalfedge));
}

/// Lengths of the boundary loops, sorted, by following boundary half-edges tip to tail.
inline std::vector<uint32_t> boundaryLoopLengths(const TriangleMesh& mesh, const MeshTopology& topo) {
    std::vector<uint8_t> seen(topo.twin.size(), 0);
    std::vector<uint32_t> loops;
    for (uint32_t h0 = 0; h0 < topo.twin.size(); ++h0) {
        if (topo.twin[h0] != kNoHalfedge || seen[h0]) continue;
        uint32_t n = 0, h = h0;
        do {
            seen[h] = 1;
            ++n;
            h = topo.vertexHalfedge[halfedgeTarget(mesh, h)];  // the next boundary half-edge
        } while (h != h0 && n < 1000000);
        loops.push_back(n);
    }
    std::sort(loops.begin(), loops.end());
    return loops;
}

/// Twin symmetry, twin endpoints, edge numbering, and that every vertex fan visits exactly the
/// triangles incident to the vertex (counted independently of the topology).
inline void expectHalfedgeInvariants(const TriangleMesh& mesh, const MeshTopology& topo) {
    ASSERT_EQ(topo.twin.size(), 3 * mesh.triangles.size());
    ASSERT_EQ(topo.vertexHalfedge.size(), mesh.positions.size());
    std::vector<uint32_t> incident(mesh.positions.size(), 0);
    std::vector<uint32_t> edgeUses(topo.edgeCount, 0);
    for (uint32_t h = 0; h < topo.twin.size(); ++h) {
        ++incident[halfedgeOrigin(mesh, h)];
        ASSERT_LT(topo.edgeOfHalfedge[h], topo.edgeCount);
        ++edgeUses[topo.edgeOfHalfedge[h]];
        const uint32_t t = topo.twin[h];
        if (t == kNoHalfedge) continue;
        ASSERT_EQ(topo.twin[t], h);
        ASSERT_EQ(halfedgeOrigin(mesh, t), halfedgeTarget(mesh, h));
        ASSERT_EQ(halfedgeTarget(mesh, t), halfedgeOrigin(mesh, h));
        ASSERT_EQ(topo.edgeOfHalfedge[t], topo.edgeOfHalfedge[h]);
    }
    for (uint32_t e = 0; e < topo.edgeCount; ++e) ASSERT_TRUE(edgeUses[e] == 1 || edgeUses[e] == 2);
    for (uint32_t v = 0; v < mesh.positions.size(); ++v) {
        ASSERT_EQ(fanSize(topo, v), incident[v]) << "vertex " << v;
        if (incident[v] == 0) continue;
        const uint32_t h = topo.vertexHalfedge[v];
        ASSERT_EQ(halfedgeOrigin(mesh, h), v);
        ASSERT_EQ(bool(topo.isBoundaryVertex[v]), topo.twin[h] == kNoHalfedge);
    }
}

} // namespace quintess::test
