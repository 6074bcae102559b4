// Internal: Fang & Zhu's BB spline basis (docs/PAPERS.md; the paper's section 1) in the
// Bernstein basis of degree 5, for the denominator positivity proof (bb_denominator.cpp).
//
// BB_i(t) = sum_k M[i][k] t^k (eval/bernstein.h: kBBMatrix). The power-to-Bernstein change of
// basis is b_j = sum_{k<=j} C(j,k) / C(5,k) a_k, so BB_i(t) = sum_j kBBBernstein[i][j] B^5_j(t).
#pragma once

#include <array>

#include "eval/bernstein.h"

namespace quintess::bb {

constexpr double binomial(int n, int k) {
    double r = 1.0;
    for (int i = 1; i <= k; ++i) r = r * double(n - k + i) / double(i);
    return r;
}

constexpr std::array<std::array<double, 6>, 4> bbBernsteinMatrix() {
    std::array<std::array<double, 6>, 4> b{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 6; ++j) {
            double s = 0.0;
            for (int k = 0; k <= j; ++k) s += binomial(j, k) / binomial(5, k) * eval::kBBMatrix[i][k];
            b[i][j] = s;
        }
    return b;
}

/// Row i: the degree-5 Bernstein coefficients of BB_i.
inline constexpr std::array<std::array<double, 6>, 4> kBBBernstein = bbBernsteinMatrix();

} // namespace quintess::bb
