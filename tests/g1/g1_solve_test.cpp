// The G1 solve (host/src/g1/g1_solve.cpp) on a system small enough to know its answer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "g1/g1_internal.h"
#include "quintess/mesh_generators.h"
#include "quintess/mesh_topology.h"

namespace quintess::test {
using namespace quintess::g1;

// Two nearly dependent equations on two interior points of one patch (t = the twists at corners
// 0 and 1, c = the corners):
//   t0 + t1 - 2 c0 = 0,   t0 + (1 + d) t1 - 2 c0 - d c1 = 0,   so t1 = c1, t0 = 2 c0 - c1,
// consistent for every d, with a second singular value of about d / 2. The refinement converges
// at about eps / (eps + sigma^2) per step: at d = 1e-7 it alone stopped at a residual of 1.1e-8
// (the builder needs 1e-9) with both points 0.53 from the answer; GMRES on the same
// preconditioner takes over and meets both equations to rounding.
TEST(G1Solve, NearlyDependentEquationsConverge) {
    TriangleMesh mesh;
    mesh.positions = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.2, 0.9, 0.0}};
    mesh.triangles = {{0, 1, 2}};
    Result<MeshTopology> topo = buildTopology(mesh);
    ASSERT_TRUE(topo.ok()) << topo.error().message;
    const Layout layout = makeLayout(mesh, *topo);
    // every control point at its place on the flat triangle
    std::vector<glm::dvec3> points(layout.pointCount());
    for (const Bary& b : patchBary())
        points[layout.patchPoint(mesh, 0, b.n[0], b.n[1], b.n[2])] =
            (double(b.n[0]) * mesh.positions[0] + double(b.n[1]) * mesh.positions[1] +
             double(b.n[2]) * mesh.positions[2]) / 5.0;
    const uint32_t t0 = layout.faceBase(0), t1 = t0 + 1;
    for (double d : {1e-3, 1e-7}) {
        std::vector<Equation> equations(2);
        equations[0].terms = {{0, -2.0}, {t0, 1.0}, {t1, 1.0}};
        equations[1].terms = {{0, -2.0}, {1, -d}, {t0, 1.0}, {t1, 1.0 + d}};
        SolveInput in;
        in.mesh = &mesh;
        in.layout = &layout;
        in.equations = &equations;
        in.isUnknown.assign(layout.pointCount(), 0);
        for (int s = 0; s < 6; ++s) in.isUnknown[layout.faceBase(0) + s] = 1;
        in.rowScale = {1.0, 1.0};
        const SolveOutput out = solveG1(in, points, G1Options{});
        EXPECT_LE(out.residual, 1e-11) << "d = " << d << " after " << out.iterations << " iterations";
        EXPECT_LE(glm::length(out.points[t1] - mesh.positions[1]), 1e-8) << "d = " << d;
        EXPECT_LE(glm::length(out.points[t0] - (2.0 * mesh.positions[0] - mesh.positions[1])), 1e-8) << "d = " << d;
        std::printf("    d = %.0e: residual %.1e after %u iterations\n", d, out.residual, out.iterations);
    }
}

// The solve in parts (g1_parts.cpp) accepts its result only when every equation holds on the
// final points; otherwise the whole mesh is solved at once. Two equations on a grid in parts of
// 128 triangles, consistent together:
//   x + z - 2 c0 = 0  (edge E1, between two parts: x, z are twists of its two triangles)
//   x - c1 = 0        (edge E2, inside x's part and outside the border domain)
// so x = c1, z = 2 c0 - c1. The border solve sees only the first, fixes x and z near their
// defaults, and x's part cannot meet the second: solveInParts must say so, and solveG1 must
// fall back to one solve that meets both.
TEST(G1Solve, PartsThatMissAnEquationFallBackToOneSolve) {
    const TriangleMesh mesh = makeGrid(24, 24, GridDiagonals::Alternating);  // 1152 triangles
    Result<MeshTopology> topo = buildTopology(mesh);
    ASSERT_TRUE(topo.ok()) << topo.error().message;
    const Layout layout = makeLayout(mesh, *topo);
    const uint32_t F = layout.faceCount;
    ASSERT_EQ(F, 1152u);
    std::vector<uint32_t> all(F);
    for (uint32_t t = 0; t < F; ++t) all[t] = t;
    const uint32_t partFaces = 128;
    const std::vector<uint32_t> partOf = partitionFaces(mesh, all, (F + partFaces - 1) / partFaces);
    // cut edges, and the border: their triangles and one ring of triangles around them
    auto facesOf = [&](uint32_t e) {
        const uint32_t h = layout.canonical[e];
        return std::pair<uint32_t, uint32_t>(h / 3, topo->twin[h] / 3);
    };
    std::vector<uint8_t> border(F, 0), vertexMark(mesh.positions.size(), 0);
    uint32_t cutEdge = UINT32_MAX;
    for (uint32_t e = 0; e < layout.edgeCount; ++e) {
        if (topo->twin[layout.canonical[e]] == kNoHalfedge) continue;
        const auto [a, b] = facesOf(e);
        if (partOf[a] == partOf[b]) continue;
        border[a] = border[b] = 1;
        if (cutEdge == UINT32_MAX) cutEdge = e;
    }
    ASSERT_NE(cutEdge, UINT32_MAX);
    for (uint32_t t = 0; t < F; ++t)
        if (border[t])
            for (uint32_t v : mesh.triangles[t]) vertexMark[v] = 1;
    for (uint32_t t = 0; t < F; ++t)
        for (uint32_t v : mesh.triangles[t]) border[t] |= vertexMark[v];
    const auto [faceA, faceB] = facesOf(cutEdge);
    uint32_t innerEdge = UINT32_MAX;
    for (uint32_t e = 0; e < layout.edgeCount && innerEdge == UINT32_MAX; ++e) {
        if (topo->twin[layout.canonical[e]] == kNoHalfedge) continue;
        const auto [a, b] = facesOf(e);
        if (partOf[a] == partOf[faceA] && partOf[b] == partOf[faceA] && !border[a] && !border[b]) innerEdge = e;
    }
    ASSERT_NE(innerEdge, UINT32_MAX) << "no edge inside part " << partOf[faceA] << " outside the border";

    std::vector<glm::dvec3> points(layout.pointCount());
    for (uint32_t t = 0; t < F; ++t)
        for (const Bary& b : patchBary()) {
            const auto& tri = mesh.triangles[t];
            points[layout.patchPoint(mesh, t, b.n[0], b.n[1], b.n[2])] =
                (double(b.n[0]) * mesh.positions[tri[0]] + double(b.n[1]) * mesh.positions[tri[1]] +
                 double(b.n[2]) * mesh.positions[tri[2]]) / 5.0;
        }
    const uint32_t x = layout.faceBase(faceA), z = layout.faceBase(faceB);
    const uint32_t c0 = 0, c1 = uint32_t(mesh.positions.size() - 1);  // two grid corners
    std::vector<Equation> equations(2);
    equations[0].terms = {{c0, -2.0}, {x, 1.0}, {z, 1.0}};
    equations[0].edge = cutEdge;
    equations[1].terms = {{c1, -1.0}, {x, 1.0}};
    equations[1].edge = innerEdge;
    SolveInput in;
    in.mesh = &mesh;
    in.topo = &*topo;
    in.layout = &layout;
    in.equations = &equations;
    in.isUnknown.assign(layout.pointCount(), 0);
    for (uint32_t t = 0; t < F; ++t)
        for (int s = 0; s < 6; ++s) in.isUnknown[layout.faceBase(t) + s] = 1;
    in.rowScale = {1.0, 1.0};
    G1Options options;
    options.partFaces = partFaces;
    EXPECT_FALSE(solveInParts(in, points, options).has_value());
    const SolveOutput out = solveG1(in, points, options);
    EXPECT_EQ(out.parts, 1u);
    EXPECT_LE(out.residual, 1e-11);
    EXPECT_LE(glm::length(out.points[x] - mesh.positions[c1]), 1e-9);
    EXPECT_LE(glm::length(out.points[z] - (2.0 * mesh.positions[c0] - mesh.positions[c1])), 1e-9);
    // with the second equation moved to the cut edge, the parts meet both
    equations[1].edge = cutEdge;
    const std::optional<SolveOutput> parts = solveInParts(in, points, options);
    ASSERT_TRUE(parts.has_value());
    EXPECT_EQ(parts->parts, 9u);
    EXPECT_LE(glm::length(parts->points[x] - mesh.positions[c1]), 1e-9);
}

// fairingTriangle: triangles at least kMinFairingHeight high (height over the longest edge) come
// back as they are, bit for bit; thinner ones keep their longest edge and the foot of the apex
// on it, and get their apex moved out to exactly that height, in the plane of the triangle.
TEST(G1Fairing, ThinTrianglesAreMeasuredAtTheMinimumHeight) {
    ASSERT_EQ(kMinFairingHeight, 0.05);
    auto expectSame = [](const std::array<glm::dvec3, 3>& got, const glm::dvec3& a, const glm::dvec3& b,
                         const glm::dvec3& c) {
        EXPECT_EQ(got[0], a);
        EXPECT_EQ(got[1], b);
        EXPECT_EQ(got[2], c);
    };
    const glm::dvec3 o(0.0), x(4.0, 0.0, 0.0);
    const glm::dvec3 regular(2.0, 3.4, 0.1), justAbove(2.0, 0.2001, 0.0);
    expectSame(fairingTriangle(o, x, regular), o, x, regular);
    expectSame(fairingTriangle(x, justAbove, o), x, justAbove, o);
    // a needle (apex over the middle) and a cap (apex near one end, off the xy plane), in every
    // corner order
    const glm::dvec3 needle(2.0, 0.004, 0.0), cap(1.0, 0.001, 0.001);
    const glm::dvec3 needleApex(2.0, 0.2, 0.0);
    const glm::dvec3 capApex = glm::dvec3(1.0, 0.0, 0.0) + 0.2 * glm::normalize(glm::dvec3(0, 1, 1));
    for (int r = 0; r < 3; ++r) {
        std::array<glm::dvec3, 3> in = {o, x, needle}, want = {o, x, needleApex};
        std::rotate(in.begin(), in.begin() + r, in.end());
        std::rotate(want.begin(), want.begin() + r, want.end());
        const std::array<glm::dvec3, 3> got = fairingTriangle(in[0], in[1], in[2]);
        for (int i = 0; i < 3; ++i) EXPECT_LT(glm::length(got[i] - want[i]), 1e-15) << r << " " << i;
        in = {cap, o, x}, want = {capApex, o, x};
        std::rotate(in.begin(), in.begin() + r, in.end());
        std::rotate(want.begin(), want.begin() + r, want.end());
        const std::array<glm::dvec3, 3> gotCap = fairingTriangle(in[0], in[1], in[2]);
        for (int i = 0; i < 3; ++i) EXPECT_LT(glm::length(gotCap[i] - want[i]), 1e-15) << r << " " << i;
    }
    // collinear corners (which the mesh checks reject) still give a triangle of that height
    const std::array<glm::dvec3, 3> flat = fairingTriangle(o, x, glm::dvec3(1.0, 0.0, 0.0));
    EXPECT_EQ(flat[0], o);
    EXPECT_EQ(flat[1], x);
    EXPECT_NEAR(flat[2].x, 1.0, 1e-15);
    EXPECT_NEAR(std::hypot(flat[2].y, flat[2].z), 0.2, 1e-15);
    // the energy of moving a corner point: about (0.2 / 0.004)^3 = 1.25e5 times larger over the
    // needle itself than over its fairing triangle (area times the metric's 1 / h^4)
    const std::array<double, 441> thin = thinPlateMatrix(o, x, needle);
    const std::array<glm::dvec3, 3> f = fairingTriangle(o, x, needle);
    const std::array<double, 441> fair = thinPlateMatrix(f[0], f[1], f[2]);
    const double ratio = thin[0] / fair[0];
    std::printf("    needle / fairing triangle energy: %.4g\n", ratio);
    EXPECT_GT(ratio, 0.8 * 1.25e5);
    EXPECT_LT(ratio, 1.25e5);
}

} // namespace quintess::test
