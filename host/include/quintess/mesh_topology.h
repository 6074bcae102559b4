// quintess — half-edge topology of a triangle mesh (normals and creases: mesh_normals.h).
//
// Half-edge h = 3*t + c of triangle t runs from corner c to corner (c+1)%3, i.e. from
// triangles[t][c] to triangles[t][(c+1)%3]. This is also PatchEdge's numbering: edge e of
// patch t is half-edge 3*t + e.
//
// Vocabulary used in every error message: "triangle t" is the t-th triangle after triangulation
// (= patch t), "face f" the f-th face (polygon) of the file, both counted from 0 in file order;
// "line L" is the 1-based line of the file; "vertex v" is counted from 0 (an OBJ index minus 1).
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "quintess/mesh.h"
#include "quintess/mesh_normals.h"

namespace quintess {

constexpr uint32_t kNoHalfedge = UINT32_MAX;

/// Half-edge connectivity of a TriangleMesh (built and validated by buildTopology): a manifold,
/// consistently oriented triangle mesh, possibly with boundaries.
struct MeshTopology {
    /// Opposite half-edge of each half-edge (3 per triangle), kNoHalfedge on a boundary.
    std::vector<uint32_t> twin;
    /// Per vertex: one outgoing half-edge. For a boundary vertex, the outgoing boundary half-edge
    /// (the one whose twin is kNoHalfedge), so a fan walk from it visits every incident triangle.
    /// kNoHalfedge for an unreferenced vertex (only when TopologyOptions allows them).
    std::vector<uint32_t> vertexHalfedge;
    /// Per vertex: 1 when the vertex lies on a boundary (has an outgoing boundary half-edge).
    std::vector<uint8_t> isBoundaryVertex;
    /// Per half-edge: index of its undirected edge, in [0, edgeCount); a half-edge and its twin
    /// share one. Edges are numbered in order of first appearance (half-edge order).
    std::vector<uint32_t> edgeOfHalfedge;
    /// Number of undirected edges (interior edges count once).
    uint32_t edgeCount = 0;

    /// The triangle that half-edge h belongs to.
    static uint32_t triangleOf(uint32_t h) { return h / 3; }
    /// The next half-edge in h's triangle (starts where h ends).
    static uint32_t next(uint32_t h) { return h - h % 3 + (h % 3 + 1) % 3; }
    /// The previous half-edge in h's triangle (ends where h starts).
    static uint32_t prev(uint32_t h) { return h - h % 3 + (h % 3 + 2) % 3; }

    /// The next outgoing half-edge around the origin vertex of outgoing half-edge h:
    /// twin(prev(h)): for counter-clockwise triangles the fan is walked counter-clockwise seen
    /// from outside (target(next) follows target(h) in the 1-ring), from the outgoing boundary
    /// half-edge of a boundary vertex to its last triangle. kNoHalfedge past the boundary. Walking from vertexHalfedge[v] until kNoHalfedge or back to the start visits
    /// every triangle around v exactly once.
    uint32_t nextAroundOrigin(uint32_t h) const { return twin[prev(h)]; }
};

/// Origin and target vertex of half-edge h.
inline uint32_t halfedgeOrigin(const TriangleMesh& mesh, uint32_t h) {
    return mesh.triangles[h / 3][h % 3];
}
inline uint32_t halfedgeTarget(const TriangleMesh& mesh, uint32_t h) {
    return mesh.triangles[h / 3][(h % 3 + 1) % 3];
}

/// What buildTopology accepts beyond a clean manifold mesh.
struct TopologyOptions {
    /// Unreferenced (isolated) vertices: when true they are accepted and kept — indices are not
    /// renumbered, the vertex gets vertexHalfedge = kNoHalfedge and isBoundaryVertex = 0, and
    /// every per-vertex loop must skip it (or call removeUnreferencedVertices() first). When
    /// false, buildTopology fails naming the first unreferenced vertex.
    bool allowUnreferencedVertices = true;
};

/// Builds the half-edge structure, validating first: index range, finite positions, faces with
/// repeated vertices, zero-area triangles (area <= 1e-12 * longest edge squared), duplicate faces
/// (same three vertices in any order), non-manifold edges (> 2 faces) and vertices (bowties:
/// more than one fan), inconsistent orientation (two faces traversing an edge in the same
/// direction), unreferenced vertices (see TopologyOptions). The first problem in that order is
/// reported; errors name the file, the triangle/face/line and the vertex. Time: linear in the
/// triangles (a counting sort of the half-edges by lower vertex, then a sort within each vertex's
/// bucket: O(k log k) at a vertex of valence k).
Result<MeshTopology> buildTopology(const TriangleMesh& mesh, const TopologyOptions& options = {});

/// Removes vertices that no triangle references, renumbering triangles; returns the number
/// removed. Per-corner data (cornerNormals, sourceFace, sourceLine) is unchanged.
/// Precondition: every index is < positions.size().
uint32_t removeUnreferencedVertices(TriangleMesh& mesh);

} // namespace quintess
