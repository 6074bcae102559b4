// Builder: numbering, interpolation, C2 across joins on random rational data, natural ends,
// patch file round trip, and rejection of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "bb_test_util.h"
#include "quintess/bb_spline.h"
#include "quintess/evaluate.h"

namespace quintess::test {

namespace {

constexpr EndCondition kModes[3] = {EndCondition::Natural, EndCondition::Closed, EndCondition::Given};

glm::dvec3 at(const PatchTable& t, uint32_t patch, double u, double v, int d = 0) {
    return evaluatePatch(t, {patch, u, v}, d).position;
}

BBSpline buildOk(uint32_t rows, uint32_t cols, const std::vector<glm::dvec3>& p, const std::vector<double>& w,
                 EndCondition eu, EndCondition ev) {
    Result<BBSpline> s = buildBBSplineSurface(rows, cols, p, w, eu, ev);
    // A failure ends the test with the builder's message (an empty spline indexed would crash).
    if (!s.ok()) throw std::runtime_error("buildBBSplineSurface failed: " + s.error().message);
    return std::move(s).value();
}

// Gives the patch owning control index `slot` its own copy of that point (the neighbours keep the
// shared one) and returns it, to be moved.
glm::dvec4& ownCopy(PatchTable& t, uint32_t slot) {
    t.controlPoints.push_back(t.controlPoints[t.controlIndices[slot]]);
    t.controlIndices[slot] = uint32_t(t.controlPoints.size() - 1);
    return t.controlPoints.back();
}

} // namespace

TEST(BBNumbering, PatchCountsAndStartPoints) {
    EXPECT_EQ(bbPatchCount(5, EndCondition::Natural), 4u);
    EXPECT_EQ(bbPatchCount(5, EndCondition::Closed), 5u);
    EXPECT_EQ(bbPatchCount(5, EndCondition::Given), 2u);
    EXPECT_EQ(bbPatchStartPoint(0, 5, EndCondition::Given), 1u);
    EXPECT_EQ(bbPatchStartPoint(3, 5, EndCondition::Natural), 3u);
    EXPECT_EQ(bbMinPoints(EndCondition::Natural), 2u);
    EXPECT_EQ(bbMinPoints(EndCondition::Closed), 3u);
    EXPECT_EQ(bbMinPoints(EndCondition::Given), 4u);
}

TEST(BBNumbering, SurfaceCornersMapToTheIssuesGridPoints) {
    std::mt19937 rng(7);
    const uint32_t R = 5, C = 6;
    const auto p = wavyGrid(R, C, rng);
    const auto w = randomWeights(p.size(), rng);
    for (EndCondition eu : kModes)
        for (EndCondition ev : kModes) {
            const BBSpline s = buildOk(R, C, p, w, eu, ev);
            const uint32_t pu = bbPatchCount(C, eu), pv = bbPatchCount(R, ev);
            ASSERT_EQ(s.table.patchCount(), pu * pv);
            const uint32_t su = eu == EndCondition::Given ? 1 : 0, sv = ev == EndCondition::Given ? 1 : 0;
            for (uint32_t r = 0; r < pv; ++r)
                for (uint32_t c = 0; c < pu; ++c) {
                    const uint32_t patch = r * pu + c; // the issue: index = r * (patches per row) + c
                    const uint32_t gr = r + sv, gc = c + su;
                    auto grid = [&](uint32_t rr, uint32_t cc) { return p[(rr % R) * C + cc % C]; };
                    EXPECT_LT(glm::length(at(s.table, patch, 0, 0) - grid(gr, gc)), 1e-13);
                    EXPECT_LT(glm::length(at(s.table, patch, 1, 0) - grid(gr, gc + 1)), 1e-13);
                    EXPECT_LT(glm::length(at(s.table, patch, 0, 1) - grid(gr + 1, gc)), 1e-13);
                    EXPECT_LT(glm::length(at(s.table, patch, 1, 1) - grid(gr + 1, gc + 1)), 1e-13);
                }
            // Grid points are control points 0..R*C-1, homogeneous.
            for (size_t i = 0; i < p.size(); ++i) {
                EXPECT_EQ(s.table.controlPoints[i], glm::dvec4(w[i] * p[i], w[i]));
            }
            EXPECT_EQ(s.table.source.rows, R);
            EXPECT_EQ(s.table.source.cols, C);
            EXPECT_EQ(s.table.source.endU, eu);
            EXPECT_EQ(s.table.source.endV, ev);
            EXPECT_EQ(s.table.source.weights, w);
        }
}

TEST(BBNumbering, CurveSegmentsStartAtTheirPoint) {
    std::mt19937 rng(3);
    const auto p = randomCurvePoints(7, rng);
    const auto w = randomWeights(7, rng);
    for (EndCondition e : kModes) {
        Result<BBSpline> s = buildBBSplineCurve(p, w, e);
        ASSERT_TRUE(s.ok()) << s.error().message;
        ASSERT_EQ(s->table.type, PatchType::BBCurve);
        ASSERT_EQ(s->table.patchCount(), bbPatchCount(7, e));
        const uint32_t shift = e == EndCondition::Given ? 1 : 0;
        for (uint32_t seg = 0; seg < s->table.patchCount(); ++seg) {
            EXPECT_LT(glm::length(at(s->table, seg, 0, 0) - p[seg + shift]), 1e-13);
            EXPECT_LT(glm::length(at(s->table, seg, 1, 0) - p[(seg + shift + 1) % 7]), 1e-13);
        }
    }
}

// Every mode combination, random weights: every point that should be interpolated is, and value,
// first and second partials agree across every join to round-off (docs/PAPERS.md: C2 is exact).
TEST(BBContinuity, RandomRationalSurfacesAreC2AndInterpolate) {
    std::mt19937 rng(11);
    BBCheckReport worst;
    worst.minDenominator = 1e300;
    for (int trial = 0; trial < 3; ++trial)
        for (EndCondition eu : kModes)
            for (EndCondition ev : kModes) {
                const uint32_t R = 5 + trial, C = 4 + 2 * trial;
                const auto p = wavyGrid(R, C, rng);
                const auto w = randomWeights(p.size(), rng);
                const BBSpline s = buildOk(R, C, p, w, eu, ev);
                Result<BBCheckReport> rep = checkBBSpline(s.table);
                ASSERT_TRUE(rep.ok()) << rep.error().message;
                SCOPED_TRACE(std::string("u ") + endConditionName(eu) + ", v " + endConditionName(ev));
                EXPECT_LE(rep->interpMaxError, 1e-14);
                EXPECT_LE(rep->c0MaxJump, 1e-14);
                EXPECT_LE(rep->c1MaxJump, 1e-12);
                EXPECT_LE(rep->c2MaxJump, 1e-12);
                EXPECT_GT(rep->minDenominator, 0.0);
                worst.interpMaxError = std::max(worst.interpMaxError, rep->interpMaxError);
                worst.c1MaxJump = std::max(worst.c1MaxJump, rep->c1MaxJump);
                worst.c2MaxJump = std::max(worst.c2MaxJump, rep->c2MaxJump);
                worst.minDenominator = std::min(worst.minDenominator, rep->minDenominator);
                const uint32_t interpolatedR = ev == EndCondition::Given ? R - 2 : R;
                const uint32_t interpolatedC = eu == EndCondition::Given ? C - 2 : C;
                EXPECT_EQ(rep->interpolatedPoints, interpolatedR * interpolatedC);
                const uint32_t pu = bbPatchCount(C, eu), pv = bbPatchCount(R, ev);
                const uint32_t joinsU = (eu == EndCondition::Closed ? pu : pu - 1) * pv;
                const uint32_t joinsV = (ev == EndCondition::Closed ? pv : pv - 1) * pu;
                EXPECT_EQ(rep->joins, joinsU + joinsV);
                // The join is not trivially smooth: derivatives there are of order one.
                EXPECT_GT(glm::length(evaluatePatch(s.table, {0, 1.0, 0.5}, 2).duu), 1e-3);
            }
    std::printf("[ figures  ] 27 random rational surfaces: interp %.3g, c1 %.3g, c2 %.3g, min denominator %.4g\n",
                worst.interpMaxError, worst.c1MaxJump, worst.c2MaxJump, worst.minDenominator);
}

// The jumps above are exactly zero (BB, BB', BB'' at t = 0 and 1 are small dyadic numbers, so
// both sides sum the same products); this shows the measurement does see a broken join.
TEST(BBContinuity, CheckSeesABrokenJoin) {
    std::mt19937 rng(12);
    const auto p = wavyGrid(4, 5, rng);
    BBSpline s = buildOk(4, 5, p, randomWeights(p.size(), rng), EndCondition::Natural, EndCondition::Natural);
    // Give patch 1 its own copy of its control point (row 1, column 3), moved slightly: the join
    // with patch 0 (which uses it with BB_3(u) = 0 at u = 1, but BB_3'(1) != 0) loses C1 and C2.
    PatchTable& t = s.table;
    glm::dvec4& moved = ownCopy(t, 16 * 1 + 4 * 1 + 3);
    moved.x += 1e-3 * moved.w;
    Result<BBCheckReport> rep = checkBBSpline(t);
    ASSERT_TRUE(rep.ok());
    EXPECT_GT(rep->c1MaxJump, 1e-6);
    EXPECT_GT(rep->c2MaxJump, 1e-6);
}

// A break of C2 alone: patch 0 gets its own copies of its control points (row 0, columns 1 and
// 3), both moved by the same homogeneous delta. At u = 1 BB_1 and BB_3 vanish, their first
// derivatives are -1/2 and 1/2 and their second derivatives 1 and 1: the join with patch 1 keeps
// its values and first partials (and d2/dudv, d2/dv2) and only d2/du2 jumps. Row 0 (BB_0(v))
// vanishes to second order at v = 1, so the join above is untouched.
TEST(BBContinuity, CheckSeesASecondDerivativeJump) {
    std::mt19937 rng(13);
    const auto p = wavyGrid(4, 5, rng);
    BBSpline s = buildOk(4, 5, p, randomWeights(p.size(), rng), EndCondition::Natural, EndCondition::Natural);
    PatchTable& t = s.table;
    for (uint32_t slot : {1u, 3u}) ownCopy(t, slot).x += 1e-3;
    Result<BBCheckReport> rep = checkBBSpline(t);
    ASSERT_TRUE(rep.ok());
    EXPECT_LE(rep->c0MaxJump, 1e-12);
    EXPECT_LE(rep->c1MaxJump, 1e-12);
    EXPECT_GT(rep->c2MaxJump, 1e-6);
}

TEST(BBContinuity, RandomRationalCurvesAreC2AndInterpolate) {
    std::mt19937 rng(5);
    double c2 = 0.0, minDen = 1e300;
    for (int trial = 0; trial < 10; ++trial)
        for (EndCondition e : kModes) {
            const size_t n = 4 + trial;
            const auto p = randomCurvePoints(n, rng);
            const auto w = randomWeights(n, rng, 0.4, 1.1);
            Result<BBSpline> s = buildBBSplineCurve(p, w, e);
            ASSERT_TRUE(s.ok()) << s.error().message;
            Result<BBCheckReport> rep = checkBBSpline(s->table);
            ASSERT_TRUE(rep.ok()) << rep.error().message;
            EXPECT_LE(rep->interpMaxError, 1e-14);
            EXPECT_LE(rep->c0MaxJump, 1e-14);
            EXPECT_LE(rep->c1MaxJump, 1e-12);
            EXPECT_LE(rep->c2MaxJump, 1e-12);
            EXPECT_EQ(rep->interpolatedPoints, e == EndCondition::Given ? n - 2 : n);
            EXPECT_EQ(rep->joins, e == EndCondition::Closed ? n : bbPatchCount(uint32_t(n), e) - 1);
            c2 = std::max(c2, rep->c2MaxJump);
            minDen = std::min(minDen, rep->minDenominator);
        }
    std::printf("[ figures  ] 30 random rational curves: c2 %.3g, min denominator %.4g\n", c2, minDen);
}

TEST(BBNaturalEnd, PhantomRuleReducesToReflectionForEqualWeights) {
    const glm::dvec3 q0(1, 2, 3), q1(2, 0, 3);
    EXPECT_EQ(bbNaturalPhantomPoint(q0, 2.0, q1, 2.0), 2.0 * q0 - q1);
    // c = w1 (3 w0 - w1) / (w0 (w0 + w1)) = 3 * 3 / (2 * 5) = 0.9 for w0 = 2, w1 = 3.
    const glm::dvec3 p = bbNaturalPhantomPoint(q0, 2.0, q1, 3.0);
    EXPECT_NEAR(glm::length(p - (q0 + 0.9 * (q0 - q1))), 0.0, 1e-15);
}

TEST(BBNaturalEnd, SecondDerivativeVanishesWithUnequalWeights) {
    const std::vector<glm::dvec3> p = {{0, 0, 0}, {1, 1, 0}, {2, 0.5, 1}, {3.5, 1, 0}, {4, 0, 0}};
    const std::vector<double> w = {0.5, 1.3, 0.8, 2.0, 0.9};
    Result<BBSpline> s = buildBBSplineCurve(p, w, EndCondition::Natural);
    ASSERT_TRUE(s.ok()) << s.error().message;
    const PatchSample a = evaluatePatch(s->table, {0, 0.0, 0.0}, 2);
    const PatchSample b = evaluatePatch(s->table, {3, 1.0, 0.0}, 2);
    EXPECT_LT(glm::length(a.duu), 1e-14);
    EXPECT_LT(glm::length(b.duu), 1e-14);
    EXPECT_GT(glm::length(a.du), 0.1); // a real end, not a degenerate one
    Result<BBCheckReport> rep = checkBBSpline(s->table);
    ASSERT_TRUE(rep.ok());
    EXPECT_LE(rep->naturalEndMaxSecondDerivative, 1e-14);

    // Plain reflection of the points (the equal-weight rule) is not natural here.
    PatchTable reflected = s->table;
    const glm::dvec3 phantom = 2.0 * p[0] - p[1];
    const uint32_t phantomIndex = reflected.controlIndices[0];
    ASSERT_GE(phantomIndex, p.size());
    reflected.controlPoints[phantomIndex] = glm::dvec4(w[0] * phantom, w[0]);
    EXPECT_GT(glm::length(evaluatePatch(reflected, {0, 0.0, 0.0}, 2).duu), 0.1);

    // w1 > 3 w0 at both ends: c < 0, the phantom lies on the same side as Q1.
    const std::vector<double> steep = {0.4, 1.3, 0.8, 2.0, 0.6};
    Result<BBSpline> t = buildBBSplineCurve(p, steep, EndCondition::Natural);
    ASSERT_TRUE(t.ok()) << t.error().message;
    EXPECT_LT(glm::length(evaluatePatch(t->table, {0, 0.0, 0.0}, 2).duu), 1e-13);
    EXPECT_LT(glm::length(evaluatePatch(t->table, {3, 1.0, 0.0}, 2).duu), 1e-13);
    const glm::dvec3 ph = bbNaturalPhantomPoint(p[0], 0.4, p[1], 1.3);
    EXPECT_GT(glm::dot(ph - p[0], p[1] - p[0]), 0.0);
}

TEST(BBNaturalEnd, SurfaceSecondDerivativesVanishAtEveryBoundaryGridPoint) {
    std::mt19937 rng(21);
    const auto p = wavyGrid(5, 6, rng);
    const auto w = randomWeights(p.size(), rng, 0.5, 1.4);
    const BBSpline nn = buildOk(5, 6, p, w, EndCondition::Natural, EndCondition::Natural);
    Result<BBCheckReport> rep = checkBBSpline(nn.table);
    ASSERT_TRUE(rep.ok());
    EXPECT_LE(rep->naturalEndMaxSecondDerivative, 1e-13);
    // Explicitly at one boundary node: grid point (row 0, column 3) is patch (0, 3) at (0, 0).
    EXPECT_LT(glm::length(evaluatePatch(nn.table, {3, 0.0, 0.0}, 2).dvv), 1e-13);
    // Column C-1 = 5 is patch (2, 4) at u = 1.
    EXPECT_LT(glm::length(evaluatePatch(nn.table, {2 * 5 + 4, 1.0, 0.0}, 2).duu), 1e-13);
    // Mixed: natural in v with given in u keeps the v rule on the outer columns too.
    const BBSpline gn = buildOk(5, 6, p, w, EndCondition::Given, EndCondition::Natural);
    rep = checkBBSpline(gn.table);
    ASSERT_TRUE(rep.ok());
    EXPECT_LE(rep->naturalEndMaxSecondDerivative, 1e-13);
}

TEST(BBNaturalEnd, CornerPhantomIsSymmetricUnderTransposition) {
    std::mt19937 rng(4);
    const uint32_t R = 4, C = 5;
    const auto p = wavyGrid(R, C, rng);
    const auto w = randomWeights(p.size(), rng);
    std::vector<glm::dvec3> pt(p.size());
    std::vector<double> wt(p.size());
    for (uint32_t r = 0; r < R; ++r)
        for (uint32_t c = 0; c < C; ++c) {
            pt[c * R + r] = p[r * C + c];
            wt[c * R + r] = w[r * C + c];
        }
    const BBSpline a = buildOk(R, C, p, w, EndCondition::Natural, EndCondition::Natural);
    const BBSpline b = buildOk(C, R, pt, wt, EndCondition::Natural, EndCondition::Natural);
    // Patch (r, c) of a at (u, v) is patch (c, r) of b at (v, u).
    for (uint32_t r = 0; r < R - 1; ++r)
        for (uint32_t c = 0; c < C - 1; ++c)
            for (double u : {0.1, 0.5, 0.9})
                for (double v : {0.2, 0.7}) {
                    const glm::dvec3 x = at(a.table, r * (C - 1) + c, u, v);
                    const glm::dvec3 y = at(b.table, c * (R - 1) + r, v, u);
                    EXPECT_LT(glm::length(x - y), 1e-13);
                }
}

TEST(BBPatchFile, CheckFromTheFileAloneMatchesInMemory) {
    std::mt19937 rng(9);
    const auto p = wavyGrid(6, 5, rng);
    const auto w = randomWeights(p.size(), rng);
    const BBSpline s = buildOk(6, 5, p, w, EndCondition::Closed, EndCondition::Natural);
    const std::string path = (std::filesystem::temp_directory_path() / "quintess_bb_roundtrip.qtp").string();
    ASSERT_TRUE(writePatchFile(s.table, path).ok());
    Result<PatchTable> back = readPatchFile(path);
    std::filesystem::remove(path);
    ASSERT_TRUE(back.ok()) << back.error().message;
    Result<BBCheckReport> a = checkBBSpline(s.table), b = checkBBSpline(*back);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a->c2MaxJump, b->c2MaxJump);
    EXPECT_EQ(a->interpMaxError, b->interpMaxError);
    EXPECT_EQ(a->minDenominator, b->minDenominator);
    EXPECT_EQ(a->joins, b->joins);
}

TEST(BBPatchFile, CheckRejectsATableThatDoesNotMatchItsSource) {
    std::mt19937 rng(10);
    const auto p = wavyGrid(4, 4, rng);
    BBSpline s = buildOk(4, 4, p, {}, EndCondition::Natural, EndCondition::Natural);
    PatchTable t = s.table;
    t.source.endU = EndCondition::Given; // 1 x 3 patches expected, 3 x 3 present
    Result<BBCheckReport> r = checkBBSpline(t);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("patch count 9 does not match"), std::string::npos) << r.error().message;
    t = s.table;
    t.source.points.pop_back();
    EXPECT_FALSE(checkBBSpline(t).ok());
    t = s.table;
    t.source.rows = 1; // too few rows for natural
    t.source.cols = 16;
    EXPECT_FALSE(checkBBSpline(t).ok());
}

// ---- bad input: errors as values with a message saying what and where ----

TEST(BBBadInput, TooFewPointsForTheMode) {
    std::mt19937 rng(1);
    auto p = randomCurvePoints(3, rng);
    Result<BBSpline> s = buildBBSplineCurve(p, {}, EndCondition::Given);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("too few"), std::string::npos) << s.error().message;
    EXPECT_TRUE(buildBBSplineCurve(p, {}, EndCondition::Closed).ok());
    p.resize(2);
    EXPECT_FALSE(buildBBSplineCurve(p, {}, EndCondition::Closed).ok());
    EXPECT_TRUE(buildBBSplineCurve(p, {}, EndCondition::Natural).ok());
    p.resize(1);
    EXPECT_FALSE(buildBBSplineCurve(p, {}, EndCondition::Natural).ok());
    EXPECT_FALSE(buildBBSplineCurve({}, {}, EndCondition::Natural).ok());

    const auto g = wavyGrid(3, 5, rng);
    Result<BBSpline> t = buildBBSplineSurface(3, 5, g, {}, EndCondition::Natural, EndCondition::Given);
    ASSERT_FALSE(t.ok());
    EXPECT_NE(t.error().message.find("rows"), std::string::npos) << t.error().message;
    EXPECT_TRUE(buildBBSplineSurface(3, 5, g, {}, EndCondition::Given, EndCondition::Closed).ok());
    EXPECT_FALSE(buildBBSplineSurface(0, 0, {}, {}, EndCondition::Natural, EndCondition::Natural).ok());
}

TEST(BBBadInput, NonFinitePointsAndBadWeights) {
    std::mt19937 rng(2);
    auto g = wavyGrid(4, 4, rng);
    std::vector<double> w(16, 1.0);
    g[6].y = std::numeric_limits<double>::quiet_NaN();
    Result<BBSpline> s = buildBBSplineSurface(4, 4, g, w, EndCondition::Natural, EndCondition::Natural);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("point 6 (row 1, column 2) is not finite"), std::string::npos)
        << s.error().message;
    g[6].y = 0.0;
    g[0].z = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(buildBBSplineSurface(4, 4, g, w, EndCondition::Natural, EndCondition::Natural).ok());
    g[0].z = 0.0;
    for (double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
        w[5] = bad;
        Result<BBSpline> b = buildBBSplineSurface(4, 4, g, w, EndCondition::Natural, EndCondition::Natural);
        ASSERT_FALSE(b.ok()) << bad;
        EXPECT_NE(b.error().message.find("weight of point 5"), std::string::npos) << b.error().message;
        EXPECT_NE(b.error().message.find("> 0"), std::string::npos) << b.error().message;
    }
}

TEST(BBBadInput, CountsThatDoNotMatch) {
    std::mt19937 rng(3);
    const auto g = wavyGrid(4, 5, rng);
    Result<BBSpline> s = buildBBSplineSurface(5, 5, g, {}, EndCondition::Natural, EndCondition::Natural);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("20 points given"), std::string::npos) << s.error().message;
    const std::vector<double> w(19, 1.0);
    s = buildBBSplineSurface(4, 5, g, w, EndCondition::Natural, EndCondition::Natural);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("19 weights for 20 points"), std::string::npos) << s.error().message;
}

} // namespace quintess::test
