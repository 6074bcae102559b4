// Denominator positivity of rational BB spline patches, proven per patch.
//
// Paper: Fang & Zhu, "C2 rational interpolating spline curves and surfaces", section 4, argues
// that max(w_i/w_j, w_j/w_i) < K between neighbours keeps the denominator S = sum w_i BB_i
// positive, with K = 2*sqrt(2) and, in the text, "within 8 times". Deviation: the exact critical
// ratios are 8.982 for curves and 4.5497 for surfaces (docs/PAPERS.md; so "8 times" is false for
// surfaces), and the ratio rule is only sufficient. So instead of a ratio test we bound the
// denominator of each patch directly: it is a polynomial of degree 5 in u (and in v); in
// Bernstein form over a box its values lie between the smallest coefficient and the smallest
// corner value (corner coefficients are values), and halving a box by de Casteljau tightens both.
// Branch and bound over boxes gives a certified lower bound and an attained value of the minimum.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "bb_basis.h"
#include "quintess/bb_spline.h"

namespace quintess {
namespace {

// A denominator below this fraction of the patch's largest weight is a numerical pole: its
// quotient amplifies round-off by more than 1e9.
constexpr double kSafeRelative = 1e-9;
constexpr int kMaxDepth = 40;
constexpr size_t kMaxBoxes = 200000;

// Coefficients c[j][k]: j indexes v (NV = 1 for curves), k indexes u; degree 5 in u.
template <int NV>
struct Box {
    std::array<double, NV * 6> c;
    double u0, v0, size;
    int depth;
};

// De Casteljau split at 1/2 of the 6 coefficients at stride `s` into left and right halves.
inline void split6(const double* in, size_t s, double* left, double* right) {
    double a[6];
    for (int i = 0; i < 6; ++i) a[i] = in[i * s];
    for (int r = 0; r < 6; ++r) {
        left[r * s] = a[0];
        right[(5 - r) * s] = a[5 - r];
        for (int i = 0; i < 5 - r; ++i) a[i] = 0.5 * (a[i] + a[i + 1]);
    }
}

template <int NV>
DenominatorBounds minimise(const std::array<double, NV * 6>& root, double maxWeight, double tolerance,
                           double cutoff) {
    const double tolAbs = std::max(tolerance, 0.0) * maxWeight;
    const double safeAbs = kSafeRelative * maxWeight;
    DenominatorBounds out;
    out.upper = std::numeric_limits<double>::infinity();
    double lower = std::numeric_limits<double>::infinity();
    auto attain = [&](double value, double u, double v) {
        if (value < out.upper) { out.upper = value; out.u = u; out.v = v; }
    };
    // Reused across calls: the builder calls this once per patch.
    thread_local std::vector<Box<NV>> stack;
    stack.clear();
    stack.push_back({root, 0.0, 0.0, 1.0, 0});
    size_t processed = 0;
    while (!stack.empty()) {
        Box<NV> b = stack.back();
        stack.pop_back();
        const double lo = *std::min_element(b.c.begin(), b.c.end());
        const double s = b.size;
        attain(b.c[0], b.u0, b.v0);
        attain(b.c[5], b.u0 + s, b.v0);
        if constexpr (NV == 6) {
            attain(b.c[30], b.u0, b.v0 + s);
            attain(b.c[35], b.u0 + s, b.v0 + s);
        }
        // Done with this box when it cannot improve the minimum by more than the tolerance (or
        // below the caller's cutoff) and it either proves safety or safety is already refuted.
        const bool settled = (lo >= out.upper - tolAbs || lo >= cutoff) && (lo >= safeAbs || out.upper < safeAbs);
        if (settled || b.depth >= kMaxDepth || ++processed > kMaxBoxes) {
            lower = std::min(lower, lo);
            continue;
        }
        // Halve in u, then (surfaces) in v: 2 or 4 children.
        Box<NV> uh[2];
        for (int h = 0; h < 2; ++h) uh[h] = {{}, b.u0 + h * 0.5 * s, b.v0, 0.5 * s, b.depth + 1};
        for (int j = 0; j < NV; ++j) split6(&b.c[j * 6], 1, &uh[0].c[j * 6], &uh[1].c[j * 6]);
        if constexpr (NV == 1) {
            stack.push_back(uh[0]);
            stack.push_back(uh[1]);
        } else {
            for (int h = 0; h < 2; ++h) {
                Box<NV> vh[2];
                for (int g = 0; g < 2; ++g) vh[g] = {{}, uh[h].u0, b.v0 + g * 0.5 * s, 0.5 * s, b.depth + 1};
                for (int k = 0; k < 6; ++k) split6(&uh[h].c[k], 6, &vh[0].c[k], &vh[1].c[k]);
                stack.push_back(vh[0]);
                stack.push_back(vh[1]);
            }
        }
    }
    out.lower = std::min(lower, out.upper);
    out.provenPositive = out.lower >= safeAbs && out.lower > 0.0;
    return out;
}

} // namespace

DenominatorBounds bbDenominatorBounds(PatchType type, const double* w, double tolerance, double cutoff) {
    using bb::kBBBernstein;
    assert(type == PatchType::BBSurface || type == PatchType::BBCurve);
    if (type == PatchType::BBCurve) {
        std::array<double, 6> c{};
        double maxW = 0.0;
        for (int i = 0; i < 4; ++i) {
            maxW = std::max(maxW, std::abs(w[i]));
            for (int k = 0; k < 6; ++k) c[k] += w[i] * kBBBernstein[i][k];
        }
        return minimise<1>(c, maxW, tolerance, cutoff);
    }
    // Separable: first along u (columns) for each row, then along v (rows).
    double rowsU[4][6] = {};
    double maxW = 0.0;
    for (int r = 0; r < 4; ++r)
        for (int col = 0; col < 4; ++col) {
            const double x = w[4 * r + col];
            maxW = std::max(maxW, std::abs(x));
            for (int k = 0; k < 6; ++k) rowsU[r][k] += x * kBBBernstein[col][k];
        }
    std::array<double, 36> c{};
    for (int j = 0; j < 6; ++j)
        for (int r = 0; r < 4; ++r)
            for (int k = 0; k < 6; ++k) c[j * 6 + k] += kBBBernstein[r][j] * rowsU[r][k];
    return minimise<6>(c, maxW, tolerance, cutoff);
}

} // namespace quintess
