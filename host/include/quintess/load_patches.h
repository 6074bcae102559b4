// quintess — any input the tools accept, as a patch table built with default options:
//   a mesh (.obj/.off/.ply/.stl/.gltf/.glb)  G1 quintics ("g1": buildG1Patches), G1 Gregory
//                            triangles ("local": the local construction), PN triangles ("pn": buildPNTriangles with NormalMode::Auto corner normals) or the
//                            flat mesh ("flat": buildFlatPatches); repaired first (loadMesh)
//   a BB JSON grid (.json)   the document `quintess bb` reads: readBBSplineJson + buildBBSpline
//   anything else            a patch file (readPatchFile)
// Bad input comes back as an Error naming the file; nothing exits.
#pragma once

#include <string>
#include <vector>

#include "quintess/mesh.h"
#include "quintess/mesh_normals.h"
#include "quintess/mesh_repair.h"
#include "quintess/patch_table.h"
#include "quintess/status.h"

namespace quintess {

/// ".obj" etc., lower case; "" when the file name has no extension.
std::string fileExtension(const std::string& path);

/// True for the mesh extensions (.obj, .off, .ply, .stl, .gltf, .glb).
bool isMeshPath(const std::string& path);

/// How a mesh input is read (the CLI's --strict, --weld and --normals).
struct MeshInputOptions {
    /// Read strictly and repair nothing: what repairMesh fixes is an error instead.
    bool strict = false;
    /// RepairOptions::weld.
    double weld = 0.0;
    /// The normals the patches will use: file normals are repaired only for File and Auto.
    NormalMode normals = NormalMode::Auto;
};

/// What reading and repairing a mesh input did.
struct MeshInputReport {
    /// The repair (all zero for a strict read).
    RepairReport repair;
    /// The reader's warnings, then the repair's.
    std::vector<std::string> warnings;
};

/// Reads a mesh (readMesh) and, unless options.strict, reads it leniently and repairs it
/// (repairMesh). `report` may be null.
Result<TriangleMesh> loadMesh(const std::string& path, const MeshInputOptions& options = {},
                              MeshInputReport* report = nullptr);

/// Loads `path` as above; `meshPatches` ("g1", "local", "pn", "flat"; anything else is an Error),
/// `meshOptions` and `meshReport` (may be null) apply to mesh inputs only.
Result<PatchTable> loadPatches(const std::string& path, const std::string& meshPatches = "g1",
                               const MeshInputOptions& meshOptions = {}, MeshInputReport* meshReport = nullptr);

} // namespace quintess
