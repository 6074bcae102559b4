// Internal: the format-specific parsers behind quintess::parseMesh / readMesh.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "quintess/mesh.h"

namespace quintess::mesh {

Result<TriangleMesh> parseObj(std::string_view bytes, const std::string& name, const MeshReadOptions& options);
Result<TriangleMesh> parseOff(std::string_view bytes, const std::string& name, const MeshReadOptions& options);
Result<TriangleMesh> parsePly(std::string_view bytes, const std::string& name, const MeshReadOptions& options);
Result<TriangleMesh> parseStl(std::string_view bytes, const std::string& name, const MeshReadOptions& options);
/// `binary`: a .glb container, else a .gltf JSON document.
Result<TriangleMesh> parseGltf(std::string_view bytes, bool binary, const std::string& name,
                               const MeshReadOptions& options);

/// Triangle corners given by position (3 per triangle) as an indexed mesh: corners at
/// bit-identical positions (0 and -0 alike) share one vertex, numbered in order of first use.
/// Sets mesh.positions and mesh.triangles.
void weldCorners(const std::vector<glm::dvec3>& cornerPositions, TriangleMesh& mesh);

} // namespace quintess::mesh
