// The BB basis (Fang & Zhu, section 1) against the properties docs/PAPERS.md derives from its
// matrix: end values and derivatives, partition of unity, symmetry, closed forms, the sums used
// by the paper's positivity argument, and the Bernstein form used by the positivity proof.
#include <gtest/gtest.h>

#include <cmath>

#include "bb/bb_basis.h"
#include "eval/bernstein.h"

namespace quintess::test {

using quintess::eval::bbBasis;
using quintess::bb::kBBBernstein;

TEST(BBBasis, EndValuesAndDerivatives) {
    const auto b0 = bbBasis(0.0), b1 = bbBasis(1.0);
    const double v0[4] = {0, 1, 0, 0}, v1[4] = {0, 0, 1, 0};
    const double d0[4] = {-0.5, 0, 0.5, 0}, d1[4] = {0, -0.5, 0, 0.5};
    const double dd0[4] = {1, -2, 1, 0}, dd1[4] = {0, 1, -2, 1};
    for (int i = 0; i < 4; ++i) {
        EXPECT_DOUBLE_EQ(b0.value[i], v0[i]) << i;
        EXPECT_DOUBLE_EQ(b1.value[i], v1[i]) << i;
        EXPECT_NEAR(b0.d1[i], d0[i], 1e-15) << i; // the abstract's sign; the body's +0.5 is a typo
        EXPECT_NEAR(b1.d1[i], d1[i], 1e-14) << i;
        EXPECT_NEAR(b0.d2[i], dd0[i], 1e-15) << i;
        EXPECT_NEAR(b1.d2[i], dd1[i], 1e-13) << i;
    }
}

TEST(BBBasis, PartitionOfUnitySymmetryAndClosedForms) {
    for (int k = 0; k <= 200; ++k) {
        const double t = k / 200.0;
        const auto b = bbBasis(t), m = bbBasis(1.0 - t);
        EXPECT_NEAR(b.value[0] + b.value[1] + b.value[2] + b.value[3], 1.0, 1e-15);
        EXPECT_NEAR(b.d1[0] + b.d1[1] + b.d1[2] + b.d1[3], 0.0, 1e-13);
        EXPECT_NEAR(b.d2[0] + b.d2[1] + b.d2[2] + b.d2[3], 0.0, 1e-12);
        for (int i = 0; i < 4; ++i) EXPECT_NEAR(b.value[i], m.value[3 - i], 1e-15);
        const double s = 1.0 - t;
        EXPECT_NEAR(b.value[0], -0.5 * t * s * s * s * (1 + 2 * t), 1e-15);
        EXPECT_NEAR(b.value[3], -0.5 * t * t * t * s * (3 - 2 * t), 1e-15);
        EXPECT_NEAR(b.value[0] + b.value[3], -0.5 * t * s, 1e-15);
        EXPECT_LE(b.value[0], 1e-16);
        EXPECT_LE(b.value[3], 1e-16);
        const double inner = b.value[1] + b.value[2];
        EXPECT_GE(inner, 1.0 - 1e-15);
        EXPECT_LE(inner, 9.0 / 8.0 + 1e-15);
        if (k > 0 && k < 200) {
            EXPECT_GE(inner / std::abs(b.value[0] + b.value[3]), 9.0 - 1e-12);
        }
    }
    const auto h = bbBasis(0.5);
    EXPECT_NEAR((h.value[1] + h.value[2]) / std::abs(h.value[0] + h.value[3]), 9.0, 1e-12);
}

TEST(BBBasis, BernsteinFormEqualsPowerForm) {
    for (int k = 0; k <= 50; ++k) {
        const double t = k / 50.0;
        const auto b = bbBasis(t);
        for (int i = 0; i < 4; ++i) {
            double s = 0.0;
            for (int j = 0; j < 6; ++j)
                s += kBBBernstein[i][j] * quintess::bb::binomial(5, j) * std::pow(t, j) * std::pow(1 - t, 5 - j);
            EXPECT_NEAR(s, b.value[i], 1e-15) << "BB" << i << " at t = " << t;
        }
    }
    // Ends of the Bernstein polygon are the end values: BB1(0) = 1, BB2(1) = 1.
    EXPECT_DOUBLE_EQ(kBBBernstein[1][0], 1.0);
    EXPECT_DOUBLE_EQ(kBBBernstein[2][5], 1.0);
}

TEST(BBBasis, NotC3AtTheJoin) {
    // The basis is C2 across joins (BB''(1) of one segment = BB''(0) of the next, shifted), but
    // the third derivatives differ: BB'''(1) shifted != BB'''(0). Third derivative from the matrix.
    auto d3 = [](int i, double t) {
        const double* m = quintess::eval::kBBMatrix[i];
        return 6 * m[3] + 24 * m[4] * t + 60 * m[5] * t * t;
    };
    // Segment s uses points s..s+3; point s+1 is BB_0 of segment s+1 and BB_1 of segment s.
    const auto end = bbBasis(1.0), start = bbBasis(0.0);
    EXPECT_EQ(end.value[0], 0.0);
    EXPECT_NEAR(end.d1[0], 0.0, 1e-15);
    EXPECT_NEAR(end.d2[0], 0.0, 1e-13);
    EXPECT_NEAR(start.d2[3], 0.0, 1e-15);
    double jump = 0.0;
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(end.value[i + 1], start.value[i], 1e-15);
        EXPECT_NEAR(end.d1[i + 1], start.d1[i], 1e-14);
        EXPECT_NEAR(end.d2[i + 1], start.d2[i], 1e-13);
        jump = std::max(jump, std::abs(d3(i + 1, 1.0) - d3(i, 0.0)));
    }
    EXPECT_GT(jump, 1.0);
}

} // namespace quintess::test
