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
// is; a fan centre of valence k costs k log k, not k^2). The counting sort touches memory in
// vertex order, which follows the file's locality; a hash table of edges misses the cache on
// every probe (docs/PERFORMANCE.md).
#include <algorithm>
#include <cmath>
#include <string>

#include "mesh_describe.h"
#include "quintess/mesh_topology.h"

namespace quintess {
namespace {

using mesh::describeTriangle;

// Relative area tolerance: |cross(b-a, c-a)| <= k * (longest edge)^2 counts as zero area.
// Rounding in the cross product is ~1e-16 of that, so this leaves 4 orders of margin while still
// accepting slivers with aspect ratio up to 1e12.
constexpr double kZeroAreaRelative = 1e-12;

// The new index of a vertex that no triangle references (removeUnreferencedVertices).
constexpr uint32_t kUnreferencedVertex = UINT32_MAX;

// Two triangles on one edge have the same vertex set iff their vertices opposite it agree.
bool sameVertexSet(const TriangleMesh& mesh, uint32_t h0, uint32_t h1) {
    return mesh.triangles[h0 / 3][(h0 % 3 + 2) % 3] == mesh.triangles[h1 / 3][(h1 % 3 + 2) % 3];
}

Error topologyError(const TriangleMesh& mesh, const std::string& what) {
    return Error{mesh::meshPrefix(mesh) + what};
}

// Index range, finite positions, repeated vertices and zero-area triangles.
Status checkVerticesAndTriangles(const TriangleMesh& mesh) {
    const size_t vertexCount = mesh.positions.size();
    for (size_t v = 0; v < vertexCount; ++v) {
        const glm::dvec3& p = mesh.positions[v];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return topologyError(mesh, "vertex " + std::to_string(v) + " has a non-finite coordinate");
    }
    for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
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
    return {};
}

// A half-edge in the bucket of its lower vertex: the upper vertex, then the half-edge.
struct EdgeEntry {
    uint32_t hi, h;
    bool operator<(const EdgeEntry& o) const { return hi != o.hi ? hi < o.hi : h < o.h; }
};

// Half-edges bucketed by their lower vertex (a counting sort); bucketStart has vertexCount + 1
// entries, bucket v is entries[bucketStart[v], bucketStart[v + 1]).
void bucketHalfedges(const TriangleMesh& mesh, std::vector<uint32_t>& bucketStart, std::vector<EdgeEntry>& entries) {
    const size_t vertexCount = mesh.positions.size();
    const uint32_t halfedgeCount = uint32_t(3 * mesh.triangles.size());
    bucketStart.assign(vertexCount + 1, 0);
    for (uint32_t h = 0; h < halfedgeCount; ++h)
        ++bucketStart[std::min(halfedgeOrigin(mesh, h), halfedgeTarget(mesh, h)) + 1];
    for (size_t v = 0; v < vertexCount; ++v) bucketStart[v + 1] += bucketStart[v];
    entries.resize(halfedgeCount);
    std::vector<uint32_t> fill(bucketStart.begin(), bucketStart.end() - 1);
    for (uint32_t h = 0; h < halfedgeCount; ++h) {
        const uint32_t a = halfedgeOrigin(mesh, h), b = halfedgeTarget(mesh, h);
        entries[fill[std::min(a, b)]++] = {std::max(a, b), h};
    }
}

// The first problem of each kind that the edge groups reveal, by the half-edge that reveals it.
struct EdgeProblems {
    uint32_t duplicateA = kNoHalfedge, duplicateB = kNoHalfedge;
    uint32_t nonManifoldTrigger = kNoHalfedge, nonManifoldUses = 0;
    uint32_t nonManifold[3] = {0, 0, 0};
    uint32_t orientationA = kNoHalfedge, orientationB = kNoHalfedge;
};

// One undirected edge: its half-edges run[0..uses) in file order. Sets twins and each half-edge's
// first half-edge (in edgeOfHalfedge), and records the edge's problems.
void matchEdge(const TriangleMesh& mesh, const EdgeEntry* run, uint32_t uses, MeshTopology& topo, EdgeProblems& p) {
    const uint32_t first = run[0].h;
    for (uint32_t k = 0; k < uses; ++k) topo.edgeOfHalfedge[run[k].h] = first;
    // Duplicates are compared against the edge's first two faces, so a duplicate added
    // to a closed mesh (the third use of its edges) is still named as a duplicate.
    for (uint32_t k = 1; k < uses; ++k)
        for (uint32_t j = 0; j < std::min(k, 2u); ++j)
            if (run[k].h < p.duplicateB && sameVertexSet(mesh, run[j].h, run[k].h)) {
                p.duplicateA = run[j].h;
                p.duplicateB = run[k].h;
            }
    if (uses == 2) {
        const uint32_t second = run[1].h;
        if (halfedgeOrigin(mesh, first) == halfedgeOrigin(mesh, second)) {
            if (second < p.orientationB) {
                p.orientationA = first;
                p.orientationB = second;
            }
        } else {
            topo.twin[first] = second;
            topo.twin[second] = first;
        }
    } else if (uses > 2 && run[2].h < p.nonManifoldTrigger) {
        p.nonManifoldTrigger = run[2].h;
        p.nonManifoldUses = uses;
        for (int k = 0; k < 3; ++k) p.nonManifold[k] = run[k].h;
    }
}

// Duplicate faces, non-manifold edges, inconsistent orientation, in that order.
Status reportEdgeProblems(const TriangleMesh& mesh, const EdgeProblems& p) {
    if (p.duplicateA != kNoHalfedge) {
        const auto& tri = mesh.triangles[p.duplicateB / 3];
        return topologyError(mesh, describeTriangle(mesh, p.duplicateB / 3) + ": duplicate face: " +
                                       describeTriangle(mesh, p.duplicateA / 3) + " has the same vertices " +
                                       std::to_string(tri[0]) + ", " + std::to_string(tri[1]) + ", " +
                                       std::to_string(tri[2]));
    }
    if (p.nonManifoldTrigger != kNoHalfedge) {
        const uint32_t a = halfedgeOrigin(mesh, p.nonManifold[0]), b = halfedgeTarget(mesh, p.nonManifold[0]);
        std::string names;
        for (int k = 0; k < 3; ++k) names += (k ? ", " : "") + describeTriangle(mesh, p.nonManifold[k] / 3);
        return topologyError(mesh, "non-manifold edge between vertices " + std::to_string(a) + " and " +
                                       std::to_string(b) + ": shared by " + std::to_string(p.nonManifoldUses) +
                                       " faces (at most 2 allowed): " + names + (p.nonManifoldUses > 3 ? ", ..." : ""));
    }
    if (p.orientationA != kNoHalfedge) {
        const uint32_t a = halfedgeOrigin(mesh, p.orientationA), b = halfedgeTarget(mesh, p.orientationA);
        return topologyError(mesh, "inconsistent orientation: " + describeTriangle(mesh, p.orientationA / 3) +
                                       " and " + describeTriangle(mesh, p.orientationB / 3) +
                                       " both run along the edge from vertex " + std::to_string(a) +
                                       " to vertex " + std::to_string(b) + " (one of them is flipped)");
    }
    return {};
}

// Twins, edge numbering and edge problems. Each bucket is sorted by (upper vertex, half-edge), and
// each run of equal upper vertices is one undirected edge with its half-edges in file order.
// Problems are kept by the half-edge that reveals them (the second or third use of an edge),
// smallest first, so the report is the first in file order.
Status matchEdges(const TriangleMesh& mesh, MeshTopology& topo) {
    std::vector<uint32_t> bucketStart;
    std::vector<EdgeEntry> entries;
    bucketHalfedges(mesh, bucketStart, entries);
    const uint32_t halfedgeCount = uint32_t(entries.size());
    topo.twin.assign(halfedgeCount, kNoHalfedge);
    topo.edgeOfHalfedge.resize(halfedgeCount);  // first holds each edge's first half-edge
    EdgeProblems problems;
    for (size_t lo = 0; lo < mesh.positions.size(); ++lo) {
        EdgeEntry* begin = entries.data() + bucketStart[lo];
        EdgeEntry* end = entries.data() + bucketStart[lo + 1];
        if (end - begin > 1) std::sort(begin, end);
        for (EdgeEntry* run = begin; run != end;) {
            EdgeEntry* runEnd = run + 1;
            while (runEnd != end && runEnd->hi == run->hi) ++runEnd;
            matchEdge(mesh, run, uint32_t(runEnd - run), topo, problems);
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
    return reportEdgeProblems(mesh, problems);
}

// Start half-edges and boundary flags of the vertex fans; two boundary fans at one vertex are a
// bowtie. cornerCount gets the number of corners at each vertex.
Status startVertexFans(const TriangleMesh& mesh, MeshTopology& topo, std::vector<uint32_t>& cornerCount) {
    const size_t vertexCount = mesh.positions.size();
    topo.vertexHalfedge.assign(vertexCount, kNoHalfedge);
    topo.isBoundaryVertex.assign(vertexCount, 0);
    cornerCount.assign(vertexCount, 0);
    for (uint32_t h = 0; h < topo.twin.size(); ++h) {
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
    return {};
}

// The bowtie error of vertex v, whose fan from `start` misses some of its triangles: names a
// triangle outside the walked fan (error path only).
Error bowtieError(const TriangleMesh& mesh, const MeshTopology& topo, uint32_t v, uint32_t start, uint32_t corners) {
    std::vector<uint32_t> fan;
    uint32_t h = start;
    do {
        fan.push_back(h / 3);
        h = topo.nextAroundOrigin(h);
    } while (h != kNoHalfedge && h != start && fan.size() <= corners);
    uint32_t other = 0;
    for (uint32_t k = 0; k < topo.twin.size(); ++k) {
        if (halfedgeOrigin(mesh, k) == v && std::find(fan.begin(), fan.end(), k / 3) == fan.end()) {
            other = k / 3;
            break;
        }
    }
    return topologyError(mesh, "non-manifold (bowtie) vertex " + std::to_string(v) + ": its " +
                                   std::to_string(corners) + " triangles form more than one fan (" +
                                   describeTriangle(mesh, start / 3) + " and " + describeTriangle(mesh, other) +
                                   " are not connected around it)");
}

// Every vertex fan is walked once: one that does not reach all the vertex's corners is a bowtie.
// Unreferenced vertices are errors unless the options allow them.
Status checkVertexFans(const TriangleMesh& mesh, const MeshTopology& topo, const std::vector<uint32_t>& cornerCount,
                       const TopologyOptions& options) {
    for (uint32_t v = 0; v < mesh.positions.size(); ++v) {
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
        if (visited != cornerCount[v]) return bowtieError(mesh, topo, v, start, cornerCount[v]);
    }
    return {};
}

} // namespace

Result<MeshTopology> buildTopology(const TriangleMesh& mesh, const TopologyOptions& options) {
    const size_t vertexCount = mesh.positions.size();
    const size_t triangleCount = mesh.triangles.size();
    if (vertexCount >= UINT32_MAX)
        return topologyError(mesh, "too many vertices (" + std::to_string(vertexCount) + ")");
    if (triangleCount >= kNoHalfedge / 3)
        return topologyError(mesh, "too many triangles (" + std::to_string(triangleCount) + ")");
    if (triangleCount == 0) return topologyError(mesh, "the mesh has no triangles");
    if (Status s = checkVerticesAndTriangles(mesh); !s) return s.error();
    MeshTopology topo;
    if (Status s = matchEdges(mesh, topo); !s) return s.error();
    std::vector<uint32_t> cornerCount;
    if (Status s = startVertexFans(mesh, topo, cornerCount); !s) return s.error();
    if (Status s = checkVertexFans(mesh, topo, cornerCount, options); !s) return s.error();
    return topo;
}

uint32_t removeUnreferencedVertices(TriangleMesh& mesh) {
    std::vector<uint32_t> newIndex(mesh.positions.size(), kUnreferencedVertex);
    for (const auto& tri : mesh.triangles)
        for (uint32_t v : tri) {
            assert(v < mesh.positions.size());
            newIndex[v] = 0;
        }
    uint32_t kept = 0;
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        if (newIndex[v] == kUnreferencedVertex) continue;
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
