// Mesh attributes through the patch builders: a UV seam (or any attribute) changes no control
// point, and the table carries the corner values in patch order.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "quintess/g1_quintic.h"
#include "quintess/mesh.h"
#include "quintess/mesh_normals.h"
#include "quintess/mesh_topology.h"
#include "quintess/pn_triangles.h"

namespace quintess::test {
namespace {

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The torus of quads, and the same file where every face corner has its own vt (each edge a
// UV seam) and every vertex a colour.
struct Pair {
    TriangleMesh plain, attributed;
};

Pair torusPair() {
    const std::string text = readText(QUINTESS_TEST_DATA_DIR "/meshes/catmark_torus_quads.obj");
    std::istringstream lines(text);
    std::string line, out;
    int vt = 0;
    while (std::getline(lines, line)) {
        if (line.rfind("v ", 0) == 0) {
            out += line + " 0.25 0.5 1\n";
        } else if (line.rfind("f ", 0) == 0) {
            std::istringstream corners(line.substr(2));
            std::string c, face = "f";
            while (corners >> c) {
                ++vt;
                out += "vt " + std::to_string(vt * 0.01) + " " + std::to_string(1.0 - vt * 0.02) + "\n";
                face += " " + c + "/" + std::to_string(vt);
            }
            out += face + "\n";
        } else {
            out += line + "\n";
        }
    }
    Result<TriangleMesh> plain = parseMesh(text, MeshFormat::Obj, "torus.obj");
    Result<TriangleMesh> attributed = parseMesh(out, MeshFormat::Obj, "torus_uv.obj");
    EXPECT_TRUE(plain.ok() && attributed.ok());
    return {std::move(*plain), std::move(*attributed)};
}

void expectSameSurfaceWithAttributes(const PatchTable& plain, const PatchTable& attributed, const TriangleMesh& mesh) {
    // Bit-identical control points: attributes never enter the construction.
    EXPECT_EQ(plain.controlPoints, attributed.controlPoints);
    EXPECT_EQ(plain.controlIndices, attributed.controlIndices);
    EXPECT_TRUE(plain.attributes.empty());
    ASSERT_EQ(attributed.attributes.size(), 2u);
    EXPECT_EQ(attributed.attributes[0].name, "uv");
    EXPECT_EQ(attributed.attributes[0].values, mesh.attributes[0].values);
    EXPECT_EQ(attributed.attributes[1].name, "color");
    EXPECT_EQ(attributed.attributes[1].components, 4u);
    EXPECT_TRUE(validatePatchTable(attributed).ok());
}

} // namespace

TEST(G1Attributes, SeamsChangeNoControlPointInAnyConstruction) {
    const Pair p = torusPair();
    ASSERT_EQ(p.attributed.attributes.size(), 2u);
    ASSERT_EQ(p.attributed.attributes[0].values.size(), p.attributed.triangles.size() * 6);
    {
        Result<PatchTable> a = buildG1Patches(p.plain), b = buildG1Patches(p.attributed);
        ASSERT_TRUE(a.ok() && b.ok());
        expectSameSurfaceWithAttributes(*a, *b, p.attributed);
    }
    {
        G1Options local;
        local.construction = G1Construction::Local;
        Result<PatchTable> a = buildG1Patches(p.plain, local), b = buildG1Patches(p.attributed, local);
        ASSERT_TRUE(a.ok() && b.ok());
        expectSameSurfaceWithAttributes(*a, *b, p.attributed);
    }
    {
        auto pn = [](const TriangleMesh& m) {
            Result<MeshTopology> topo = buildTopology(m);
            Result<std::vector<glm::dvec3>> normals = computeCornerNormals(m, *topo, NormalMode::Auto, {});
            return buildPNTriangles(m, *topo, *normals);
        };
        expectSameSurfaceWithAttributes(pn(p.plain), pn(p.attributed), p.attributed);
        Result<PatchTable> fa = buildFlatPatches(p.plain), fb = buildFlatPatches(p.attributed);
        ASSERT_TRUE(fa.ok() && fb.ok());
        expectSameSurfaceWithAttributes(*fa, *fb, p.attributed);
    }
}

} // namespace quintess::test
