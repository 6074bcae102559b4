// quintess — triangle mesh input (OBJ, OFF, PLY, STL, glTF 2.0) and its topology.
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
    /// Per-corner normals from the file (OBJ vn, PLY nx/ny/nz, glTF NORMAL); empty when the file
    /// has none, otherwise 3 per triangle, in corner order. Unit length, except for the
    /// zero-length or non-finite ones a lenient read keeps (MeshReadOptions::strict) for
    /// repairMesh to replace.
    std::vector<glm::dvec3> cornerNormals;
    /// Face-varying attributes (texture coordinates, colours), each with values for every corner.
    std::vector<MeshAttribute> attributes;
    /// Per triangle: its smoothing group (OBJ `s N`; `s off` is group 0), empty when the file
    /// has none. An edge between triangles of different groups is a hard edge (markCreases).
    std::vector<uint32_t> smoothingGroups;
    /// For each triangle, the index of the file's face (polygon) it came from, in file order
    /// (STL: the facet; glTF: the triangle, counted over the primitives in scene order).
    std::vector<uint32_t> sourceFace;
    /// For each triangle, the 1-based line of the file's face (0 for binary files).
    std::vector<uint32_t> sourceLine;
    /// The file the mesh was read from (empty for generated meshes); prefixes topology errors.
    std::string sourceName;
};

/// Mesh file formats understood by parseMesh (readMesh picks one by extension).
enum class MeshFormat { Obj, Off, Ply, Stl, Gltf, Glb };

/// How the readers treat what repairMesh (quintess/mesh_repair.h) can fix.
struct MeshReadOptions {
    /// true: zero-length or non-finite file normals, PLY header lines that are no PLY keyword,
    /// and faces of fewer than 3 vertices (points and lines) are errors. false (for use with
    /// repairMesh): such normals are kept as read, for repairMesh to replace; the header lines
    /// and the faces are skipped, each with a warning.
    bool strict = true;
    /// Receives one line per warning (skipped lines, faces and glTF primitives, ignored data);
    /// may be null.
    std::vector<std::string>* warnings = nullptr;
};

/// Reads OBJ, OFF, PLY (ASCII or binary little-endian), STL (ASCII or binary) or glTF 2.0
/// (.gltf, .glb), chosen by extension, case-insensitive. Errors name the file, the line (or byte
/// offset, or glTF object) and what is wrong, as "file:line: what" or "file: byte N: what".
///
/// Common rules of the readers:
/// - A UTF-8 byte-order mark is skipped; lines may end in LF or CRLF; lines may be arbitrarily long.
/// - Coordinates and normals must be finite with magnitude <= 1e30 (later stages square and cube
///   lengths; larger values overflow or lose all precision): NaN, Inf, 1e308 are errors (normals:
///   see MeshReadOptions::strict).
/// - File normals must be non-zero; they are stored normalized.
/// - Polygons with n > 3 vertices are triangulated as a fan from their first vertex:
///   (0,1,2), (0,2,3), ..., (0,n-2,n-1); each triangle's sourceFace is the polygon's index and
///   sourceLine its line. Faces with fewer than 3 vertices and out-of-range indices are errors.
///   Topological checks (repeated vertices, degenerate or duplicate faces, ...) are left to
///   buildTopology, whose errors name the same face and line.
/// - Declared counts (OFF, PLY, STL, glTF) are checked against the file size before anything is
///   allocated.
///
/// OBJ: `v x y z [w | r g b]`, `vt u [v [w]]`, `vn x y z`, `f` with corners v, v/vt, v//vn or
/// v/vt/vn; 1-based indices, negative ones relative to the elements defined so far, positive
/// ones may refer to vertices (texture coordinates) defined later. Either every face corner has
/// a normal index (-> cornerNormals) or none does (a mix is an error). Likewise for texture
/// coordinates (-> attribute "uv"): a mix is an error in a strict read, and drops them with a
/// warning otherwise; an index out of range and a non-finite u or v are errors. `v x y z r g b`
/// on every vertex gives attribute "color" (alpha 1; with some vertices uncoloured the colours
/// are dropped with a warning). `s N` / `s off` set the smoothing group of the faces that
/// follow (-> smoothingGroups, when the file has an `s` statement). Ignored: vp, o, g, usemtl,
/// mtllib, l, p, comments, and the free-form geometry statements; any other statement is an
/// error. No `\` line continuation.
/// OFF: optional `[C][N]OFF` keyword (counts may follow it on the same line), then `V F [E]`,
/// V vertex lines (x y z, then nx ny nz for NOFF, then r g b [a] for COFF), F face lines
/// (n i0 .. in-1, 0-based, then an optional colour r g b [a]); `#` comments. NOFF normals become
/// cornerNormals. Colours (integers 0..255, or numbers in [0, 1] when a token has a '.' or an
/// exponent) become attribute "color": COFF's vertex colours, else the face colours when every
/// face has one.
/// PLY: `format ascii 1.0` or `binary_little_endian 1.0` (big-endian is rejected). Element
/// `vertex` with x, y, z (and optionally nx, ny, nz) of any numeric type; element `face` with a
/// list `vertex_indices` (or `vertex_index`) of any integer count and index types; texture
/// coordinates (-> "uv") as vertex properties `s t`, `u v`, `texture_u texture_v` or
/// `texture_s texture_t`, or as a float face list `texcoord` (2 values per corner, else all the
/// file's face lists are ignored with a warning; they win over vertex ones); colours (-> "color") `red green blue [alpha]`, integer types scaled by their
/// largest value (uchar: 255), float ones as given. Every other element and property is skipped. ASCII PLY holds one element instance per line.
/// STL: ASCII (`solid`, `facet normal`, `outer loop`, `vertex x y z` ..., `endloop`, `endfacet`,
/// `endsolid`; several solids are one mesh) or binary (80-byte header, u32 count, 50 bytes per
/// triangle), told apart by content: a file whose size is 84 + 50 x its count is binary even when
/// it begins with "solid". Corners at bit-identical positions become one vertex; facet normals and
/// attribute bytes are ignored.
/// glTF 2.0 (tinygltf): every TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN primitive of the
/// default scene's nodes (scene 0 without a default; every mesh when the file has no scenes),
/// in world space (nodes' matrices or TRS composed; normals by the inverse transpose; mirrored
/// nodes' triangles reversed), indexed (u8, u16, u32) or not; POSITION (float), NORMAL (float),
/// TEXCOORD_0 (-> attribute "uv") and COLOR_0 (-> attribute "color", RGBA) as float or normalized
/// integers, sparse accessors included. Vertices at bit-identical world positions are welded into
/// one, their normals and attributes kept per corner. POINTS and LINES primitives are skipped with
/// a warning; a file with no triangles is an error, and so are out-of-range indices, non-finite
/// values, wrong component types, missing or short buffers, bad URIs (the message names the
/// accessor, primitive or buffer) and required extensions other than materials, textures and
/// lights. External buffers are read relative to the file; images are not read. Strip and fan
/// triangles that repeat a vertex or a position (strip joints) are dropped.
Result<TriangleMesh> readMesh(const std::string& path, const MeshReadOptions& options = {});

/// Parses a mesh held in memory; `name` prefixes error messages (readMesh passes the path) and,
/// for glTF, locates external buffers (relative to its directory).
Result<TriangleMesh> parseMesh(std::string_view bytes, MeshFormat format, const std::string& name,
                               const MeshReadOptions& options = {});

} // namespace quintess
