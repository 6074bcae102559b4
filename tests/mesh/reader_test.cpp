// Mesh readers: OBJ, OFF, PLY (ASCII and binary little-endian) on small inline files written to
// temporary paths, and on the shared test meshes.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "quintess/mesh.h"
#include "quintess/mesh_topology.h"
#include "topology_checks.h"

namespace quintess::test {

namespace {

// A private temporary directory, removed when the test program exits.
struct TempDir {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("quintess_mesh_test_" + std::to_string(getpid()));
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
};

std::string writeTemp(const std::string& name, const std::string& bytes) {
    static TempDir temp;
    const auto& dir = temp.path;
    std::filesystem::create_directories(dir);
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

TriangleMesh load(const std::string& name, const std::string& bytes) {
    auto mesh = readMesh(writeTemp(name, bytes));
    EXPECT_TRUE(mesh.ok()) << mesh.error().message;
    return mesh.ok() ? std::move(mesh).value() : TriangleMesh{};
}

template <class T>
void append(std::string& s, T value) {
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));  // x86/ARM: little-endian, as the files we write
    s.append(b, sizeof(T));
}

const std::string kSharedMeshes = QUINTESS_TEST_DATA_DIR "/meshes/";

} // namespace

TEST(ReadObj, AllCornerFormsNegativeIndicesAndPolygonFan) {
    const TriangleMesh m = load("forms.obj",
        "# comment\nmtllib x.mtl\no thing\ng group\ns 1\nusemtl red\n"
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0 1.0\n"
        "vt 0 0\nvt 1 0\nvt 1 1\n"
        "f 1/1 2/2 3/3\n"            // line 15: v/vt
        "f 1/1 3/3 4/2\n"            // line 16: v/vt
        "f -5/1 -1/2 -2/3 -4/-1\n");  // line 17: relative quad (1, 5, 4, 2) -> fan (1,5,4), (1,4,2)
    ASSERT_EQ(m.positions.size(), 5u);
    ASSERT_EQ(m.triangles.size(), 4u);
    EXPECT_EQ(m.triangles[0], (std::array<uint32_t, 3>{0, 1, 2}));
    EXPECT_EQ(m.triangles[1], (std::array<uint32_t, 3>{0, 2, 3}));
    EXPECT_EQ(m.triangles[2], (std::array<uint32_t, 3>{0, 4, 3}));
    EXPECT_EQ(m.triangles[3], (std::array<uint32_t, 3>{0, 3, 1}));
    EXPECT_EQ(m.sourceFace, (std::vector<uint32_t>{0, 1, 2, 2}));
    EXPECT_EQ(m.sourceLine, (std::vector<uint32_t>{15, 16, 17, 17}));
    EXPECT_TRUE(m.cornerNormals.empty());
    EXPECT_EQ(m.positions[4], glm::dvec3(0.5, 1.5, 0));
}

TEST(ReadObj, NormalsPerCornerNormalizedWithBothNormalForms) {
    // A lenient read: corners with and without vt in one file are an error in a strict one.
    std::vector<std::string> warnings;
    Result<TriangleMesh> read = parseMesh(
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 2\nvn 0 3 4\n"
        "f 1//1 2//1 3//2\nf 1/1/1 3/1/-1 4/1/-2\n",
        MeshFormat::Obj, "normals.obj", MeshReadOptions{.strict = false, .warnings = &warnings});
    ASSERT_TRUE(read.ok()) << read.error().message;
    const TriangleMesh& m = *read;
    EXPECT_EQ(warnings.size(), 1u);
    EXPECT_TRUE(m.attributes.empty());
    ASSERT_EQ(m.cornerNormals.size(), 6u);
    EXPECT_EQ(m.cornerNormals[0], glm::dvec3(0, 0, 1));
    EXPECT_NEAR(m.cornerNormals[2].y, 0.6, 1e-15);
    EXPECT_NEAR(m.cornerNormals[2].z, 0.8, 1e-15);
    EXPECT_NEAR(m.cornerNormals[4].y, 0.6, 1e-15);  // -1 = the last normal defined
    EXPECT_EQ(m.cornerNormals[5], glm::dvec3(0, 0, 1));
}

TEST(ReadObj, ForwardReferencesAreResolvedAtTheEnd) {
    const TriangleMesh m = load("forward.obj", "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
    ASSERT_EQ(m.triangles.size(), 1u);
    EXPECT_EQ(m.sourceLine[0], 1u);
}

TEST(ReadObj, VeryLongPolygonLine) {
    // A 2000-gon on one line (~10 KB) becomes 1998 fan triangles of face 0.
    std::string s;
    for (int i = 0; i < 2000; ++i) s += "v " + std::to_string(std::cos(i * 0.00314159)) + " " + std::to_string(std::sin(i * 0.00314159)) + " 0\n";
    s += "f";
    for (int i = 1; i <= 2000; ++i) s += " " + std::to_string(i);
    s += "\n";
    const TriangleMesh m = load("long.obj", s);
    EXPECT_EQ(m.triangles.size(), 1998u);
    EXPECT_EQ(m.sourceFace.back(), 0u);
    EXPECT_EQ(m.sourceLine.back(), 2001u);
}

TEST(ReadOff, KeywordCountsCommentsColoursAndPolygons) {
    const TriangleMesh m = load("quad.off",
        "OFF 5 2 0 # counts on the keyword line\n\n# a comment\n"
        "0 0 0\n1 0 0\n1 1 0\n0 1 0 0.5 0.5 0.5\n0.5 2 0\n"
        "4 0 1 2 3  255 0 0\n3 3 2 4\n");
    ASSERT_EQ(m.triangles.size(), 3u);
    EXPECT_EQ(m.triangles[1], (std::array<uint32_t, 3>{0, 2, 3}));
    EXPECT_EQ(m.triangles[2], (std::array<uint32_t, 3>{3, 2, 4}));
    EXPECT_EQ(m.sourceFace, (std::vector<uint32_t>{0, 0, 1}));
    EXPECT_EQ(m.sourceLine, (std::vector<uint32_t>{9, 9, 10}));
    const TriangleMesh noKeyword = load("nokw.off", "3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    EXPECT_EQ(noKeyword.triangles.size(), 1u);
}

TEST(ReadOff, NoffNormalsBecomeCornerNormals) {
    const TriangleMesh m = load("n.off", "NOFF\n3 1 0\n0 0 0 0 0 2\n1 0 0 0 1 0\n0 1 0 1 0 0\n3 0 1 2\n");
    ASSERT_EQ(m.cornerNormals.size(), 3u);
    EXPECT_EQ(m.cornerNormals[0], glm::dvec3(0, 0, 1));
    EXPECT_EQ(m.cornerNormals[2], glm::dvec3(1, 0, 0));
}

TEST(ReadPly, AsciiWithNormalsExtraPropertiesAndElements) {
    const TriangleMesh m = load("a.ply",
        "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\n"
        "element vertex 4\r\nproperty float x\r\nproperty float y\r\nproperty float z\r\n"
        "property uchar red\r\nproperty float nx\r\nproperty float ny\r\nproperty float nz\r\n"
        "element face 1\r\nproperty list uchar int vertex_indices\r\nproperty uchar flags\r\n"
        "element edge 1\r\nproperty int vertex1\r\nproperty int vertex2\r\nend_header\r\n"
        "0 0 0 7 0 0 1\r\n1 0 0 7 0 0 1\r\n1 1 0 7 0 0 1\r\n0 1 0 7 0 0 5\r\n4 0 1 2 3 9\r\n0 1\r\n");
    ASSERT_EQ(m.positions.size(), 4u);
    ASSERT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(m.triangles[1], (std::array<uint32_t, 3>{0, 2, 3}));
    ASSERT_EQ(m.cornerNormals.size(), 6u);
    EXPECT_EQ(m.cornerNormals[5], glm::dvec3(0, 0, 1));
    EXPECT_EQ(m.sourceLine[0], 23u);
}

TEST(ReadPly, BinaryLittleEndianDoubleCoordsAndUintLists) {
    std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                    "property double z\nproperty uchar alpha\nelement face 2\nproperty list uint uint vertex_indices\n"
                    "property list uchar float texcoord\nend_header\n";
    const double p[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0.25}};
    for (const auto& v : p) {
        for (double c : v) append(s, c);
        append(s, uint8_t(255));
    }
    for (int f = 0; f < 2; ++f) {
        append(s, uint32_t(3));
        for (uint32_t i : {0u, 1u, 2u}) append(s, f ? 2 - i : i);
        append(s, uint8_t(2));
        append(s, 0.5f);
        append(s, 0.25f);
    }
    const TriangleMesh m = load("b.ply", s);
    ASSERT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(m.positions[2], glm::dvec3(0, 1, 0.25));
    EXPECT_EQ(m.triangles[1], (std::array<uint32_t, 3>{2, 1, 0}));
    EXPECT_EQ(m.sourceLine[1], 0u);
    EXPECT_EQ(m.sourceFace[1], 1u);
}

TEST(ReadPly, BinaryFloatCoordsUcharIntListsWithNormals) {
    std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
                    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    // coordinates with every mantissa bit in use: the floats are read exactly
    const float p[3][6] = {{0.1f, 0, 0, 0, 0, 1}, {1, 0.3f, 0, 0, 0, 1}, {0, 1, 0.7f, 0, 0, 3}};
    for (const auto& v : p)
        for (float c : v) append(s, c);
    append(s, uint8_t(3));
    for (int32_t i : {0, 1, 2}) append(s, i);
    const TriangleMesh m = load("c.ply", s);
    ASSERT_EQ(m.triangles.size(), 1u);
    ASSERT_EQ(m.cornerNormals.size(), 3u);
    EXPECT_EQ(m.cornerNormals[2], glm::dvec3(0, 0, 1));
    for (int i = 0; i < 3; ++i) EXPECT_EQ(m.positions[i], glm::dvec3(p[i][0], p[i][1], p[i][2])) << i;
}

TEST(ReadMesh, ExtensionIsCaseInsensitiveAndUnknownOnesAreRejected) {
    EXPECT_EQ(load("UPPER.OBJ", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").triangles.size(), 1u);
    const std::string x3d = writeTemp("x.x3d", "<X3D/>\n");
    auto r = readMesh(x3d);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("unknown mesh file extension '.x3d' (expected .obj, .off, .ply, .stl, .gltf or .glb)"),
              std::string::npos);
    auto missing = readMesh("/nonexistent/dir/m.obj");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message.find("cannot read '/nonexistent/dir/m.obj'"), std::string::npos);
}

TEST(ReadMesh, SharedMeshesLoadWithExpectedTopology) {
    struct Case { const char* file; size_t triangles, vertices; int euler; std::vector<uint32_t> loops; };
    const Case cases[] = {
        {"loop_toroidal_tet.obj", 72, 32, -4, {}},
        {"loop_pole64.obj", 192, 129, 1, {64}},
        {"catmark_torus_quads.obj", 64, 32, 0, {}},
        {"cgal_sphere966.obj", 1848, 926, 2, {}},
        {"cgal_mushroom.obj", 4608, 2337, 1, {64}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.file);
        auto mesh = readMesh(kSharedMeshes + c.file);
        ASSERT_TRUE(mesh.ok()) << mesh.error().message;
        EXPECT_EQ(mesh->triangles.size(), c.triangles);
        EXPECT_EQ(mesh->positions.size(), c.vertices);
        auto topo = buildTopology(*mesh, TopologyOptions{.allowUnreferencedVertices = false});
        ASSERT_TRUE(topo.ok()) << topo.error().message;
        test::expectHalfedgeInvariants(*mesh, *topo);
        EXPECT_EQ(int(mesh->positions.size()) - int(topo->edgeCount) + int(mesh->triangles.size()), c.euler);
        EXPECT_EQ(test::boundaryLoopLengths(*mesh, *topo), c.loops);
    }
}

TEST(ReadMesh, Pole64CentreHasValence64) {
    auto mesh = readMesh(kSharedMeshes + "loop_pole64.obj");
    ASSERT_TRUE(mesh.ok());
    auto topo = buildTopology(*mesh);
    ASSERT_TRUE(topo.ok());
    uint32_t maxValence = 0, at = 0;
    for (uint32_t v = 0; v < mesh->positions.size(); ++v)
        if (test::fanSize(*topo, v) > maxValence) {
            maxValence = test::fanSize(*topo, v);
            at = v;
        }
    EXPECT_EQ(maxValence, 64u);
    EXPECT_FALSE(topo->isBoundaryVertex[at]);
}

} // namespace quintess::test
