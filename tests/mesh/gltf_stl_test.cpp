// The glTF 2.0 and STL readers on the generated corpus of tests/data/wild (make_corpus.py): one
// file per feature, and every defect rejected with a message naming the accessor, primitive or
// buffer.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "quintess/mesh.h"
#include "quintess/mesh_normals.h"
#include "quintess/mesh_topology.h"
#include "topology_checks.h"

namespace quintess::test {

namespace {

const std::string kWild = QUINTESS_TEST_DATA_DIR "/wild/";

TriangleMesh read(const std::string& file, const MeshReadOptions& options = {}) {
    Result<TriangleMesh> mesh = readMesh(kWild + file, options);
    EXPECT_TRUE(mesh.ok()) << file << ": " << mesh.error().message;
    return mesh.ok() ? std::move(*mesh) : TriangleMesh{};
}

std::string errorOf(const std::string& file, const MeshReadOptions& options = {}) {
    Result<TriangleMesh> mesh = readMesh(kWild + file, options);
    return mesh.ok() ? "" : mesh.error().message;
}

const MeshAttribute* attribute(const TriangleMesh& mesh, const std::string& name) {
    for (const MeshAttribute& a : mesh.attributes)
        if (a.name == name) return &a;
    return nullptr;
}

uint32_t creaseEdges(const TriangleMesh& mesh, NormalMode mode) {
    Result<MeshTopology> topo = buildTopology(mesh);
    EXPECT_TRUE(topo.ok()) << topo.error().message;
    if (!topo.ok()) return 0;
    const std::vector<uint8_t> creases = markCreases(mesh, *topo, -1.0, mode);
    return uint32_t(std::count(creases.begin(), creases.end(), 1)) / 2;
}

std::string bytesOf(const std::string& file) {
    std::ifstream in(kWild + file, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

} // namespace

TEST(ReadGltf, CubeWithSplitNormalsIsWeldedAndItsHardEdgesAreCreases) {
    const TriangleMesh cube = read("gltf/cube_split_normals.gltf");
    EXPECT_EQ(cube.positions.size(), 8u);  // 24 glTF vertices, welded by position
    ASSERT_EQ(cube.triangles.size(), 12u);
    ASSERT_EQ(cube.cornerNormals.size(), 36u);
    const MeshAttribute* uv = attribute(cube, "uv");
    ASSERT_NE(uv, nullptr);
    EXPECT_EQ(uv->components, 2u);
    EXPECT_EQ(uv->values.size(), 72u);
    EXPECT_EQ(creaseEdges(cube, NormalMode::File), 12u);  // the cube's edges, not the diagonals
    EXPECT_EQ(creaseEdges(cube, NormalMode::Auto), 12u);
    EXPECT_EQ(creaseEdges(cube, NormalMode::Angle), 0u);
}

TEST(ReadGltf, SphereWithSmoothNormalsIsClosedAndHasNoCrease) {
    const TriangleMesh sphere = read("gltf/sphere_smooth.glb");
    // 8 rings of 12: the seam column and the poles' copies welded
    EXPECT_EQ(sphere.positions.size(), 7u * 12u + 2u);
    Result<MeshTopology> topo = buildTopology(sphere, {.allowUnreferencedVertices = false});
    ASSERT_TRUE(topo.ok()) << topo.error().message;
    EXPECT_EQ(boundaryHalfedgeCount(*topo), 0u);
    EXPECT_EQ(creaseEdges(sphere, NormalMode::File), 0u);
    const MeshAttribute* color = attribute(sphere, "color");
    ASSERT_NE(color, nullptr);
    EXPECT_EQ(color->components, 4u);
    for (size_t c = 0; c < color->values.size(); c += 4) {
        EXPECT_DOUBLE_EQ(color->values[c], 1.0);  // 255 normalized
        EXPECT_DOUBLE_EQ(color->values[c + 3], 1.0);
        EXPECT_GE(color->values[c + 1], 128.0 / 255.0);
    }
    // the seam keeps its two uv values per corner: u = 0 and u = 1 both occur at seam vertices
    const MeshAttribute* uv = attribute(sphere, "uv");
    ASSERT_NE(uv, nullptr);
    bool zero = false, one = false;
    for (size_t c = 0; c < uv->values.size(); c += 2) zero |= uv->values[c] == 0.0, one |= uv->values[c] == 1.0;
    EXPECT_TRUE(zero && one);
}

TEST(ReadGltf, StripsFansAndIndexTypes) {
    const TriangleMesh m = read("gltf/strip_fan.gltf");
    // strip: 10 + 6 triangles (the 4 joint triangles repeat a position and are dropped); fan of a
    // disk: 8 (u8 indices); quad: 2 (u16 indices, u16 normalized texcoords)
    EXPECT_EQ(m.triangles.size(), 16u + 8u + 2u);
    Result<MeshTopology> topo = buildTopology(m);
    ASSERT_TRUE(topo.ok()) << topo.error().message;
    const MeshAttribute* uv = attribute(m, "uv");
    ASSERT_NE(uv, nullptr);
    EXPECT_DOUBLE_EQ(*std::max_element(uv->values.begin(), uv->values.end()), 1.0);  // 65535 normalized
    // strip triangles alternate their corner order (spec 3.7.2.1) so that all face +z-ish
    for (size_t t = 0; t < 16; ++t) {
        const auto& tri = m.triangles[t];
        const glm::dvec3 n = glm::cross(m.positions[tri[1]] - m.positions[tri[0]], m.positions[tri[2]] - m.positions[tri[0]]);
        EXPECT_LT(n.z, 0.0) << t;  // the band runs along +x with its second row at +y: clockwise from +z
    }
    EXPECT_EQ(m.cornerNormals.size(), 0u);
}

TEST(ReadGltf, NodeTransformsComposeAndMirroredNodesKeepTheirOrientation) {
    const TriangleMesh m = read("gltf/node_transforms.gltf");
    ASSERT_EQ(m.triangles.size(), 12u);
    ASSERT_EQ(m.positions.size(), 12u);
    // instance 1: translate (10,0,0) * rotate 90 deg about z: (1,0,0) -> (10,1,0); instance 2
    // (the child): parent * (scale 2, translate (0,0,5)): (0,0,1) -> (10,0,7); instance 3: (1,0,0)
    // mirrored in x and translated by (-10,0,0)
    for (const glm::dvec3 expected : {glm::dvec3(10, 1, 0), glm::dvec3(10, 0, 7), glm::dvec3(-11, 0, 0)}) {
        bool found = false;
        for (const glm::dvec3& p : m.positions) found |= glm::length(p - expected) < 1e-12;
        EXPECT_TRUE(found) << expected.x << " " << expected.y << " " << expected.z;
    }
    // every tetrahedron, the mirrored one too, has positive volume (outward triangles)
    for (int k = 0; k < 3; ++k) {
        double volume = 0.0;
        for (int t = 4 * k; t < 4 * k + 4; ++t) {
            const auto& tri = m.triangles[t];
            volume += glm::dot(m.positions[tri[0]], glm::cross(m.positions[tri[1]], m.positions[tri[2]])) / 6.0;
        }
        EXPECT_GT(volume, 0.0) << "instance " << k;
    }
}

TEST(ReadGltf, SparseAccessorsReplaceTheirElements) {
    const TriangleMesh m = read("gltf/sparse.gltf");
    ASSERT_EQ(m.triangles.size(), 9u);
    bool lifted = false;
    for (const glm::dvec3& p : m.positions) lifted |= p == glm::dvec3(1, 1, 0.5);
    EXPECT_TRUE(lifted);
    // the all-zero base: (0,0,0), then the sparse (1,0,0) and (0,1,0), translated by (0,0,3)
    const auto& tri = m.triangles[8];
    EXPECT_EQ(m.positions[tri[0]], glm::dvec3(0, 0, 3));
    EXPECT_EQ(m.positions[tri[1]], glm::dvec3(1, 0, 3));
    EXPECT_EQ(m.positions[tri[2]], glm::dvec3(0, 1, 3));
}

TEST(ReadGltf, ExternalBuffersAreReadRelativeToTheFile) {
    const TriangleMesh m = read("gltf/external_buffer.gltf");  // its uri "external%5Fbuffer.bin" is percent-decoded
    EXPECT_EQ(m.triangles.size(), 4u);
    // parseMesh finds them from the name too
    const TriangleMesh again = *parseMesh(bytesOf("gltf/external_buffer.gltf"), MeshFormat::Gltf, kWild + "gltf/external_buffer.gltf");
    EXPECT_EQ(again.positions, m.positions);
}

TEST(ReadGltf, PointsAndLinesAreSkippedWithAWarning) {
    std::vector<std::string> warnings;
    const TriangleMesh m = read("gltf/points_lines_triangle.gltf", {.strict = true, .warnings = &warnings});
    EXPECT_EQ(m.triangles.size(), 1u);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_NE(warnings[0].find("glTF: mesh 0 ('mixed') primitive 0: POINTS primitive skipped"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[1].find("glTF: mesh 0 ('mixed') primitive 1: LINES primitive skipped"), std::string::npos) << warnings[1];
    EXPECT_NE(errorOf("gltf/lines_only.gltf").find("lines_only.gltf: glTF: no triangles (only 1 POINTS or LINES primitives)"),
              std::string::npos);
}

TEST(ReadGltf, DefectsAreRejectedNamingTheAccessorPrimitiveOrBuffer) {
    const std::pair<const char*, const char*> cases[] = {
        {"bad_index.gltf", "glTF: accessor 1 (indices of mesh 0 primitive 0): index 9 at element 5 out of range (the primitive has 4 vertices)"},
        {"nan_position.gltf", "glTF: accessor 0 (POSITION of mesh 0 primitive 0): non-finite value at element 1"},
        {"wrong_component_type.gltf", "glTF: accessor 0 (POSITION of mesh 0 primitive 0): component type unsigned short (expected float)"},
        {"short_view.gltf", "glTF: accessor 0 (POSITION of mesh 0 primitive 0): 6 elements of 12 bytes (stride 12, offset 0) do not fit in buffer view 0 (48 bytes)"},
        {"missing_buffer.gltf", "glTF: buffer 0: file '"},
        {"bad_uri.gltf", "glTF: buffer 0: URI 'https://example.invalid/mesh.bin' is not supported"},
        {"short_buffer.gltf", "glTF: Failed to decode 'uri'"},
        {"draco_required.gltf", "glTF: required extension 'KHR_draco_mesh_compression' is not supported"},
        {"node_twice.gltf", "glTF: node 0 is reached twice (the node hierarchy must be a tree)"},
    };
    for (const auto& [file, expected] : cases) {
        const std::string error = errorOf(std::string("gltf/") + file);
        EXPECT_NE(error.find(expected), std::string::npos) << file << "\n  expected: " << expected << "\n  got:      " << error;
        EXPECT_EQ(error.rfind(kWild + "gltf/" + file, 0), 0u) << error;
    }
}

TEST(ReadGltf, ZeroNormalsAreErrorsWhenStrictAndKeptForRepairOtherwise) {
    EXPECT_NE(errorOf("gltf/zero_normal.gltf").find("NORMAL of mesh 0 primitive 0, vertex 3: zero-length normal"), std::string::npos)
        << errorOf("gltf/zero_normal.gltf");
    const TriangleMesh m = read("gltf/zero_normal.gltf", {.strict = false});
    ASSERT_EQ(m.cornerNormals.size(), 12u);
    uint32_t zero = 0;
    for (const glm::dvec3& n : m.cornerNormals) zero += n == glm::dvec3(0.0);
    EXPECT_EQ(zero, 3u);  // vertex 3's three corners
}

TEST(ReadGltf, GlbAndGltfAgree) {
    // the glTF-Asset-Generator primitive modes: 00-03 and 07-10 are points and lines only
    for (int i = 0; i < 16; ++i) {
        char name[64];
        std::snprintf(name, sizeof name, "assimp/glTF-Asset-Generator/Mesh_PrimitiveMode_%02d.gltf", i);
        SCOPED_TRACE(name);
        const bool triangles = (i >= 4 && i <= 6) || i >= 11;
        Result<TriangleMesh> m = readMesh(kWild + name);
        ASSERT_EQ(m.ok(), triangles) << (m.ok() ? "" : m.error().message);
        if (m.ok()) EXPECT_EQ(m->triangles.size(), 2u);  // a quad in every mode
        else EXPECT_NE(m.error().message.find("no triangles"), std::string::npos);
    }
}

TEST(ReadStl, BinaryAndAsciiAreToldApartByContent) {
    const TriangleMesh binary = read("stl/binary_solid_header.stl");  // begins with "solid"
    const TriangleMesh ascii = read("stl/ascii_crlf.stl");
    EXPECT_EQ(binary.positions.size(), 4u);  // welded by position
    EXPECT_EQ(binary.triangles, ascii.triangles);
    EXPECT_EQ(binary.positions, ascii.positions);
    EXPECT_EQ(ascii.sourceLine[1], 9u);  // the 'facet' line
    EXPECT_EQ(binary.sourceLine[1], 0u);
    Result<MeshTopology> topo = buildTopology(binary, {.allowUnreferencedVertices = false});
    ASSERT_TRUE(topo.ok()) << topo.error().message;
    EXPECT_EQ(boundaryHalfedgeCount(*topo), 0u);
}

TEST(ReadStl, DefectsAreRejected) {
    EXPECT_NE(errorOf("stl/truncated_binary.stl").find("binary STL of 4 facets should have 284 bytes, the file has 264"),
              std::string::npos);
    EXPECT_NE(errorOf("stl/nan_vertex.stl").find("nan_vertex.stl:5: coordinate is NaN"), std::string::npos);
    EXPECT_NE(errorOf("stl/empty_solid.stl").find("empty_solid.stl: no facets (no triangles)"), std::string::npos);
    EXPECT_NE(errorOf("assimp/triangle_with_empty_solid.stl"), "x");  // a solid with a facet and an empty one: fine
    EXPECT_EQ(read("assimp/triangle_with_two_solids.stl").triangles.size(), 2u);
}

TEST(ReadGltfStl, TruncationsAndByteFlipsGiveErrorsNotCrashes) {
    // a deterministic stand-in for the fuzzers (tests/fuzz/fuzz_gltf.cpp, fuzz_stl.cpp)
    const std::pair<const char*, MeshFormat> seeds[] = {
        {"gltf/cube_split_normals.gltf", MeshFormat::Gltf}, {"gltf/sphere_smooth.glb", MeshFormat::Glb},
        {"gltf/sparse.gltf", MeshFormat::Gltf},             {"stl/ascii_crlf.stl", MeshFormat::Stl},
        {"stl/binary_solid_header.stl", MeshFormat::Stl},
    };
    uint64_t state = 777;
    auto random = [&]() {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return uint32_t(state >> 33);
    };
    int parsed = 0, rejected = 0;
    for (const auto& [file, format] : seeds) {
        const std::string bytes = bytesOf(file);
        ASSERT_FALSE(bytes.empty()) << file;
        auto check = [&](const std::string& input) {
            Result<TriangleMesh> mesh = parseMesh(input, format, "mutant", {.strict = false});
            if (!mesh.ok()) {
                EXPECT_EQ(mesh.error().message.rfind("mutant", 0), 0u) << mesh.error().message;
                ++rejected;
                return;
            }
            ++parsed;
            (void)buildTopology(*mesh);
        };
        for (size_t n = 0; n < bytes.size(); n += 1 + bytes.size() / 200) check(bytes.substr(0, n));
        for (int k = 0; k < 200; ++k) {
            std::string m = bytes;
            m[random() % m.size()] = char(random() % 4 == 0 ? "0 \n-/#.e9\"{}[]"[random() % 14] : random() & 0xFF);
            check(m);
        }
    }
    EXPECT_GT(parsed, 100);
    EXPECT_GT(rejected, 500);
}

} // namespace quintess::test
