// quintess — triangle mesh input (OBJ, OFF, PLY) and its topology.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "quintess/status.h"

namespace quintess {

/// A triangle mesh as read from a file, after triangulation of polygons.
struct TriangleMesh {
    std::vector<glm::dvec3> positions;
    std::vector<std::array<uint32_t, 3>> triangles;
    /// Per-corner normals from the file (OBJ vn, PLY nx/ny/nz); empty when the file has none,
    /// otherwise 3 per triangle, in corner order.
    std::vector<glm::dvec3> cornerNormals;
    /// For each triangle, the index of the file's face (polygon) it came from, in file order.
    std::vector<uint32_t> sourceFace;
    /// For each triangle, the 1-based line of the file's face (0 for binary files).
    std::vector<uint32_t> sourceLine;
    /// The file the mesh was read from (empty for generated meshes); prefixes topology errors.
    std::string sourceName;
};

/// Reads OBJ, OFF or PLY (ASCII or binary little-endian), chosen by extension, case-insensitive.
/// Errors name the file, the line (or byte offset) and what is wrong.
Result<TriangleMesh> readMesh(const std::string& path);

} // namespace quintess
