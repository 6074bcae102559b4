// The meshes-from-the-wild target: every file of tests/data/wild that holds triangles is read
// leniently, repaired (loadMesh), and builds exactly G1 on its interior edges with both
// constructions; the others are rejected with a message naming the file. Nothing crashes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "quintess/g1_quintic.h"
#include "quintess/load_patches.h"

namespace quintess::test {

namespace {

namespace fs = std::filesystem;

const std::string kWild = QUINTESS_TEST_DATA_DIR "/wild";

// Files without a usable surface, and the start of what they must say.
const std::map<std::string, std::string> kRejected = {
    {"gltf/bad_index.gltf", "index 9 at element 5 out of range"},
    {"gltf/bad_uri.gltf", "is not supported"},
    {"gltf/draco_required.gltf", "required extension"},
    {"gltf/lines_only.gltf", "no triangles"},
    {"gltf/missing_buffer.gltf", "not found"},
    {"gltf/nan_position.gltf", "non-finite value"},
    {"gltf/node_twice.gltf", "reached twice"},
    {"gltf/short_buffer.gltf", "Failed to decode"},
    {"gltf/short_view.gltf", "do not fit in buffer view"},
    {"gltf/wrong_component_type.gltf", "component type"},
    {"stl/empty_solid.stl", "no triangles"},
    {"stl/nan_vertex.stl", "coordinate is NaN"},
    {"stl/truncated_binary.stl", "truncated"},
    {"repair/moebius.obj", "non-orientable surface"},
    {"assimp/glTF-Asset-Generator/Mesh_PrimitiveMode_00.gltf", "no triangles"},
    {"assimp/glTF-Asset-Generator/Mesh_PrimitiveMode_01.gltf", "no triangles"},
    {"assimp/glTF-Asset-Generator/Mesh_PrimitiveMode_02.gltf", "no triangles"},
    {"assimp/glTF-Asset-Generator/Mesh_PrimitiveMode_03.gltf", "no triangles"},
    {"assimp/glTF-Asset-Generator/Mesh_PrimitiveMode_07.gltf", "no triangles"},
    {"assimp/glTF-Asset-Generator/Mesh_PrimitiveMode_08.gltf", "no triangles"},
    {"assimp/glTF-Asset-Generator/Mesh_PrimitiveMode_09.gltf", "no triangles"},
    {"assimp/glTF-Asset-Generator/Mesh_PrimitiveMode_10.gltf", "no triangles"},
};

// The global construction's known failure: regr01.obj holds a closed triangular prism 400 long
// and 0.01 thick (6 vertices, 8 triangles) that the G1 solve cannot satisfy even read strictly
// on its own; the local construction builds it.
const std::map<std::string, std::string> kGlobalFails = {
    {"assimp/regr01.obj", "the G1 equations of the edge between vertices 1409 and 1412 could not be satisfied"},
};

std::vector<std::string> corpus() {
    std::vector<std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(kWild)) {
        const std::string path = entry.path().string();
        if (entry.is_regular_file() && isMeshPath(path)) files.push_back(path.substr(kWild.size() + 1));
    }
    std::sort(files.begin(), files.end());
    return files;
}

} // namespace

TEST(WildCorpus, EveryFileWithTrianglesRepairsAndBuildsExactlyG1) {
    const std::vector<std::string> files = corpus();
    EXPECT_GE(files.size(), 60u);
    uint32_t built = 0, repaired = 0;
    for (const std::string& file : files) {
        SCOPED_TRACE(file);
        const std::string path = kWild + "/" + file;
        MeshInputReport report;
        Result<TriangleMesh> mesh = loadMesh(path, {}, &report);
        if (const auto rejected = kRejected.find(file); rejected != kRejected.end()) {
            ASSERT_FALSE(mesh.ok());
            EXPECT_EQ(mesh.error().message.rfind(path, 0), 0u) << mesh.error().message;
            EXPECT_NE(mesh.error().message.find(rejected->second), std::string::npos) << mesh.error().message;
            continue;
        }
        ASSERT_TRUE(mesh.ok()) << mesh.error().message;
        repaired += report.repair.changed();
        for (G1Construction construction : {G1Construction::Global, G1Construction::Local}) {
            G1Options options;
            options.construction = construction;
            Result<PatchTable> table = buildG1Patches(*mesh, options);
            if (construction == G1Construction::Global && kGlobalFails.count(file)) {
                ASSERT_FALSE(table.ok()) << "fixed: remove it from kGlobalFails";
                EXPECT_NE(table.error().message.find(kGlobalFails.at(file)), std::string::npos) << table.error().message;
                continue;
            }
            ASSERT_TRUE(table.ok()) << g1ConstructionName(construction) << ": " << table.error().message;
            const G1CheckReport check = checkG1Table(*table);
            EXPECT_LE(check.g1MaxAngleRad, 1e-9) << g1ConstructionName(construction);
            EXPECT_LE(check.c0MaxGap, 1e-12) << g1ConstructionName(construction);
            EXPECT_LE(check.interpMaxError, 1e-12) << g1ConstructionName(construction);
            ++built;
        }
    }
    std::printf("wild corpus: %zu files, %u builds, %u repaired\n", files.size(), built, repaired);
    EXPECT_GE(repaired, 15u);
}

TEST(WildCorpus, TheIssuesAssetsNeedTheirRepairs) {
    // what `quintess g1` refused before the repair, and what the repair now does
    struct Case { const char* file; const char* summary; };
    const Case cases[] = {
        {"assimp/Wuson.off", "repaired: 1080 vertices welded, 1 bowtie vertex split"},
        {"assimp/WusonOBJ.obj", "repaired: 6 bowtie vertices split, 17 folding normals tilted, 19 folded fans split by creases"},
        {"assimp/spider.obj", "repaired: 40 vertices welded, 56 degenerate triangles removed (56 edge collapses), "
                              "4 triangles flipped to a consistent orientation, 2 folding normals tilted"},
        {"assimp/Wuson.ply", "repaired: 9064 vertices welded, 5 bowtie vertices split"},
        {"assimp/sphereWithHole.stl", "repaired: 2 bowtie vertices split"},
        {"assimp/3DSMaxExport.STL", "repaired: 16 non-manifold edges split, 16 bowtie vertices split"},
    };
    for (const Case& c : cases) {
        MeshInputReport report;
        Result<TriangleMesh> mesh = loadMesh(kWild + "/" + c.file, {}, &report);
        ASSERT_TRUE(mesh.ok()) << c.file << ": " << mesh.error().message;
        EXPECT_EQ(repairSummary(report.repair), c.summary) << c.file;
        EXPECT_FALSE(loadMesh(kWild + "/" + c.file, {.strict = true}).ok() &&
                     buildTopology(*loadMesh(kWild + "/" + c.file, {.strict = true})).ok())
            << c.file << " needs no repair";
    }
}

TEST(WildCorpus, SplitNormalsBuildFlatSheetsMeetingAtCreases) {
    // a cube with split normals: 6 flat G1 sheets (2 triangles each) with creases at the 12 edges
    for (const char* file : {"gltf/cube_split_normals.gltf", "repair/cube_split_normals.obj", "repair/smoothing_groups.obj"}) {
        SCOPED_TRACE(file);
        Result<TriangleMesh> cube = loadMesh(kWild + "/" + file);
        ASSERT_TRUE(cube.ok()) << cube.error().message;
        Result<PatchTable> table = buildG1Patches(*cube);
        ASSERT_TRUE(table.ok()) << table.error().message;
        uint32_t creases = 0;
        for (const PatchEdge& e : table->edges) creases += (e.flags & kEdgeCrease) != 0;
        EXPECT_EQ(creases, 24u);  // per half-edge
        const G1CheckReport check = checkG1Table(*table);
        EXPECT_LE(check.g1MaxAngleRad, 1e-12);
        EXPECT_LE(check.surfaceExcursion, 1e-12);  // flat faces
        EXPECT_LE(check.normalMaxAngleRad, 1e-12);
    }
    // a sphere with smooth normals: no crease
    Result<TriangleMesh> sphere = loadMesh(kWild + "/gltf/sphere_smooth.glb");
    ASSERT_TRUE(sphere.ok());
    Result<PatchTable> table = buildG1Patches(*sphere);
    ASSERT_TRUE(table.ok()) << table.error().message;
    for (const PatchEdge& e : table->edges) EXPECT_EQ(e.flags & kEdgeCrease, 0u);
    EXPECT_LE(checkG1Table(*table).g1MaxAngleRad, 1e-9);
}

} // namespace quintess::test
