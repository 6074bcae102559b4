// Internal: the format-specific parsers behind quintess::parseMesh / readMesh.
#pragma once

#include <string>
#include <string_view>

#include "quintess/mesh.h"

namespace quintess::mesh {

Result<TriangleMesh> parseObj(std::string_view bytes, const std::string& name);
Result<TriangleMesh> parseOff(std::string_view bytes, const std::string& name);
Result<TriangleMesh> parsePly(std::string_view bytes, const std::string& name);

} // namespace quintess::mesh
