// quintess — the attributes of a mesh (texture coordinates, colours) as patch attributes.
#pragma once

#include <vector>

#include "quintess/mesh.h"
#include "quintess/patch_table.h"

namespace quintess {

/// The mesh's face-varying attributes for a triangle patch table built with one patch per mesh
/// triangle, in triangle order (every builder: G1, local, PN, flat): the values per corner are
/// the same numbers, so a UV seam changes no control point.
inline std::vector<PatchAttribute> patchAttributes(const TriangleMesh& mesh) {
    std::vector<PatchAttribute> out;
    out.reserve(mesh.attributes.size());
    for (const MeshAttribute& a : mesh.attributes) out.push_back({a.name, a.components, a.values});
    return out;
}

} // namespace quintess
