// Loading the inputs `quintess render` and the viewer accept, as a patch table:
//   a mesh (.obj/.off/.ply)  patches built with default options: G1 quintics ("g1"), PN
//                            triangles ("pn") or the flat mesh ("flat")
//   a BB JSON grid (.json)   the document `quintess bb` reads: readBBSplineJson + buildBBSpline
//   anything else            a patch file (readPatchFile)
// Bad input comes back as an Error naming the file; nothing exits.
//
// The logic of tools/quintess/cmd_render.cpp's loadInput, shared by samples/viewer; the CLI's
// copy can be replaced by a call to loadPatches (cmd_render.cpp is still being finished).
#pragma once

#include <string>

#include "quintess/patch_table.h"
#include "quintess/status.h"

namespace quintess::tools {

/// ".obj" etc., lower case; "" when the file name has no extension.
std::string fileExtension(const std::string& path);

/// True for the mesh extensions (.obj, .off, .ply).
bool isMeshPath(const std::string& path);

/// Loads `path` as above; `meshPatches` ("g1", "pn", "flat") applies to mesh inputs only.
Result<PatchTable> loadPatches(const std::string& path, const std::string& meshPatches = "g1");

} // namespace quintess::tools
