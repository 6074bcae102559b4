// quintess — triangle mesh input (OBJ, OFF, PLY) and its topology.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "quintess/status.h"

namespace quintess {

/// A face-varying attribute of a mesh: `components` values per triangle corner, so that a
/// corner's values may differ across an edge (a UV seam) while the positions are shared.
/// Well-known names: "uv" (texture coordinates, 2 components), "color" (linear RGBA in [0, 1],
/// 4 components).
struct MeshAttribute {
    /// The attribute's name.
    std::string name;
    /// Values per corner (1 to 4).
    uint32_t components = 0;
    /// components * 3 values per triangle, in triangle and corner order.
    std::vector<double> values;
};

/// A triangle mesh as read from a file, after triangulation of polygons.
struct TriangleMesh {
    /// Vertex positions.
    std::vector<glm::dvec3> positions;
    /// Vertex indices of each triangle (counter-clockwise seen from outside), 0-based.
    std::vector<std::array<uint32_t, 3>> triangles;
    /// Per-corner normals from the file (OBJ vn, PLY nx/ny/nz); empty when the file has none,
    /// otherwise 3 per triangle, in corner order.
    std::vector<glm::dvec3> cornerNormals;
    /// Face-varying attributes (texture coordinates, colours), each with values for every corner.
    std::vector<MeshAttribute> attributes;
    /// For each triangle, the index of the file's face (polygon) it came from, in file order.
    std::vector<uint32_t> sourceFace;
    /// For each triangle, the 1-based line of the file's face (0 for binary files).
    std::vector<uint32_t> sourceLine;
    /// The file the mesh was read from (empty for generated meshes); prefixes topology errors.
    std::string sourceName;
};

/// Mesh file formats understood by parseMesh (readMesh picks one by extension).
enum class MeshFormat { Obj, Off, Ply };

/// Reads OBJ, OFF or PLY (ASCII or binary little-endian), chosen by extension, case-insensitive.
/// Errors name the file, the line (or byte offset) and what is wrong, as "file:line: what" or
/// "file: byte N: what".
///
/// Common rules of the three readers:
/// - A UTF-8 byte-order mark is skipped; lines may end in LF or CRLF; lines may be arbitrarily long.
/// - Coordinates and normals must be finite with magnitude <= 1e30 (later stages square and cube
///   lengths; larger values overflow or lose all precision): NaN, Inf, 1e308 are errors.
/// - File normals must be non-zero; they are stored normalized.
/// - Polygons with n > 3 vertices are triangulated as a fan from their first vertex:
///   (0,1,2), (0,2,3), ..., (0,n-2,n-1); each triangle's sourceFace is the polygon's index and
///   sourceLine its line. Faces with fewer than 3 vertices and out-of-range indices are errors.
///   Topological checks (repeated vertices, degenerate or duplicate faces, ...) are left to
///   buildTopology, whose errors name the same face and line.
/// - Declared counts (OFF, PLY) are checked against the file size before anything is allocated.
///
/// OBJ: `v x y z [w | r g b]`, `vn x y z`, `f` with corners v, v/vt, v//vn or v/vt/vn; 1-based
/// indices, negative ones relative to the elements defined so far, positive ones may refer to
/// vertices defined later. Either every face corner has a normal index (-> cornerNormals) or
/// none does (a mix is an error). Ignored: vt, vp, o, g, s, usemtl, mtllib, l, p, comments, and
/// the free-form geometry statements; any other statement is an error. No `\` line continuation.
/// OFF: optional `[C][N]OFF` keyword (counts may follow it on the same line), then `V F [E]`,
/// V vertex lines (x y z, then nx ny nz for NOFF, then ignored colours), F face lines
/// (n i0 .. in-1, 0-based, then ignored colours); `#` comments. NOFF normals become cornerNormals.
/// PLY: `format ascii 1.0` or `binary_little_endian 1.0` (big-endian is rejected). Element
/// `vertex` with x, y, z (and optionally nx, ny, nz) of any numeric type; element `face` with a
/// list `vertex_indices` (or `vertex_index`) of any integer count and index types; every other
/// element and property is skipped. ASCII PLY holds one element instance per line.
Result<TriangleMesh> readMesh(const std::string& path);

/// Parses a mesh held in memory; `name` prefixes error messages (readMesh passes the path).
Result<TriangleMesh> parseMesh(std::string_view bytes, MeshFormat format, const std::string& name);

} // namespace quintess
