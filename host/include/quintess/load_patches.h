// quintess — any input the tools accept, as a patch table built with default options:
//   a mesh (.obj/.off/.ply)  G1 quintics ("g1": buildG1Patches), G1 Gregory triangles ("local": the
//                            local construction), PN triangles ("pn":
//                            buildPNTriangles with NormalMode::Auto corner normals) or the flat
//                            mesh ("flat": buildFlatPatches)
//   a BB JSON grid (.json)   the document `quintess bb` reads: readBBSplineJson + buildBBSpline
//   anything else            a patch file (readPatchFile)
// Bad input comes back as an Error naming the file; nothing exits.
#pragma once

#include <string>

#include "quintess/patch_table.h"
#include "quintess/status.h"

namespace quintess {

/// ".obj" etc., lower case; "" when the file name has no extension.
std::string fileExtension(const std::string& path);

/// True for the mesh extensions (.obj, .off, .ply).
bool isMeshPath(const std::string& path);

/// Loads `path` as above; `meshPatches` ("g1", "local", "pn", "flat"; anything else is an Error) applies
/// to mesh inputs only.
Result<PatchTable> loadPatches(const std::string& path, const std::string& meshPatches = "g1");

} // namespace quintess
