// Half-edge topology with validation.
//
// The classic half-edge structure (e.g. Botsch et al., "Polygon Mesh Processing", ch. 2) stored
// implicitly: half-edge 3t+c belongs to triangle t, so only `twin` needs storing. Twins are found
// with one open-addressing hash table keyed by the undirected edge (min, max), which also counts
// how many faces use each edge (non-manifold edges) and sees both directions (orientation), and
// sees duplicate faces for free: two triangles with the same three vertices share all their edges,
// so comparing vertex sets whenever an edge gets its second face finds every duplicate.
// Bowties are found by walking each vertex fan once and comparing its length with the number of
// corners at that vertex. Everything is linear in the number of triangles.
#include <algorithm>
#include <bit>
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

constexpr uint64_t kEmptyKey = UINT64_MAX;

uint64_t edgeKey(uint32_t a, uint32_t b) {
    return a < b ? (uint64_t(a) << 32) | b : (uint64_t(b) << 32) | a;
}

uint64_t mixHash(uint64_t k) {  // splitmix64 finaliser
    k ^= k >> 30;
    k *= 0xbf58476d1ce4e5b9ull;
    k ^= k >> 27;
    k *= 0x94d049bb133111ebull;
    k ^= k >> 31;
    return k;
}

// Two triangles on one edge have the same vertex set iff their vertices opposite it agree.
bool sameVertexSet(const TriangleMesh& mesh, uint32_t h0, uint32_t h1) {
    return mesh.triangles[h0 / 3][(h0 % 3 + 2) % 3] == mesh.triangles[h1 / 3][(h1 % 3 + 2) % 3];
}

Error topologyError(const TriangleMesh& mesh, const std::string& what) {
    return Error{detail::meshPrefix(mesh) + what};
}

} // namespace

Result<MeshTopology> buildTopology(const TriangleMesh& mesh, const TopologyOptions& options) {
    using detail::describeTriangle;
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
    const uint32_t halfedgeCount = uint32_t(3 * triangleCount);
    // At most 3T edges; 4T slots keeps the load <= 3/4 even for a triangle soup (~3/8 when closed).
    const size_t capacity = std::bit_ceil(std::max<size_t>(16, 4 * triangleCount));
    const size_t mask = capacity - 1;
    std::vector<uint64_t> slotKey(capacity, kEmptyKey);
    std::vector<uint32_t> slotEdge(capacity);
    std::vector<uint32_t> edgeFirst;  // first half-edge of each edge
    std::vector<uint32_t> edgeSecond;  // second half-edge, kNoHalfedge while there is none
    std::vector<uint32_t> edgeUses;
    edgeFirst.reserve(halfedgeCount / 2 + 16);
    edgeSecond.reserve(halfedgeCount / 2 + 16);
    edgeUses.reserve(halfedgeCount / 2 + 16);

    MeshTopology topo;
    topo.twin.assign(halfedgeCount, kNoHalfedge);
    topo.edgeOfHalfedge.resize(halfedgeCount);

    uint32_t duplicateA = kNoHalfedge, duplicateB = kNoHalfedge;
    uint32_t nonManifoldEdge = kNoHalfedge;
    uint32_t orientationA = kNoHalfedge, orientationB = kNoHalfedge;

    for (uint32_t h = 0; h < halfedgeCount; ++h) {
        const uint32_t from = halfedgeOrigin(mesh, h), to = halfedgeTarget(mesh, h);
        const uint64_t key = edgeKey(from, to);
        size_t slot = mixHash(key) & mask;
        while (slotKey[slot] != kEmptyKey && slotKey[slot] != key) slot = (slot + 1) & mask;
        if (slotKey[slot] == kEmptyKey) {
            slotKey[slot] = key;
            slotEdge[slot] = uint32_t(edgeFirst.size());
            topo.edgeOfHalfedge[h] = uint32_t(edgeFirst.size());
            edgeFirst.push_back(h);
            edgeSecond.push_back(kNoHalfedge);
            edgeUses.push_back(1);
            continue;
        }
        const uint32_t e = slotEdge[slot];
        topo.edgeOfHalfedge[h] = e;
        const uint32_t first = edgeFirst[e];
        // Duplicates are compared against the edge's first two faces, so a duplicate added to a
        // closed mesh (third use of its edges) is still named as a duplicate.
        for (uint32_t other : {first, edgeSecond[e]}) {
            if (other != kNoHalfedge && duplicateA == kNoHalfedge &&
                sameVertexSet(mesh, other, h)) {
                duplicateA = other;
                duplicateB = h;
            }
        }
        if (++edgeUses[e] == 2) {
            edgeSecond[e] = h;
            if (halfedgeOrigin(mesh, first) == from) {
                if (orientationA == kNoHalfedge) {
                    orientationA = first;
                    orientationB = h;
                }
            } else {
                topo.twin[first] = h;
                topo.twin[h] = first;
            }
        } else if (nonManifoldEdge == kNoHalfedge) {
            nonManifoldEdge = e;
        }
    }
    topo.edgeCount = uint32_t(edgeFirst.size());

    if (duplicateA != kNoHalfedge) {
        const auto& tri = mesh.triangles[duplicateB / 3];
        return topologyError(mesh, describeTriangle(mesh, duplicateB / 3) + ": duplicate face: " +
                                       describeTriangle(mesh, duplicateA / 3) + " has the same vertices " +
                                       std::to_string(tri[0]) + ", " + std::to_string(tri[1]) + ", " +
                                       std::to_string(tri[2]));
    }
    if (nonManifoldEdge != kNoHalfedge) {
        const uint32_t first = edgeFirst[nonManifoldEdge];
        const uint32_t a = halfedgeOrigin(mesh, first), b = halfedgeTarget(mesh, first);
        // Name the first three triangles on the edge: rescan (only on this error path).
        std::string names;
        int named = 0;
        for (uint32_t h = 0; h < halfedgeCount && named < 3; ++h) {
            if (topo.edgeOfHalfedge[h] != nonManifoldEdge) continue;
            names += (named ? ", " : "") + describeTriangle(mesh, h / 3);
            ++named;
        }
        return topologyError(mesh, "non-manifold edge between vertices " + std::to_string(a) + " and " +
                                       std::to_string(b) + ": shared by " +
                                       std::to_string(edgeUses[nonManifoldEdge]) +
                                       " faces (at most 2 allowed): " + names + (edgeUses[nonManifoldEdge] > 3 ? ", ..." : ""));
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
