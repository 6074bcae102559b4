// Loading any input as a patch table (load_patches.h).
#include "quintess/load_patches.h"

#include <cctype>
#include <utility>
#include <vector>

#include "quintess/bb_spline.h"
#include "quintess/g1_quintic.h"
#include "quintess/mesh.h"
#include "quintess/mesh_repair.h"
#include "quintess/mesh_topology.h"
#include "quintess/pn_triangles.h"

namespace quintess {
namespace {

Result<PatchTable> patchesFromMesh(const std::string& path, const std::string& kind, const MeshInputOptions& options,
                                   MeshInputReport* report) {
    if (kind != "flat" && kind != "pn" && kind != "g1" && kind != "local")
        return Error{"unknown mesh patch kind '" + kind + "' (g1, local, pn or flat)"};
    Result<TriangleMesh> mesh = loadMesh(path, options, report);
    if (!mesh) return mesh.error();
    if (kind == "flat") return buildFlatPatches(*mesh);
    if (kind == "pn") {
        Result<MeshTopology> topo = buildTopology(*mesh);
        if (!topo) return topo.error();
        Result<std::vector<glm::dvec3>> normals = computeCornerNormals(*mesh, *topo, NormalMode::Auto, {});
        if (!normals) return normals.error();
        return buildPNTriangles(*mesh, *topo, *normals);
    }
    if (kind == "local") {
        G1Options g1;
        g1.construction = G1Construction::Local;
        return buildG1Patches(*mesh, g1);
    }
    return buildG1Patches(*mesh);
}

// The BB JSON document of `quintess bb`, parsed and built by the library (bb_spline.h).
Result<PatchTable> patchesFromBBJson(const std::string& path) {
    Result<BBSplineInput> input = readBBSplineJson(path);
    if (!input) return input.error();
    Result<BBSpline> spline = buildBBSpline(*input);
    if (!spline) return Error{"'" + path + "': " + spline.error().message};
    return std::move(spline->table);
}

} // namespace

std::string fileExtension(const std::string& path) {
    const size_t dot = path.find_last_of('.');
    const size_t slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string ext = path.substr(dot);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

bool isMeshPath(const std::string& path) {
    const std::string ext = fileExtension(path);
    for (const char* mesh : {".obj", ".off", ".ply", ".stl", ".gltf", ".glb"})
        if (ext == mesh) return true;
    return false;
}

Result<TriangleMesh> loadMesh(const std::string& path, const MeshInputOptions& options, MeshInputReport* report) {
    MeshInputReport local;
    MeshInputReport& out = report ? *report : local;
    out = {};
    if (options.strict) return readMesh(path);
    Result<TriangleMesh> mesh = readMesh(path, MeshReadOptions{false, &out.warnings});
    if (!mesh) return mesh.error();
    RepairOptions repair;
    repair.weld = options.weld;
    repair.fileNormals = options.normals == NormalMode::File || options.normals == NormalMode::Auto;
    Result<RepairReport> repaired = repairMesh(*mesh, repair);
    if (!repaired) return repaired.error();
    out.repair = std::move(*repaired);
    out.warnings.insert(out.warnings.end(), out.repair.warnings.begin(), out.repair.warnings.end());
    return mesh;
}

Result<PatchTable> loadPatches(const std::string& path, const std::string& meshPatches, const MeshInputOptions& meshOptions,
                               MeshInputReport* meshReport) {
    if (isMeshPath(path)) return patchesFromMesh(path, meshPatches, meshOptions, meshReport);
    if (fileExtension(path) == ".json") return patchesFromBBJson(path);
    return readPatchFile(path);
}

} // namespace quintess
