// Mesh generators: counts, orientation (positive enclosed volume), valences, sphere projection.
#include <gtest/gtest.h>

#include <cmath>

#include "quintess/mesh_generators.h"
#include "quintess/mesh_topology.h"
#include "topology_checks.h"

namespace quintess::test {

namespace {

double signedVolume(const TriangleMesh& m) {
    double v = 0;
    for (const auto& t : m.triangles)
        v += glm::dot(m.positions[t[0]], glm::cross(m.positions[t[1]], m.positions[t[2]])) / 6.0;
    return v;
}

} // namespace

TEST(Generators, ClosedSolidsAreOutwardOriented) {
    EXPECT_NEAR(signedVolume(makeCube()), 8.0, 1e-12);
    EXPECT_NEAR(signedVolume(makeOctahedron()), 4.0 / 3.0, 1e-12);
    EXPECT_NEAR(signedVolume(makeTetrahedron()), 8.0 / (9.0 * std::sqrt(3.0)), 1e-12);
    // Icosahedron with circumradius 1: V = (5/12)(3+sqrt5) a^3, a = 1/sin(2pi/5).
    const double a = 1.0 / std::sin(2.0 * 3.14159265358979323846 / 5.0);
    EXPECT_NEAR(signedVolume(makeIcosahedron()), 5.0 / 12.0 * (3.0 + std::sqrt(5.0)) * a * a * a, 1e-12);
    EXPECT_GT(signedVolume(makeTorus(12, 8)), 0.0);
    EXPECT_NEAR(signedVolume(makeIcosphere(4)), 4.0 / 3.0 * 3.14159265358979, 0.02);
}

TEST(Generators, IcosphereCountsValencesAndUnitRadius) {
    for (uint32_t s = 0; s <= 3; ++s) {
        const TriangleMesh m = makeIcosphere(s);
        const uint32_t p = 1u << (2 * s);
        EXPECT_EQ(m.positions.size(), 10 * p + 2);
        EXPECT_EQ(m.triangles.size(), 20 * p);
        for (const auto& x : m.positions) EXPECT_NEAR(glm::length(x), 1.0, 1e-15);
        auto topo = buildTopology(m);
        ASSERT_TRUE(topo.ok()) << topo.error().message;
        for (uint32_t v = 0; v < m.positions.size(); ++v)
            EXPECT_EQ(test::fanSize(*topo, v), v < 12 ? 5u : 6u);
    }
}

TEST(Generators, GridsFacePlusZAndCarryHeights) {
    const TriangleMesh g = makeGrid(4, 3, GridDiagonals::Regular, [](double x, double y) { return x * y; });
    EXPECT_EQ(g.positions.size(), 20u);
    EXPECT_EQ(g.triangles.size(), 24u);
    EXPECT_DOUBLE_EQ(g.positions[19].z, 1.0);
    const TriangleMesh flat = makeGrid(4, 4);
    for (const auto& t : flat.triangles) {
        const glm::dvec3 n = glm::cross(flat.positions[t[1]] - flat.positions[t[0]], flat.positions[t[2]] - flat.positions[t[0]]);
        EXPECT_GT(n.z, 0.0);
    }
    auto topo = buildTopology(g);
    ASSERT_TRUE(topo.ok());
    EXPECT_EQ(test::fanSize(*topo, 6), 6u);  // interior vertex of a regular grid
}

TEST(Generators, FanValences) {
    for (uint32_t n : {3u, 64u, 360u}) {
        const TriangleMesh f = makeFan(n, 3, 0.25);
        EXPECT_EQ(f.positions.size(), 1 + 3 * n);
        EXPECT_EQ(f.triangles.size(), n + 4 * n);
        auto topo = buildTopology(f);
        ASSERT_TRUE(topo.ok()) << topo.error().message;
        EXPECT_EQ(test::fanSize(*topo, 0), n);
        EXPECT_FALSE(topo->isBoundaryVertex[0]);
        EXPECT_EQ(test::fanSize(*topo, 1), 5u);  // first ring, interior
        EXPECT_DOUBLE_EQ(f.positions[0].z, 0.25);
    }
}

TEST(Generators, PerturbIsDeterministicAndBounded) {
    TriangleMesh a = makeIcosphere(1), b = makeIcosphere(1);
    const TriangleMesh ref = makeIcosphere(1);
    perturbVertices(a, 0.01, 7);
    perturbVertices(b, 0.01, 7);
    double maxOffset = 0;
    for (size_t v = 0; v < a.positions.size(); ++v) {
        EXPECT_EQ(a.positions[v], b.positions[v]);
        const glm::dvec3 d = a.positions[v] - ref.positions[v];
        maxOffset = std::max({maxOffset, std::abs(d.x), std::abs(d.y), std::abs(d.z)});
    }
    EXPECT_LE(maxOffset, 0.01);
    EXPECT_GT(maxOffset, 0.005);
}

} // namespace quintess::test
