// G1 quintic construction: exact G1 on every mesh kind the paper's construction fails on, and
// shape on sphere data. Every test builds, then measures with checkG1Table (which re-derives
// everything from the patches).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "quintess/evaluate.h"
#include "quintess/g1_quintic.h"
#include "quintess/mesh_generators.h"

using namespace quintess;

namespace {

// Bounds every exact-G1 test asserts (the contract) and the excursion bound we state:
// no control point further than 0.75 of its triangle's longest edge from the flat triangle.
constexpr double kG1Angle = 1e-9, kC0Gap = 1e-12, kInterp = 1e-12, kNormal = 1e-9;
constexpr double kExcursion = 0.75;

struct Built {
    PatchTable table;
    G1BuildReport build;
    G1CheckReport check;
};

Built buildOrDie(const TriangleMesh& mesh, const G1Options& options = {}) {
    Built b;
    Result<PatchTable> r = buildG1Patches(mesh, options, &b.build);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    if (!r.ok()) return b;
    b.table = std::move(r).value();
    b.check = checkG1Table(b.table);
    return b;
}

void expectExactG1(const Built& b, double excursion = kExcursion) {
    EXPECT_LE(b.check.g1_max_angle_rad, kG1Angle);
    EXPECT_LE(b.check.c0_max_gap, kC0Gap);
    EXPECT_LE(b.check.interp_max_error, kInterp);
    EXPECT_LE(b.check.normal_max_angle_rad, kNormal);
    EXPECT_LE(b.check.g1_residual, 1e-9);
    EXPECT_LE(b.build.g1Residual, 1e-12);
    EXPECT_LE(b.check.max_excursion, excursion);
    std::printf("    g1 %.2e rad  c0 %.1e  interp %.1e  normal %.1e  residual %.1e/%.1e  "
                "excursion %.3f  X %u  quad %u  iters %u\n",
                b.check.g1_max_angle_rad, b.check.c0_max_gap, b.check.interp_max_error,
                b.check.normal_max_angle_rad, b.check.g1_residual, b.build.g1Residual,
                b.check.max_excursion, b.check.x_vertices, b.build.quadraticEdges,
                b.build.iterations);
}

// Max radial deviation / R and max normal error (rad) against the sphere, sampled at the 136
// points (i, j)/15 of every patch (the MATH.md yardstick).
struct SphereError {
    double radial = 0.0, normal = 0.0;
};
SphereError sphereError(const PatchTable& table, const glm::dvec3& centre, double R) {
    SphereError e;
    for (uint32_t p = 0; p < table.patchCount(); ++p)
        for (int i = 0; i <= 15; ++i)
            for (int j = 0; i + j <= 15; ++j) {
                const PatchSample s = evaluatePatch(table, {p, i / 15.0, j / 15.0}, 1);
                const glm::dvec3 d = s.position - centre;
                e.radial = std::max(e.radial, std::abs(glm::length(d) - R) / R);
                const glm::dvec3 n = glm::cross(s.du, s.dv);
                e.normal = std::max(e.normal, std::atan2(glm::length(glm::cross(n, d)), glm::dot(n, d)));
            }
    return e;
}

} // namespace

TEST(G1Build, Icosahedron) {
    Built b = buildOrDie(makeIcosahedron());
    expectExactG1(b);
    EXPECT_EQ(b.check.x_vertices, 0u);
    const SphereError e = sphereError(b.table, glm::dvec3(0.0), 1.0);
    std::printf("    icosahedron: radial %.3e R, normal %.3f deg\n", e.radial, e.normal * 180 / M_PI);
}

TEST(G1Build, OctahedronHasSixXVertices) {
    Built b = buildOrDie(makeOctahedron());
    expectExactG1(b);
    EXPECT_EQ(b.build.xVertices, 6u);
    EXPECT_EQ(b.check.x_vertices, 6u);
}

TEST(G1Build, Icosphere2) {
    Built b = buildOrDie(makeIcosphere(2));
    expectExactG1(b);
    const SphereError e = sphereError(b.table, glm::dvec3(0.0), 1.0);
    std::printf("    icosphere(2): radial %.3e R, normal %.3f deg\n", e.radial, e.normal * 180 / M_PI);
}
