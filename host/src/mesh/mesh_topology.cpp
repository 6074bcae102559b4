// Half-edge topology with validation.
//
// The classic half-edge structure (e.g. Botsch et al., "Polygon Mesh Processing", ch. 2) stored
// implicitly: half-edge 3t+c belongs to triangle t, so only `twin` needs storing. Twins are found
// by grouping the half-edges by undirected edge (min, max): a counting sort by the lower vertex,
// then a sort of each (small) bucket by the upper vertex. Each group also tells how many faces
// use the edge (non-manifold edges) and in which directions (orientation), and shows duplicate
// faces for free: two triangles with the same three vertices share all their edges, so comparing
// the vertices opposite the edge finds every duplicate.
// Bowties are found by walking each vertex fan once and comparing its length with the number of
// corners at that vertex.
// Cost: linear, plus sorting each vertex's bucket (O(k log k) for k edges whose lower vertex it
// is; a fan centre of valence k costs k log k, not k^2). A hash table of edges was 2-3x slower at
// 1M triangles: its probes miss the cache on every half-edge, while the counting sort touches
// memory in vertex order, which follows the file's locality.
#include <algorithm>
#include <cmath>
#include <string>

#include "mesh_describe.h"
#include "quintess/mesh_topology.h"

namespace quintess {
namespace {

// Relative area tolerance: |cross(b-a, c-a)| <= k * (longest edge)^2 counts as zero area.
// Rounding in the cross product is ~1e-16 of that, so this leaves 4 orders of margin while still
// accepting slivers with aspect ratio up to 1e12.
constexpr double kZeroAreaRelative = 1e-12;

// Two triangles on one edge have the same vertex set iff their vertices opposite it agree.
bool sameVertexSet(const TriangleMesh& mesh, uint32_t h0, uint32_t h1) {
    return mesh.triangles[h0 / 3][(h0 % 3 + 2) % 3] == mesh.triangles[h1 / 3][(h1 % 3 + 2) % 3];
}

Error topologyError(const TriangleMesh& mesh, const std::string& what) {
    return Error{mesh::meshPrefix(mesh) + what};
}

} // namespace

Result<MeshTopology> buildTopology(const TriangleMesh& mesh, const TopologyOptions& options) {
    using mesh::describeTriangle;
    const size_t vertexCount = mesh.positions.size();
    const size_t triangleCount = mesh.triangles.size();
    if (vertexCount >= kNoHalfedge)
        return topologyError(mesh, "too many vertices (" + std::to_string(vertexCount) + ")");
    if (triangleCount >= kNoHalfedge / 3)
        return topologyError(mesh, "too many triangles (" + std::to_string(triangleCount) + ")");
    if (triangleCount == 0) return topologyError(mesh, "the mesh has no triangles");

    // ---- per-vertex and per-triangle checks ----
    for (size_t v = 0; v < vertexCount; ++v) {
        const glm::dvec3& p = mesh.positions[v];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return topologyError(mesh, "vertex " + std::to_string(v) + " has a non-finite coordinate");
    }
    for (uint32_t t = 0; t < triangleCount; ++t) {
        const auto& tri = mesh.triangles[t];
        for (int c = 0; c < 3; ++c) {
            if (tri[c] >= vertexCount)
                return topologyError(mesh, describeTriangle(mesh, t) + ": vertex index " +
                                               std::to_string(tri[c]) + " out of range (the mesh has " +
                                               std::to_string(vertexCount) + " vertices)");
        }
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) {
            const uint32_t rep = tri[0] == tri[1] || tri[0] == tri[2] ? tri[0] : tri[1];
            return topologyError(mesh, describeTriangle(mesh, t) + ": repeated vertex " +
                                           std::to_string(rep) + " (a triangle needs 3 distinct vertices)");
        }
        const glm::dvec3 a = mesh.positions[tri[0]], b = mesh.positions[tri[1]], c = mesh.positions[tri[2]];
        const double longest2 = std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
        const double twiceArea = glm::length(glm::cross(b - a, c - a));
        if (!(twiceArea > kZeroAreaRelative * longest2))
            return topologyError(mesh, describeTriangle(mesh, t) + ": zero-area (degenerate) triangle with vertices " +
                                           std::to_string(tri[0]) + ", " + std::to_string(tri[1]) + ", " +
                                           std::to_string(tri[2]));
    }

    // ---- edges: twins, use counts, orientation, duplicates ----
    // Half-edges are bucketed by their lower vertex (a counting sort), each bucket is sorted by
    // (upper vertex, half-edge), and each run of equal upper vertices is one undirected edge with
    // its half-edges in file order. Problems are kept by the half-edge that reveals them (the
    // second or third use of an edge), smallest first, so the report is the first in file order.
    const uint32_t halfedgeCount = uint32_t(3 * triangleCount);
    std::vector<uint32_t> bucketStart(vertexCount + 1, 0);
    for (uint32_t h = 0; h < halfedgeCount; ++h)
        ++bucketStart[std::min(halfedgeOrigin(mesh, h), halfedgeTarget(mesh, h)) + 1];
    for (size_t v = 0; v < vertexCount; ++v) bucketStart[v + 1] += bucketStart[v];
    struct Entry {
        uint32_t hi, h;
        bool operator<(const Entry& o) const { return hi != o.hi ? hi < o.hi : h < o.h; }
    };
    std::vector<Entry> entries(halfedgeCount);
    {
        std::vector<uint32_t> fill(bucketStart.begin(), bucketStart.end() - 1);
        for (uint32_t h = 0; h < halfedgeCount; ++h) {
            const uint32_t a = halfedgeOrigin(mesh, h), b = halfedgeTarget(mesh, h);
            entries[fill[std::min(a, b)]++] = {std::max(a, b), h};
        }
    }

    MeshTopology topo;
    topo.twin.assign(halfedgeCount, kNoHalfedge);
    topo.edgeOfHalfedge.resize(halfedgeCount);  // first holds each edge's first half-edge

    uint32_t duplicateA = kNoHalfedge, duplicateB = kNoHalfedge;
    uint32_t nonManifoldTrigger = kNoHalfedge, nonManifoldUses = 0;
    uint32_t nonManifold[3] = {0, 0, 0};
    uint32_t orientationA = kNoHalfedge, orientationB = kNoHalfedge;

    for (size_t lo = 0; lo < vertexCount; ++lo) {
        Entry* begin = entries.data() + bucketStart[lo];
        Entry* end = entries.data() + bucketStart[lo + 1];
        if (end - begin > 1) std::sort(begin, end);
        for (Entry* run = begin; run != end;) {
            Entry* runEnd = run + 1;
            while (runEnd != end && runEnd->hi == run->hi) ++runEnd;
            const uint32_t uses = uint32_t(runEnd - run);
            const uint32_t first = run[0].h;
            for (Entry* e = run; e != runEnd; ++e) topo.edgeOfHalfedge[e->h] = first;
            // Duplicates are compared against the edge's first two faces, so a duplicate added
            // to a closed mesh (the third use of its edges) is still named as a duplicate.
            for (uint32_t k = 1; k < uses; ++k)
                for (uint32_t j = 0; j < std::min(k, 2u); ++j)
                    if (run[k].h < duplicateB && sameVertexSet(mesh, run[j].h, run[k].h)) {
                        duplicateA = run[j].h;
                        duplicateB = run[k].h;
                    }
            if (uses == 2) {
                const uint32_t second = run[1].h;
                if (halfedgeOrigin(mesh, first) == halfedgeOrigin(mesh, second)) {
                    if (second < orientationB) {
                        orientationA = first;
                        orientationB = second;
                    }
                } else {
                    topo.twin[first] = second;
                    topo.twin[second] = first;
                }
            } else if (uses > 2 && run[2].h < nonManifoldTrigger) {
                nonManifoldTrigger = run[2].h;
                nonManifoldUses = uses;
                for (int k = 0; k < 3; ++k) nonManifold[k] = run[k].h;
            }
            run = runEnd;
        }
    }
    // Number the edges in order of first appearance: an edge's first half-edge precedes the others.
    uint32_t edgeCount = 0;
    for (uint32_t h = 0; h < halfedgeCount; ++h) {
        const uint32_t first = topo.edgeOfHalfedge[h];
        topo.edgeOfHalfedge[h] = first == h ? edgeCount++ : topo.edgeOfHalfedge[first];
    }
    topo.edgeCount = edgeCount;

    if (duplicateA != kNoHalfedge) {
        const auto& tri = mesh.triangles[duplicateB / 3];
        return topologyError(mesh, describeTriangle(mesh, duplicateB / 3) + ": duplicate face: " +
                                       describeTriangle(mesh, duplicateA / 3) + " has the same vertices " +
                                       std::to_string(tri[0]) + ", " + std::to_string(tri[1]) + ", " +
                                       std::to_string(tri[2]));
    }
    if (nonManifoldTrigger != kNoHalfedge) {
        const uint32_t a = halfedgeOrigin(mesh, nonManifold[0]), b = halfedgeTarget(mesh, nonManifold[0]);
        std::string names;
        for (int k = 0; k < 3; ++k) names += (k ? ", " : "") + describeTriangle(mesh, nonManifold[k] / 3);
        return topologyError(mesh, "non-manifold edge between vertices " + std::to_string(a) + " and " +
                                       std::to_string(b) + ": shared by " + std::to_string(nonManifoldUses) +
                                       " faces (at most 2 allowed): " + names + (nonManifoldUses > 3 ? ", ..." : ""));
    }
    if (orientationA != kNoHalfedge) {
        const uint32_t a = halfedgeOrigin(mesh, orientationA), b = halfedgeTarget(mesh, orientationA);
        return topologyError(mesh, "inconsistent orientation: " + describeTriangle(mesh, orientationA / 3) +
                                       " and " + describeTriangle(mesh, orientationB / 3) +
                                       " both run along the edge from vertex " + std::to_string(a) +
                                       " to vertex " + std::to_string(b) + " (one of them is flipped)");
    }

    // ---- vertex fans: start half-edges, bowties, unreferenced vertices ----
    topo.vertexHalfedge.assign(vertexCount, kNoHalfedge);
    topo.isBoundaryVertex.assign(vertexCount, 0);
    std::vector<uint32_t> cornerCount(vertexCount, 0);
    for (uint32_t h = 0; h < halfedgeCount; ++h) {
        const uint32_t v = halfedgeOrigin(mesh, h);
        ++cornerCount[v];
        if (topo.twin[h] == kNoHalfedge) {
            if (topo.isBoundaryVertex[v]) {
                return topologyError(mesh, "non-manifold (bowtie) vertex " + std::to_string(v) +
                                               ": two boundary fans meet there (" +
                                               describeTriangle(mesh, topo.vertexHalfedge[v] / 3) + " and " +
                                               describeTriangle(mesh, h / 3) + ")");
            }
            topo.vertexHalfedge[v] = h;
            topo.isBoundaryVertex[v] = 1;
        } else if (topo.vertexHalfedge[v] == kNoHalfedge) {
            topo.vertexHalfedge[v] = h;
        }
    }
    for (uint32_t v = 0; v < vertexCount; ++v) {
        const uint32_t start = topo.vertexHalfedge[v];
        if (start == kNoHalfedge) {
            if (!options.allowUnreferencedVertices)
                return topologyError(mesh, "vertex " + std::to_string(v) +
                                               " is not referenced by any triangle (unreferenced vertices are not allowed)");
            continue;
        }
        uint32_t visited = 0;
        uint32_t h = start;
        do {
            ++visited;
            h = topo.nextAroundOrigin(h);
        } while (h != kNoHalfedge && h != start && visited <= cornerCount[v]);
        if (visited != cornerCount[v]) {
            // Name a triangle outside the walked fan (error path only).
            std::vector<uint32_t> fan;
            h = start;
            do {
                fan.push_back(h / 3);
                h = topo.nextAroundOrigin(h);
            } while (h != kNoHalfedge && h != start && fan.size() <= cornerCount[v]);
            uint32_t other = 0;
            for (uint32_t k = 0; k < halfedgeCount; ++k) {
                if (halfedgeOrigin(mesh, k) == v && std::find(fan.begin(), fan.end(), k / 3) == fan.end()) {
                    other = k / 3;
                    break;
                }
            }
            return topologyError(mesh, "non-manifold (bowtie) vertex " + std::to_string(v) + ": its " +
                                           std::to_string(cornerCount[v]) +
                                           " triangles form more than one fan (" +
                                           describeTriangle(mesh, start / 3) + " and " +
                                           describeTriangle(mesh, other) + " are not connected around it)");
        }
    }
    return topo;
}

uint32_t removeUnreferencedVertices(TriangleMesh& mesh) {
    std::vector<uint32_t> newIndex(mesh.positions.size(), kNoHalfedge);
    for (const auto& tri : mesh.triangles)
        for (uint32_t v : tri) {
            assert(v < mesh.positions.size());
            newIndex[v] = 0;
        }
    uint32_t kept = 0;
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        if (newIndex[v] == kNoHalfedge) continue;
        newIndex[v] = kept;
        mesh.positions[kept++] = mesh.positions[v];
    }
    const uint32_t removed = uint32_t(mesh.positions.size() - kept);
    mesh.positions.resize(kept);
    for (auto& tri : mesh.triangles)
        for (uint32_t& v : tri) v = newIndex[v];
    return removed;
}

} // namespace quintess
