// Internal: basis functions shared by the CPU evaluator and the builders.
#pragma once

#include <array>

namespace quintess::eval {

/// Fang & Zhu's BB spline basis (their section 1): BB(t) = M * [1, t, ..., t^5]^T.
/// Row i is BB_i. Verified (docs/PAPERS.md): BB(0) = (0,1,0,0), BB(1) = (0,0,1,0),
/// BB'(0) = (-1/2, 0, 1/2, 0) (the paper's body prints +1/2: a typo), BB''(0) = (1,-2,1,0).
inline constexpr double kBBMatrix[4][6] = {
    {0.0, -0.5, 0.5, 1.5, -2.5, 1.0},
    {1.0, 0.0, -1.0, -4.5, 7.5, -3.0},
    {0.0, 0.5, 0.5, 4.5, -7.5, 3.0},
    {0.0, 0.0, 0.0, -1.5, 2.5, -1.0},
};

/// BB_i(t) and its first and second derivatives.
struct BBBasis {
    std::array<double, 4> value, d1, d2;
};

inline BBBasis bbBasis(double t) {
    BBBasis b{};
    for (int i = 0; i < 4; ++i) {
        const double* m = kBBMatrix[i];
        // Horner on the polynomial and its derivatives.
        double p = m[5], d = 5.0 * m[5], dd = 20.0 * m[5];
        for (int k = 4; k >= 0; --k) p = p * t + m[k];
        for (int k = 4; k >= 1; --k) d = d * t + k * m[k];
        for (int k = 4; k >= 2; --k) dd = dd * t + k * (k - 1) * m[k];
        b.value[i] = p;
        b.d1[i] = d;
        b.d2[i] = dd;
    }
    return b;
}

/// Triangular Bernstein polynomials of degree n <= 5 at barycentric (w, u, v):
/// out[idx(j,k)] = n!/(i! j! k!) w^i u^j v^k with i = n-j-k, idx(j,k) = k*(2n+3-k)/2 + j.
inline void triangleBernstein(int n, double w, double u, double v, double* out) {
    static constexpr double kFactorial[6] = {1, 1, 2, 6, 24, 120};
    double pw[6], pu[6], pv[6];
    pw[0] = pu[0] = pv[0] = 1.0;
    for (int k = 1; k <= n; ++k) {
        pw[k] = pw[k - 1] * w;
        pu[k] = pu[k - 1] * u;
        pv[k] = pv[k - 1] * v;
    }
    int idx = 0;
    for (int k = 0; k <= n; ++k)
        for (int j = 0; j + k <= n; ++j) {
            int i = n - j - k;
            out[idx++] = kFactorial[n] / (kFactorial[i] * kFactorial[j] * kFactorial[k]) * pw[i] *
                         pu[j] * pv[k];
        }
}

constexpr int triangleIndex(int n, int j, int k) { return k * (2 * n + 3 - k) / 2 + j; }

} // namespace quintess::eval
