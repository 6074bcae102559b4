// quintess — half-edge topology of a triangle mesh, vertex normals, crease edges.
//
// Half-edge h = 3*t + c of triangle t runs from corner c to corner (c+1)%3, i.e. from
// triangles[t][c] to triangles[t][(c+1)%3]. This is also PatchEdge's numbering: edge e of
// patch t is half-edge 3*t + e.
#pragma once

#include <cstdint>
#include <vector>

#include "quintess/mesh.h"

namespace quintess {

constexpr uint32_t kNoHalfedge = UINT32_MAX;

struct MeshTopology {
    /// Opposite half-edge of each half-edge (3 per triangle), kNoHalfedge on a boundary.
    std::vector<uint32_t> twin;
    /// Per vertex: one outgoing half-edge. For a boundary vertex, the outgoing boundary half-edge
    /// (the one whose twin is kNoHalfedge), so a fan walk from it visits every incident triangle.
    std::vector<uint32_t> vertexHalfedge;
    std::vector<uint8_t> isBoundaryVertex;
    uint32_t edgeCount = 0;

    static uint32_t triangleOf(uint32_t h) { return h / 3; }
    static uint32_t next(uint32_t h) { return h - h % 3 + (h % 3 + 1) % 3; }
    static uint32_t prev(uint32_t h) { return h - h % 3 + (h % 3 + 2) % 3; }
};

struct TopologyOptions {
    /// Remove unreferenced vertices instead of rejecting them (indices are then renumbered).
    bool allowUnreferencedVertices = true;
};

/// Builds the half-edge structure, validating first: index range, faces with repeated vertices,
/// zero-area triangles, duplicate faces, non-manifold edges (> 2 faces) and vertices (bowties),
/// inconsistent orientation. Errors name the face (file order) and vertex.
Result<MeshTopology> buildTopology(const TriangleMesh& mesh, const TopologyOptions& options = {});

enum class NormalMode { Auto, File, Angle, Area, Loop };

/// Per half-edge crease flags (1 = crease) from a dihedral-angle threshold in degrees: an
/// interior edge is a crease when the angle between its two face normals exceeds the threshold.
/// A negative threshold marks no creases.
std::vector<uint8_t> markCreaseEdges(const TriangleMesh& mesh, const MeshTopology& topo,
                                     double creaseAngleDegrees);

/// One unit normal per triangle corner (3 per triangle). Within the fan of a vertex, corners in
/// the same sector (bounded by crease edges or the boundary) share one normal; without creases
/// that is the vertex normal. Auto = File when the mesh has normals, else Angle. Loop = the
/// tangent plane of OpenSubdiv's Loop limit surface at the vertex.
Result<std::vector<glm::dvec3>> computeCornerNormals(const TriangleMesh& mesh,
                                                     const MeshTopology& topo, NormalMode mode,
                                                     const std::vector<uint8_t>& creases);

} // namespace quintess
