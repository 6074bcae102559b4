// The CPU reference evaluator against closed forms and finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "eval/bernstein.h"
#include "quintess/evaluate.h"

namespace quintess::test {

namespace {

// A quintic triangle net sampled from a known polynomial: the Bezier form of f is exact when
// f has degree <= 5, so control points from blossoming are not needed if we test with a linear
// map (degree elevation of a linear patch puts b_ijk at the barycentric point (i,j,k)/5).
std::array<glm::dvec4, 21> linearNet(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2) {
    std::array<glm::dvec4, 21> net{};
    for (uint32_t k = 0; k <= 5; ++k)
        for (uint32_t j = 0; j + k <= 5; ++j) {
            const double i = 5.0 - j - k;
            net[quinticIndex(j, k)] = glm::dvec4((i * p0 + double(j) * p1 + double(k) * p2) / 5.0, 1.0);
        }
    return net;
}

std::array<glm::dvec4, 21> randomNet(std::mt19937& rng) {
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    std::array<glm::dvec4, 21> net{};
    for (auto& p : net) p = glm::dvec4(d(rng), d(rng), d(rng), 1.0);
    return net;
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

// Central differences of position / first derivatives, step h.
void checkDerivativesByDifferences(PatchType type, const glm::dvec4* net, double u, double v) {
    const double h = 1e-5;
    auto at = [&](double uu, double vv) { return evaluateControlPoints(type, net, uu, vv, 2); };
    const PatchSample s = at(u, v);
    const PatchSample su0 = at(u - h, v), su1 = at(u + h, v);
    const PatchSample sv0 = at(u, v - h), sv1 = at(u, v + h);
    expectNear(s.du, (su1.position - su0.position) / (2 * h), 1e-7);
    expectNear(s.duu, (su1.du - su0.du) / (2 * h), 1e-6);
    if (type != PatchType::BBCurve) {
        expectNear(s.dv, (sv1.position - sv0.position) / (2 * h), 1e-7);
        expectNear(s.duv, (sv1.du - sv0.du) / (2 * h), 1e-6);
        expectNear(s.dvv, (sv1.dv - sv0.dv) / (2 * h), 1e-6);
    }
}

} // namespace

TEST(QuinticTriangle, CornersAreTheCornerControlPoints) {
    std::mt19937 rng(1);
    const auto net = randomNet(rng);
    auto P = [&](double u, double v) { return evaluateControlPoints(PatchType::QuinticTriangle, net.data(), u, v, 0).position; };
    expectNear(P(0, 0), glm::dvec3(net[quinticIndex(0, 0)]), 1e-15);
    expectNear(P(1, 0), glm::dvec3(net[quinticIndex(5, 0)]), 1e-15);
    expectNear(P(0, 1), glm::dvec3(net[quinticIndex(0, 5)]), 1e-15);
}

TEST(QuinticTriangle, ReproducesALinearMap) {
    const glm::dvec3 p0(1, 2, 3), p1(4, -1, 0), p2(-2, 5, 1);
    const auto net = linearNet(p0, p1, p2);
    const PatchSample s = evaluateControlPoints(PatchType::QuinticTriangle, net.data(), 0.3, 0.2, 2);
    expectNear(s.position, 0.5 * p0 + 0.3 * p1 + 0.2 * p2, 1e-14);
    expectNear(s.du, p1 - p0, 1e-13);
    expectNear(s.dv, p2 - p0, 1e-13);
    expectNear(s.duu, glm::dvec3(0.0), 1e-12);
    expectNear(s.normal, glm::normalize(glm::cross(p1 - p0, p2 - p0)), 1e-14);
}

TEST(QuinticTriangle, DerivativesMatchFiniteDifferences) {
    std::mt19937 rng(2);
    for (int trial = 0; trial < 5; ++trial) {
        const auto net = randomNet(rng);
        checkDerivativesByDifferences(PatchType::QuinticTriangle, net.data(), 0.2, 0.3);
        checkDerivativesByDifferences(PatchType::QuinticTriangle, net.data(), 0.6, 0.1);
    }
}

// A Gregory net: the quintic net, then three second twist copies.
std::array<glm::dvec4, 24> gregoryNet(const std::array<glm::dvec4, 21>& quintic, std::mt19937& rng, double spread) {
    std::uniform_real_distribution<double> d(-spread, spread);
    std::array<glm::dvec4, 24> net{};
    for (int i = 0; i < 21; ++i) net[size_t(i)] = quintic[size_t(i)];
    const uint32_t twist[3] = {quinticIndex(1, 1), quinticIndex(3, 1), quinticIndex(1, 3)};
    for (int c = 0; c < 3; ++c)
        net[size_t(21 + c)] = quintic[twist[c]] + glm::dvec4(d(rng), d(rng), d(rng), 0.0);
    return net;
}

TEST(GregoryTriangle, EqualTwistCopiesAreTheQuintic) {
    std::mt19937 rng(5);
    const auto quintic = randomNet(rng);
    const auto net = gregoryNet(quintic, rng, 0.0);
    for (const glm::dvec2 uv : {glm::dvec2(0.2, 0.3), glm::dvec2(0.0, 0.0), glm::dvec2(0.5, 0.5), glm::dvec2(0.0, 0.7)}) {
        const PatchSample g = evaluateControlPoints(PatchType::GregoryTriangle, net.data(), uv.x, uv.y, 2);
        const PatchSample q = evaluateControlPoints(PatchType::QuinticTriangle, quintic.data(), uv.x, uv.y, 2);
        expectNear(g.position, q.position, 1e-15);
        expectNear(g.du, q.du, 1e-14);
        expectNear(g.dvv, q.dvv, 1e-13);
    }
}

// Along each edge the patch and its cross-boundary derivative are those of the quintic whose twists
// are the edge's own copies: edge 0 (v = 0) owns corner 0's first copy and corner 1's second.
TEST(GregoryTriangle, EachEdgeSeesItsOwnTwistCopies) {
    std::mt19937 rng(6);
    const auto net = gregoryNet(randomNet(rng), rng, 0.5);
    const uint32_t twist[3] = {quinticIndex(1, 1), quinticIndex(3, 1), quinticIndex(1, 3)};
    for (int e = 0; e < 3; ++e) {
        std::array<glm::dvec4, 21> own{};
        for (int i = 0; i < 21; ++i) own[size_t(i)] = net[size_t(i)];
        const int arriving = (e + 1) % 3;  // the edge arrives at its second corner
        own[twist[arriving]] = net[size_t(21 + arriving)];
        for (double s : {0.1, 0.37, 0.5, 0.8}) {
            const glm::dvec2 uv = e == 0 ? glm::dvec2(s, 0) : e == 1 ? glm::dvec2(1 - s, s) : glm::dvec2(0, 1 - s);
            const PatchSample g = evaluateControlPoints(PatchType::GregoryTriangle, net.data(), uv.x, uv.y, 1);
            const PatchSample q = evaluateControlPoints(PatchType::QuinticTriangle, own.data(), uv.x, uv.y, 1);
            expectNear(g.position, q.position, 1e-14);
            expectNear(g.du, q.du, 1e-13);
            expectNear(g.dv, q.dv, 1e-13);
        }
    }
}

TEST(GregoryTriangle, DerivativesMatchFiniteDifferencesAndCornersHaveTheirLimits) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 5; ++trial) {
        const auto quintic = randomNet(rng);
        const auto net = gregoryNet(quintic, rng, 0.5);
        checkDerivativesByDifferences(PatchType::GregoryTriangle, net.data(), 0.2, 0.3);
        checkDerivativesByDifferences(PatchType::GregoryTriangle, net.data(), 0.6, 0.1);
        checkDerivativesByDifferences(PatchType::GregoryTriangle, net.data(), 0.05, 0.9);
        // at a corner: the corner point, the quintic's first derivatives (the blend's vanish),
        // and the mean-twist quintic's second derivatives (the definition there)
        std::array<glm::dvec4, 21> mean = quintic;
        const uint32_t twist[3] = {quinticIndex(1, 1), quinticIndex(3, 1), quinticIndex(1, 3)};
        for (int c = 0; c < 3; ++c) mean[twist[c]] = 0.5 * (net[twist[c]] + net[size_t(21 + c)]);
        for (const glm::dvec2 uv : {glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(0, 1)}) {
            const PatchSample g = evaluateControlPoints(PatchType::GregoryTriangle, net.data(), uv.x, uv.y, 2);
            const PatchSample m = evaluateControlPoints(PatchType::QuinticTriangle, mean.data(), uv.x, uv.y, 2);
            expectNear(g.position, m.position, 1e-15);
            expectNear(g.du, m.du, 1e-14);
            expectNear(g.duv, m.duv, 1e-13);
            // approaching the corner, the first derivatives tend to the corner's
            const glm::dvec2 in = uv + 1e-7 * (glm::dvec2(1.0 / 3.0, 1.0 / 3.0) - uv);
            const PatchSample near = evaluateControlPoints(PatchType::GregoryTriangle, net.data(), in.x, in.y, 2);
            expectNear(near.du, g.du, 1e-5);
            expectNear(near.dv, g.dv, 1e-5);
            EXPECT_TRUE(std::isfinite(near.duu.x) && std::isfinite(near.duv.y) && std::isfinite(near.dvv.z));
        }
    }
}

TEST(BBBasis, PropertiesDerivedFromTheMatrix) {
    using eval::bbBasis;
    const auto b0 = bbBasis(0.0), b1 = bbBasis(1.0);
    const double v0[4] = {0, 1, 0, 0}, v1[4] = {0, 0, 1, 0};
    const double d0[4] = {-0.5, 0, 0.5, 0}, d1[4] = {0, -0.5, 0, 0.5};
    const double s0[4] = {1, -2, 1, 0}, s1[4] = {0, 1, -2, 1};
    for (int i = 0; i < 4; ++i) {
        EXPECT_DOUBLE_EQ(b0.value[i], v0[i]);
        EXPECT_DOUBLE_EQ(b1.value[i], v1[i]);
        EXPECT_NEAR(b0.d1[i], d0[i], 1e-15);
        EXPECT_NEAR(b1.d1[i], d1[i], 1e-14);
        EXPECT_NEAR(b0.d2[i], s0[i], 1e-15);
        EXPECT_NEAR(b1.d2[i], s1[i], 1e-13);
    }
    for (double t = 0.0; t <= 1.0; t += 1.0 / 64) {
        const auto b = bbBasis(t), m = bbBasis(1.0 - t);
        EXPECT_NEAR(b.value[0] + b.value[1] + b.value[2] + b.value[3], 1.0, 1e-15);
        for (int i = 0; i < 4; ++i) EXPECT_NEAR(b.value[i], m.value[3 - i], 1e-15); // symmetry
        // Closed forms (docs/PAPERS.md).
        EXPECT_NEAR(b.value[0], -0.5 * t * std::pow(1 - t, 3) * (1 + 2 * t), 1e-15);
        EXPECT_NEAR(b.value[3], -0.5 * t * t * t * (1 - t) * (3 - 2 * t), 1e-15);
        EXPECT_GE(b.value[1] + b.value[2], 1.0 - 1e-15);
        EXPECT_LE(b.value[1] + b.value[2], 9.0 / 8.0 + 1e-15);
    }
}

TEST(BBSurface, RationalDerivativesMatchFiniteDifferences) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> d(-1.0, 1.0), w(0.7, 1.4);
    glm::dvec4 net[16];
    for (auto& p : net) {
        const double wi = w(rng);
        p = glm::dvec4(d(rng) * wi, d(rng) * wi, d(rng) * wi, wi);
    }
    checkDerivativesByDifferences(PatchType::BBSurface, net, 0.3, 0.7);
    checkDerivativesByDifferences(PatchType::BBSurface, net, 0.5, 0.5);
    // Corners interpolate the inner 2x2 points (paper, section 3 proof (1)).
    const PatchSample c = evaluateControlPoints(PatchType::BBSurface, net, 0.0, 0.0, 0);
    expectNear(c.position, glm::dvec3(net[5]) / net[5].w, 1e-15);
    const PatchSample c2 = evaluateControlPoints(PatchType::BBSurface, net, 1.0, 0.0, 0);
    expectNear(c2.position, glm::dvec3(net[6]) / net[6].w, 1e-14);
}

TEST(BBCurve, RationalDerivativesMatchFiniteDifferences) {
    const glm::dvec4 net[4] = {{0, 0, 0, 1}, {1.2, 2.4, 0, 1.2}, {1.6, 0.8, 0.8, 0.8}, {3, 1, 1, 1}};
    checkDerivativesByDifferences(PatchType::BBCurve, net, 0.4, 0.0);
    const PatchSample s = evaluateControlPoints(PatchType::BBCurve, net, 0.0, 0.0, 1);
    expectNear(s.position, glm::dvec3(1, 2, 0), 1e-15);
}

TEST(EvaluatePatches, WritesStridedOutputs) {
    PatchTable t;
    t.type = PatchType::QuinticTriangle;
    const auto net = linearNet({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    t.controlPoints.assign(net.begin(), net.end());
    for (uint32_t i = 0; i < 21; ++i) t.controlIndices.push_back(i);
    const PatchCoord coords[2] = {{0, 0.25, 0.5}, {0, 0.5, 0.0}};
    std::vector<double> buffer(2 * 7, -1.0); // interleaved: position (3), normal (3), pad (1)
    EvalOutputs out;
    out.position = buffer.data();
    out.positionDesc = {0, 3, 7};
    out.normal = buffer.data();
    out.normalDesc = {3, 3, 7};
    evaluatePatches(t, coords, 2, out);
    EXPECT_DOUBLE_EQ(buffer[0], 0.25);
    EXPECT_DOUBLE_EQ(buffer[1], 0.5);
    EXPECT_DOUBLE_EQ(buffer[5], 1.0);  // normal z
    EXPECT_DOUBLE_EQ(buffer[6], -1.0); // padding untouched
    EXPECT_DOUBLE_EQ(buffer[7], 0.5);
    EXPECT_DOUBLE_EQ(buffer[12], 1.0);
}

} // namespace quintess::test
