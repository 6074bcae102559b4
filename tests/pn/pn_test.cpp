// PN triangles: interpolation, exact C0, and the sphere yardstick of docs/CONCEPTS.md.
#include <gtest/gtest.h>

#include <cmath>

#include "quintess/evaluate.h"
#include "quintess/mesh_generators.h"
#include "quintess/pn_triangles.h"

namespace quintess::test {

namespace {

struct Built {
    TriangleMesh mesh;
    MeshTopology topo;
    std::vector<glm::dvec3> normals;
    PatchTable table;
};

Built build(TriangleMesh mesh) {
    Built b;
    b.mesh = std::move(mesh);
    Result<MeshTopology> topo = buildTopology(b.mesh);
    EXPECT_TRUE(topo.ok());
    b.topo = *topo;
    Result<std::vector<glm::dvec3>> n = computeCornerNormals(b.mesh, b.topo, NormalMode::Angle, {});
    EXPECT_TRUE(n.ok());
    b.normals = *n;
    b.table = buildPNTriangles(b.mesh, b.topo, b.normals);
    return b;
}

// The (u, v) of corner c of a triangle patch, and the point at parameter s along edge e.
glm::dvec2 corner(int c) { return c == 0 ? glm::dvec2(0, 0) : c == 1 ? glm::dvec2(1, 0) : glm::dvec2(0, 1); }
glm::dvec2 alongEdge(int e, double s) { return (1 - s) * corner(e) + s * corner((e + 1) % 3); }

} // namespace

TEST(PNTriangles, InterpolatesVerticesAndNormals) {
    const Built b = build(makeIcosphere(1));
    ASSERT_TRUE(validatePatchTable(b.table).ok());
    for (uint32_t t = 0; t < b.mesh.triangles.size(); ++t)
        for (int c = 0; c < 3; ++c) {
            const glm::dvec2 uv = corner(c);
            const PatchSample s = evaluatePatch(b.table, {t, uv.x, uv.y}, 1);
            EXPECT_LT(glm::length(s.position - b.mesh.positions[b.mesh.triangles[t][c]]), 1e-15);
            EXPECT_LT(std::acos(std::min(1.0, glm::dot(s.normal, b.normals[3 * t + c]))), 1e-7);
        }
}

TEST(PNTriangles, SharedEdgesAreBitIdenticalButNotG1) {
    const Built b = build(makeIcosphere(1));
    double maxKink = 0.0;
    for (uint32_t h = 0; h < b.topo.twin.size(); ++h) {
        const uint32_t g = b.topo.twin[h];
        ASSERT_NE(g, kNoHalfedge);
        for (double s = 0.0; s <= 1.0; s += 1.0 / 16) {
            const glm::dvec2 a = alongEdge(int(h % 3), s), c = alongEdge(int(g % 3), 1.0 - s);
            const PatchSample pa = evaluatePatch(b.table, {h / 3, a.x, a.y}, 1);
            const PatchSample pc = evaluatePatch(b.table, {g / 3, c.x, c.y}, 1);
            EXPECT_LT(glm::length(pa.position - pc.position), 1e-15);
            maxKink = std::max(maxKink, std::acos(std::min(1.0, glm::dot(pa.normal, pc.normal))));
        }
    }
    // PN is only C0: the normal jumps across edges (kinks of a fraction of a degree on sphere data).
    EXPECT_GT(maxKink, 1e-3);
}

TEST(PNTriangles, SphereYardstickMatchesMathNotes) {
    Result<TriangleMesh> mesh = readMesh(std::string(QUINTESS_TEST_DATA_DIR) + "/meshes/cgal_sphere966.obj");
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    const Built b = build(*mesh);
    glm::dvec3 centre(0.0);
    for (const glm::dvec3& p : b.mesh.positions) centre += p;
    centre /= double(b.mesh.positions.size());
    const double R = 10.0;
    double worst = 0.0;
    // 136 points per face: the degree-15 barycentric lattice (as in the yardstick of docs/CONCEPTS.md).
    for (uint32_t t = 0; t < b.mesh.triangles.size(); ++t)
        for (int k = 0; k <= 15; ++k)
            for (int j = 0; j + k <= 15; ++j) {
                const PatchSample s = evaluatePatch(b.table, {t, j / 15.0, k / 15.0}, 0);
                worst = std::max(worst, std::abs(glm::length(s.position - centre) - R) / R);
            }
    // docs/CONCEPTS.md: 6.0e-5 R for PN with angle-weighted normals.
    EXPECT_GT(worst, 4e-5);
    EXPECT_LT(worst, 8e-5);
    RecordProperty("pn_sphere966_radial_deviation", std::to_string(worst));
}

} // namespace quintess::test
