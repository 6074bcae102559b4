// Internal: how mesh elements are named in error messages (vocabulary in mesh_topology.h).
#pragma once

#include <cstdint>
#include <string>

#include "quintess/mesh.h"

namespace quintess::mesh {

/// "name: " or "" for a mesh without a source name.
inline std::string meshPrefix(const TriangleMesh& mesh) {
    return mesh.sourceName.empty() ? std::string() : mesh.sourceName + ": ";
}

/// "triangle 5 (face 3, line 17)"; binary files (line 0) report the face only, generated meshes
/// (no sourceFace/sourceLine) the triangle only.
inline std::string describeTriangle(const TriangleMesh& mesh, uint32_t t) {
    std::string s = "triangle " + std::to_string(t);
    const bool hasFace = t < mesh.sourceFace.size();
    const bool hasLine = t < mesh.sourceLine.size() && mesh.sourceLine[t] != 0;
    if (hasFace || hasLine) {
        s += " (";
        if (hasFace) s += "face " + std::to_string(mesh.sourceFace[t]);
        if (hasFace && hasLine) s += ", ";
        if (hasLine) s += "line " + std::to_string(mesh.sourceLine[t]);
        s += ")";
    }
    return s;
}

} // namespace quintess::mesh
