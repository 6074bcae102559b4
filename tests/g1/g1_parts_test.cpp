// The G1 solve in parts (host/src/g1/g1_parts.cpp): big meshes are solved as a border solve and
// independent parts. The result must be exactly G1 like the one-solve result, close to it, and
// the same whatever the thread count. Small part sizes here make the test meshes big.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "quintess/g1_quintic.h"
#include "quintess/mesh.h"
#include "quintess/mesh_generators.h"

#include "g1_built.h"

namespace quintess::test {

namespace {

// Largest distance between the two tables' control points, per patch relative to the patch's
// longest edge.
double controlPointDifference(const TriangleMesh& mesh, const PatchTable& a, const PatchTable& b) {
    double worst = 0.0;
    for (uint32_t t = 0; t < a.patchCount(); ++t) {
        const auto& tri = mesh.triangles[t];
        const glm::dvec3 c[3] = {mesh.positions[tri[0]], mesh.positions[tri[1]], mesh.positions[tri[2]]};
        const double longest = std::max({glm::length(c[1] - c[0]), glm::length(c[2] - c[1]), glm::length(c[0] - c[2])});
        for (int l = 0; l < 21; ++l) {
            const uint32_t i = a.controlIndices[size_t(t) * 21 + l];
            EXPECT_EQ(i, b.controlIndices[size_t(t) * 21 + l]);
            worst = std::max(worst, glm::length(glm::dvec3(a.controlPoints[i] - b.controlPoints[i])) / longest);
        }
    }
    return worst;
}

struct Case {
    std::string name;
    TriangleMesh mesh;
    uint32_t partFaces;
    double creaseAngle;
    double difference;  // bound on controlPointDifference against the one solve
};

std::vector<Case> cases() {
    std::vector<Case> all;
    all.push_back({"icosphere(4)", makeIcosphere(4), 512, -1.0, 1e-3});
    TriangleMesh noisy = makeIcosphere(4);
    perturbVertices(noisy, 0.005, 5);
    all.push_back({"perturbed icosphere(4)", noisy, 512, -1.0, 2e-2});
    // boundary edges, and valence 4 (X) and 8 vertices
    all.push_back({"height-field grid 36 x 36",
                   makeGrid(36, 36, GridDiagonals::Alternating,
                            [](double x, double y) { return 0.3 * std::sin(2.0 * x) * std::cos(1.5 * y); }),
                   512, -1.0, 1e-3});
    for (double crease : {-1.0, 50.0}) {
        Result<TriangleMesh> cow = readMesh(QUINTESS_TEST_DATA_DIR "/meshes/cgal_cow.off");
        EXPECT_TRUE(cow.ok());
        if (cow.ok()) all.push_back({crease < 0 ? "cgal_cow" : "cgal_cow, creases at 50 deg", *cow, 1024, crease, crease < 0 ? 2e-2 : 4e-2});
    }
    return all;
}

} // namespace

// Exactly G1 (the bounds of g1_test.cpp), and close to the one solve: the parts move the border
// points away from the one solve's fair choice only as far as the border domain's ring of
// context leaves them. Measured: control points within 3.4e-4 (icosphere), 9.5e-3 (perturbed),
// 2.2e-4 (grid), 9.8e-3 / 2.0e-2 (cow, without and with creases) of their triangle's longest
// edge; the excursion as in one solve to 3 digits, the thin-plate energy within 0.1%. The part
// sizes here make the borders about half of each mesh (4096, the default, makes them a fifth
// of a big mesh).
TEST(G1Parts, ExactlyG1AndCloseToTheOneSolve) {
    for (const Case& c : cases()) {
        G1Options options;
        options.creaseAngleDegrees = c.creaseAngle;
        options.partFaces = c.partFaces;
        const Built parts = buildOrDie(c.mesh, options);
        options.partFaces = 0;
        const Built whole = buildOrDie(c.mesh, options);
        ASSERT_EQ(parts.table.patchCount(), c.mesh.triangles.size()) << c.name;
        ASSERT_EQ(whole.table.patchCount(), c.mesh.triangles.size()) << c.name;
        const uint32_t expectedParts = uint32_t((c.mesh.triangles.size() + c.partFaces - 1) / c.partFaces);
        EXPECT_EQ(parts.build.solveParts, expectedParts) << c.name;
        EXPECT_EQ(whole.build.solveParts, 1u) << c.name;
        EXPECT_LE(parts.check.g1MaxAngleRad, 1e-9) << c.name;
        EXPECT_LE(parts.check.c0MaxGap, 1e-12) << c.name;
        EXPECT_LE(parts.check.interpMaxError, 1e-12) << c.name;
        EXPECT_LE(parts.check.normalMaxAngleRad, 1e-9) << c.name;
        EXPECT_LE(parts.build.g1Residual, 1e-10) << c.name;
        EXPECT_LE(parts.check.g1Residual, 1e-9) << c.name;
        const double difference = controlPointDifference(c.mesh, parts.table, whole.table);
        EXPECT_LE(difference, c.difference) << c.name;
        EXPECT_LE(parts.check.maxExcursion, 1.05 * whole.check.maxExcursion + 0.01) << c.name;
        EXPECT_LE(parts.build.thinPlateEnergy, 1.05 * whole.build.thinPlateEnergy) << c.name;
        std::printf("    %s: %u parts, g1 %.1e rad, residual %.1e, control points %.1e edge lengths from the "
                    "one solve, excursion %.3f (one solve %.3f), energy %.5g (%.5g)\n",
                    c.name.c_str(), parts.build.solveParts, parts.check.g1MaxAngleRad, parts.build.g1Residual,
                    difference, parts.check.maxExcursion, whole.check.maxExcursion, parts.build.thinPlateEnergy,
                    whole.build.thinPlateEnergy);
    }
}

// The parts are independent: solved by one thread or two, the result is the same to the bit.
TEST(G1Parts, ThreadCountDoesNotChangeTheResult) {
    Result<TriangleMesh> cow = readMesh(QUINTESS_TEST_DATA_DIR "/meshes/cgal_cow.off");
    ASSERT_TRUE(cow.ok());
    G1Options options;
    options.partFaces = 1024;
    options.threads = 1;
    const Built one = buildOrDie(*cow, options);
    options.threads = 2;
    const Built two = buildOrDie(*cow, options);
    ASSERT_EQ(one.table.controlPoints.size(), two.table.controlPoints.size());
    EXPECT_GT(one.build.solveParts, 1u);
    size_t different = 0;
    for (size_t i = 0; i < one.table.controlPoints.size(); ++i)
        different += one.table.controlPoints[i] != two.table.controlPoints[i];
    EXPECT_EQ(different, 0u);
}

// Below kPartsFrom (3) parts' worth of triangles, and with partFaces = 0, one solve.
TEST(G1Parts, SmallMeshesAreSolvedAtOnce) {
    const TriangleMesh mesh = makeIcosphere(3);  // 1280 triangles
    G1Options options;
    options.partFaces = 427;
    EXPECT_EQ(buildOrDie(mesh, options).build.solveParts, 1u);
    options.partFaces = 426;
    EXPECT_EQ(buildOrDie(mesh, options).build.solveParts, 4u);
    options.partFaces = 0;
    EXPECT_EQ(buildOrDie(mesh, options).build.solveParts, 1u);
}

} // namespace quintess::test
