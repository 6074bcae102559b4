// Closed directions: a circle-like ring, a torus (closed x closed, from the 4 x 8 vertices of
// catmark_torus_quads.obj), a cylinder (closed in u, natural in v). Each is C2 across its seam.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

#include "bb_test_util.h"
#include "quintess/bb_spline.h"
#include "quintess/evaluate.h"

namespace quintess::test {

namespace {

// Largest difference of value, first and second derivatives between two samples.
double jump(const PatchSample& a, const PatchSample& b) {
    double m = 0.0;
    for (const auto& [x, y] : {std::pair{a.position, b.position}, {a.du, b.du}, {a.dv, b.dv}, {a.duu, b.duu},
                               {a.duv, b.duv}, {a.dvv, b.dvv}})
        m = std::max(m, glm::length(x - y));
    return m;
}

std::vector<glm::dvec3> readObjVertices(const std::string& path) {
    std::ifstream in(path);
    std::vector<glm::dvec3> v;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream f(line);
        std::string tag;
        glm::dvec3 p;
        if (f >> tag && tag == "v" && f >> p.x >> p.y >> p.z) v.push_back(p);
    }
    return v;
}

} // namespace

TEST(BBClosed, RingIsC2AcrossTheSeamAndCloseToTheCircle) {
    const int n = 8;
    std::vector<glm::dvec3> p;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * std::numbers::pi * i / n;
        p.push_back({std::cos(a), std::sin(a), 0.0});
    }
    for (const bool rational : {false, true}) {
        std::vector<double> w(n, 1.0);
        if (rational)
            for (int i = 0; i < n; ++i) w[i] = 1.0 + 0.5 * (i % 2); // alternating: still a closed ring
        Result<BBSpline> s = buildBBSplineCurve(p, w, EndCondition::Closed);
        ASSERT_TRUE(s.ok()) << s.error().message;
        ASSERT_EQ(s->table.patchCount(), uint32_t(n));
        // The seam: segment n-1 ends where segment 0 starts, with equal derivatives.
        const PatchSample end = evaluatePatch(s->table, {n - 1, 1.0, 0.0}, 2);
        const PatchSample start = evaluatePatch(s->table, {0, 0.0, 0.0}, 2);
        EXPECT_LT(jump(end, start), 1e-13);
        EXPECT_LT(glm::length(start.position - p[0]), 1e-15);
        Result<BBCheckReport> rep = checkBBSpline(s->table);
        ASSERT_TRUE(rep.ok());
        EXPECT_EQ(rep->joins, uint32_t(n));
        EXPECT_LE(rep->c2MaxJump, 1e-12);
        EXPECT_LE(rep->interpMaxError, 1e-15);
        double worst = 0.0;
        for (int seg = 0; seg < n; ++seg)
            for (int k = 0; k <= 20; ++k)
                worst = std::max(worst, std::abs(glm::length(evaluatePatch(s->table, {uint32_t(seg), k / 20.0, 0}, 0).position) - 1.0));
        if (!rational) {
            // Mid-segment, BB(1/2) = (-1/16, 9/16, 9/16, -1/16): the radius there is exactly
            // 9/8 cos(pi/8) - 1/8 cos(3 pi/8) = 0.99153, and that is the worst point.
            const double mid = 9.0 / 8.0 * std::cos(std::numbers::pi / 8) - 1.0 / 8.0 * std::cos(3 * std::numbers::pi / 8);
            EXPECT_NEAR(glm::length(evaluatePatch(s->table, {3, 0.5, 0}, 0).position), mid, 1e-15);
            EXPECT_NEAR(worst, 1.0 - mid, 1e-12);
        } else {
            std::printf("    rational ring: radius within %.4g of 1\n", worst);
            EXPECT_LT(worst, 4e-3);  // measured 2.56e-3
        }
    }
}

TEST(BBClosed, TorusFromCatmarkQuadsIsC2Everywhere) {
    const auto v = readObjVertices(std::string(QUINTESS_TEST_DATA_DIR) + "/meshes/catmark_torus_quads.obj");
    ASSERT_EQ(v.size(), 32u);
    // Vertex 4k + j is point j of cross-section k: rows = 8 sections (v), columns = 4 (u).
    std::mt19937 rng(8);
    for (const bool rational : {false, true}) {
        const std::vector<double> w = rational ? randomWeights(32, rng) : std::vector<double>(32, 1.0);
        Result<BBSpline> s = buildBBSplineSurface(8, 4, v, w, EndCondition::Closed, EndCondition::Closed);
        ASSERT_TRUE(s.ok()) << s.error().message;
        ASSERT_EQ(s->table.patchCount(), 32u);
        ASSERT_EQ(s->table.controlPoints.size(), 32u) << "closed x closed needs no phantom points";
        Result<BBCheckReport> rep = checkBBSpline(s->table);
        ASSERT_TRUE(rep.ok());
        EXPECT_EQ(rep->joins, 64u);
        EXPECT_EQ(rep->interpolatedPoints, 32u);
        EXPECT_LE(rep->interpMaxError, 1e-15);
        EXPECT_LE(rep->c0MaxJump, 1e-15);
        EXPECT_LE(rep->c1MaxJump, 1e-12);
        EXPECT_LE(rep->c2MaxJump, 1e-12);
        // Both seams explicitly: u (patch column 3 -> 0) and v (patch row 7 -> 0).
        for (double t : {0.0, 0.3, 1.0}) {
            EXPECT_LT(jump(evaluatePatch(s->table, {2 * 4 + 3, 1.0, t}, 2), evaluatePatch(s->table, {2 * 4 + 0, 0.0, t}, 2)), 1e-12);
            EXPECT_LT(jump(evaluatePatch(s->table, {7 * 4 + 1, t, 1.0}, 2), evaluatePatch(s->table, {0 * 4 + 1, t, 0.0}, 2)), 1e-12);
        }
    }
}

TEST(BBClosed, CylinderClosedInUNaturalInV) {
    const uint32_t R = 5, C = 6; // 5 rings along z, 6 points around
    std::vector<glm::dvec3> p;
    std::vector<double> w;
    for (uint32_t r = 0; r < R; ++r)
        for (uint32_t c = 0; c < C; ++c) {
            const double a = 2.0 * std::numbers::pi * c / C;
            p.push_back({std::cos(a), std::sin(a), 0.7 * r});
            w.push_back(1.0 + 0.3 * std::sin(1.7 * r + c));
        }
    Result<BBSpline> s = buildBBSplineSurface(R, C, p, w, EndCondition::Closed, EndCondition::Natural);
    ASSERT_TRUE(s.ok()) << s.error().message;
    ASSERT_EQ(s->table.patchCount(), (R - 1) * C);
    EXPECT_EQ(s->table.controlPoints.size(), R * C + 2 * C) << "phantom rows only";
    Result<BBCheckReport> rep = checkBBSpline(s->table);
    ASSERT_TRUE(rep.ok());
    EXPECT_EQ(rep->joins, (R - 1) * C + (R - 2) * C);
    EXPECT_LE(rep->interpMaxError, 1e-15);
    EXPECT_LE(rep->c2MaxJump, 1e-12);
    EXPECT_LE(rep->naturalEndMaxSecondDerivative, 1e-13);
    for (double v : {0.0, 0.5, 1.0})
        EXPECT_LT(jump(evaluatePatch(s->table, {1 * C + C - 1, 1.0, v}, 2), evaluatePatch(s->table, {1 * C, 0.0, v}, 2)), 1e-12);
}

} // namespace quintess::test
