// quintess — vertex normals and crease edges of a triangle mesh: crease flags per half-edge,
// the sectors they cut vertex fans into, and one normal per triangle corner.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "quintess/mesh.h"

namespace quintess {

struct MeshTopology;

enum class NormalMode {
    Auto,   ///< File when the mesh has corner normals, else Angle.
    File,   ///< The file's normals (OBJ vn, PLY/NOFF vertex normals); an error when there are none.
    Angle,  ///< Face normals weighted by the corner angle (Thuermer & Wuethrich 1998).
    Area,   ///< Face normals weighted by the triangle area (cross products summed).
    Loop,   ///< The tangent plane of OpenSubdiv's Loop limit surface (see computeCornerNormals).
    Sphere, ///< Max's weights (N. Max, "Weights for computing vertex normals from facet
            ///< normals", JGT 4(2), 1999): cross products over the squared edge lengths. Exact
            ///< when the vertex and its neighbours lie on a sphere.
};

/// Parses the CLI spelling of a mode: "auto", "file", "angle", "area", "loop" or "sphere"; the
/// error lists the valid names.
Result<NormalMode> parseNormalMode(std::string_view name);
/// The CLI spelling of a mode ("auto", "file", "angle", "area", "loop", "sphere").
const char* normalModeName(NormalMode mode);

/// Per half-edge crease flags (1 = crease) from a dihedral-angle threshold in degrees: an
/// interior edge is a crease when the angle between its two face normals exceeds the threshold.
/// Both half-edges of an edge get the same flag; boundary half-edges are never creases (a
/// boundary already ends every sector). A negative threshold marks no creases.
std::vector<uint8_t> markCreaseEdges(const TriangleMesh& mesh, const MeshTopology& topo,
                                     double creaseAngleDegrees);

/// Adds to `creases` (per half-edge, resized to 3 per triangle if empty) every interior edge
/// across which the file's corner normals differ by more than `toleranceRadians` at either end —
/// the hard edges a file expresses by splitting normals. Use it before computeCornerNormals in
/// File mode to keep them (otherwise File mode averages the normals of each sector).
/// Precondition: mesh.cornerNormals has 3 per triangle.
void markFileNormalCreases(const TriangleMesh& mesh, const MeshTopology& topo,
                           std::vector<uint8_t>& creases, double toleranceRadians = 1e-6);

/// Adds to `creases` (per half-edge, resized to 3 per triangle if empty) every interior edge
/// between triangles of different smoothing groups (TriangleMesh::smoothingGroups; none when
/// the mesh has no groups).
void markSmoothingGroupCreases(const TriangleMesh& mesh, const MeshTopology& topo, std::vector<uint8_t>& creases);

/// The creases of a build: the dihedral-angle ones (markCreaseEdges) and, when `mode` is File
/// or Auto, the hard edges the file authors: split file normals (markFileNormalCreases, when
/// the mesh has normals) and smoothing group borders (markSmoothingGroupCreases).
std::vector<uint8_t> markCreases(const TriangleMesh& mesh, const MeshTopology& topo, double creaseAngleDegrees,
                                 NormalMode mode);

/// Sectors of the vertex fans: corner c of triangle t (= the origin of half-edge 3t+c) gets a
/// sector id; corners of one vertex share an id unless a crease edge separates them in the fan
/// (a vertex with n >= 2 crease edges has n sectors; with 0 or 1 it has one). Ids are dense in
/// [0, *sectorCount), numbered vertex by vertex, each fan in walk order from vertexHalfedge.
/// `creases` is per half-edge, or empty for none.
std::vector<uint32_t> computeCornerSectors(const TriangleMesh& mesh, const MeshTopology& topo,
                                           const std::vector<uint8_t>& creases, uint32_t* sectorCount);

/// One unit normal per triangle corner (3 per triangle). Within the fan of a vertex, corners in
/// the same sector (bounded by crease edges or the boundary, see computeCornerSectors) share one
/// normal computed from that sector's faces only; without creases that is the vertex normal.
/// - File: the normalized sum of the file normals of the sector's corners. When they disagree
///   (a file with hard edges that are not in `creases`) they are averaged, not reported; call
///   markFileNormalCreases first to split there instead. Error when the mesh has no normals, or
///   when a sector's normals cancel out.
/// - Loop: OpenSubdiv Far (TopologyRefinerFactory<TopologyDescriptor>, Sdc::SCHEME_LOOP,
///   boundary interpolation VTX_BOUNDARY_EDGE_AND_CORNER) gives the limit tangents at level 0
///   (PrimvarRefiner::Limit); normal = cross(tan1, tan2). Vertices with one sector (smooth,
///   boundary, or a dart: one crease edge) use the mesh as is; the sectors of vertices with
///   several come from the mesh cut along the creases (one vertex per sector), where each
///   sector ends at boundary edges. An infinitely sharp crease in Loop follows the boundary
///   rules, so this is the limit normal of the creased surface on each side.
/// `creases` is per half-edge, or empty for none. The topology must come from buildTopology
/// of the same mesh (it is validated there: OpenSubdiv is never given unchecked indices).
Result<std::vector<glm::dvec3>> computeCornerNormals(const TriangleMesh& mesh,
                                                     const MeshTopology& topo, NormalMode mode,
                                                     const std::vector<uint8_t>& creases);

} // namespace quintess
