// Denominator positivity: the exact critical weight ratios of docs/PAPERS.md (curves 8.982,
// surfaces 4.5497) on their worst-case weight patterns, and the subdivision bounds against dense
// sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "eval/bernstein.h"
#include "quintess/bb_spline.h"

namespace quintess::test {

namespace {

// Worst case for surfaces: weights K^e with these exponents (rows along v, columns along u).
// Found by enumerating the integer patterns with neighbour exponents differing by at most one
// (the extreme rays of the cone of admissible weights); its denominator first touches zero at
// K = 4.54967 near (u, v) = (0.481, 0.481), as docs/PAPERS.md states.
constexpr int kWorstSurface[16] = {2, 3, 2, 1, //
                                   3, 2, 1, 2, //
                                   2, 1, 0, 1, //
                                   1, 2, 1, 0};

std::vector<double> worstSurfaceWeights(double K) {
    std::vector<double> w;
    for (int e : kWorstSurface) w.push_back(std::pow(K, e));
    return w;
}

Result<BBSpline> worstSurface(double K, const BBSplineOptions& options = {}) {
    std::vector<glm::dvec3> p;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) p.push_back({double(c), double(r), 0.1 * r * c});
    // given x given: exactly one patch whose 16 weights are the grid weights.
    return buildBBSplineSurface(4, 4, p, worstSurfaceWeights(K), EndCondition::Given, EndCondition::Given,
                                options);
}

double sampledMinimum(PatchType type, const double* w, int n) {
    double m = 1e300;
    for (int a = 0; a <= n; ++a)
        for (int b = 0; b <= (type == PatchType::BBCurve ? 0 : n); ++b) {
            const auto bu = eval::bbBasis(double(a) / n), bv = eval::bbBasis(double(b) / n);
            double d = 0.0;
            if (type == PatchType::BBCurve)
                for (int i = 0; i < 4; ++i) d += w[i] * bu.value[i];
            else
                for (int r = 0; r < 4; ++r)
                    for (int c = 0; c < 4; ++c) d += w[4 * r + c] * bv.value[r] * bu.value[c];
            m = std::min(m, d);
        }
    return m;
}

} // namespace

TEST(BBDenominator, SurfaceJustAboveTheCriticalRatioIsRejected) {
    Result<BBSpline> s = worstSurface(4.5510);
    ASSERT_FALSE(s.ok());
    const std::string& msg = s.error().message;
    EXPECT_NE(msg.find("patch 0"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not positive"), std::string::npos) << msg;
    EXPECT_NE(msg.find("[[20.7116, 94.2585, 20.7116, 4.551]"), std::string::npos) << msg;
    // The explicit option builds it anyway and reports the negative minimum.
    Result<BBSpline> allowed = worstSurface(4.5510, BBSplineOptions{}.setAllowNonPositiveDenominator(true));
    ASSERT_TRUE(allowed.ok());
    EXPECT_LT(allowed->minDenominator, 0.0);
    EXPECT_EQ(allowed->unprovenPatches, 1u);
}

TEST(BBDenominator, SurfaceAtTwoRootTwoAndJustBelowCriticalIsAccepted) {
    Result<BBSpline> s = worstSurface(2.0 * std::sqrt(2.0));
    ASSERT_TRUE(s.ok()) << s.error().message;
    EXPECT_GT(s->minDenominator, 0.1);
    EXPECT_EQ(s->unprovenPatches, 0u);
    // The per-patch proof accepts more than the paper's ratio bound: just below 4.5497 still builds.
    Result<BBSpline> close = worstSurface(4.5490);
    ASSERT_TRUE(close.ok()) << close.error().message;
    EXPECT_GT(close->minDenominator, 0.0);
    EXPECT_LT(close->minDenominator, 0.01);
    // The paper's "within 8 times" is false for surfaces.
    EXPECT_FALSE(worstSurface(8.0).ok());
}

TEST(BBDenominator, CriticalSurfaceRatioIs4_5497) {
    // Bisect the ratio at which the worst pattern's proven minimum changes sign.
    double lo = 4.0, hi = 5.0;
    for (int i = 0; i < 40; ++i) {
        const double K = 0.5 * (lo + hi);
        const auto w = worstSurfaceWeights(K);
        (bbDenominatorBounds(PatchType::BBSurface, w.data(), 1e-12).upper > 0.0 ? lo : hi) = K;
    }
    EXPECT_NEAR(lo, 4.5496692045, 1e-8);
}

TEST(BBDenominator, CurveCriticalRatioIs8_982) {
    auto curve = [](double K) {
        const std::vector<glm::dvec3> p = {{0, 0, 0}, {1, 0.5, 0}, {2, 0, 0}, {3, 1, 0}};
        const std::vector<double> w = {K * K, K, 1.0, K}; // docs/PAPERS.md's worst case
        return buildBBSplineCurve(p, w, EndCondition::Given);
    };
    Result<BBSpline> bad = curve(8.99);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("segment 0"), std::string::npos) << bad.error().message;
    EXPECT_NE(bad.error().message.find("[80.8201, 8.99, 1, 8.99]"), std::string::npos) << bad.error().message;
    Result<BBSpline> good = curve(8.97);
    ASSERT_TRUE(good.ok()) << good.error().message;
    EXPECT_GT(good->minDenominator, 0.0);
    EXPECT_TRUE(curve(8.0).ok()); // "within 8 times" holds for curves
    double lo = 8.0, hi = 9.5;
    for (int i = 0; i < 40; ++i) {
        const double K = 0.5 * (lo + hi);
        const double w[4] = {K * K, K, 1.0, K};
        (bbDenominatorBounds(PatchType::BBCurve, w, 1e-12).upper > 0.0 ? lo : hi) = K;
    }
    EXPECT_NEAR(lo, 8.9820214799, 1e-8);
}

TEST(BBDenominator, BoundsBracketTheSampledMinimum) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> d(0.05, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
        const PatchType type = trial % 2 ? PatchType::BBCurve : PatchType::BBSurface;
        double w[16];
        for (double& x : w) x = std::pow(d(rng), 2.0); // ratios up to 400: many negative patches
        const DenominatorBounds b = bbDenominatorBounds(type, w, 1e-9);
        const double sampled = sampledMinimum(type, w, 200);
        EXPECT_LE(b.lower, sampled + 1e-15);
        EXPECT_LE(b.lower, b.upper);
        EXPECT_LE(b.upper - b.lower, 1e-8);
        // The attained minimum is at least as low as any sample, up to the tolerance.
        EXPECT_LE(b.upper, sampled + 1e-8);
        double maxW = 0.0;
        for (int i = 0; i < (type == PatchType::BBCurve ? 4 : 16); ++i) maxW = std::max(maxW, w[i]);
        EXPECT_EQ(b.provenPositive, b.lower >= 1e-9 * maxW);
    }
}

// A tolerance that lets every box stop at once still proves positivity: a box is done only when
// it also proves the bound safe (or the minimum is already refuted). Weights 8, 1, 1, 8 (ratio 8,
// below the curves' critical 8.98) give a positive denominator whose Bernstein coefficients on
// the whole segment are not all positive.
TEST(BBDenominator, ALooseToleranceStillProves) {
    const double w[4] = {8.0, 1.0, 1.0, 8.0};
    const DenominatorBounds b = bbDenominatorBounds(PatchType::BBCurve, w, 10.0);
    EXPECT_TRUE(b.provenPositive);
    EXPECT_GT(b.lower, 0.0);
    EXPECT_LE(b.lower, b.upper);
}

TEST(BBDenominator, EqualWeightsGiveTheWeight) {
    double w[16];
    for (double& x : w) x = 2.5;
    const DenominatorBounds b = bbDenominatorBounds(PatchType::BBSurface, w);
    EXPECT_NEAR(b.lower, 2.5, 1e-14);
    EXPECT_NEAR(b.upper, 2.5, 1e-14);
    EXPECT_TRUE(b.provenPositive);
}

} // namespace quintess::test
