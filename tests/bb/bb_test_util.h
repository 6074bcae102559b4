// Test helpers for the BB spline tests: random rational grids and curves.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include <glm/glm.hpp>

namespace quintess::test {

/// A wavy height field on a rows x cols grid with jitter, so no two patches look alike.
inline std::vector<glm::dvec3> wavyGrid(uint32_t rows, uint32_t cols, std::mt19937& rng) {
    std::uniform_real_distribution<double> jitter(-0.2, 0.2);
    std::vector<glm::dvec3> p;
    for (uint32_t r = 0; r < rows; ++r)
        for (uint32_t c = 0; c < cols; ++c)
            p.push_back({c + jitter(rng), r + jitter(rng), std::sin(0.9 * c) * std::cos(0.7 * r) + jitter(rng)});
    return p;
}

/// Weights in [lo, hi]: with hi / lo < 2 sqrt(2) every neighbour ratio is safe.
inline std::vector<double> randomWeights(size_t n, std::mt19937& rng, double lo = 0.6, double hi = 1.6) {
    std::uniform_real_distribution<double> d(lo, hi);
    std::vector<double> w(n);
    for (double& x : w) x = d(rng);
    return w;
}

inline std::vector<glm::dvec3> randomCurvePoints(size_t n, std::mt19937& rng) {
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    std::vector<glm::dvec3> p;
    for (size_t i = 0; i < n; ++i) p.push_back({double(i) + 0.3 * d(rng), d(rng), 0.5 * d(rng)});
    return p;
}

} // namespace quintess::test
