// Shared by the tests of the Vulkan compute construction (pose_test.cpp, cli_animate_test.cpp):
// the tolerances, the twisted xord motion and the sample points.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "quintess/evaluate.h"
#include "vk_test_util.h"

namespace quintess::test {

inline constexpr double kPointTolerance = 1e-5;   // of the bounding-box diagonal
inline constexpr double kNormalTolerance = 1e-4;  // rad

inline double diagonal(const std::vector<glm::dvec3>& points) {
    glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
    for (const glm::dvec3& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    return glm::length(hi - lo);
}

// The twisted xord shape of the animation tests: a rotation about the y axis by 0.9 z / 1.7 rad
// at full twist (s = 1).
inline std::vector<glm::dvec3> twisted(const std::vector<glm::dvec3>& rest, double s) {
    std::vector<glm::dvec3> out(rest.size());
    for (size_t i = 0; i < rest.size(); ++i) {
        const glm::dvec3 p = rest[i];
        const double a = s * 0.9 * p.z / 1.7;
        out[i] = {p.x * std::cos(a) + p.z * std::sin(a), p.y, -p.x * std::sin(a) + p.z * std::cos(a)};
    }
    return out;
}

// Interior sample points of every patch (the Gregory blend is a limit at the corners).
inline std::vector<PatchCoord> samples(uint32_t patches) {
    static constexpr double kUv[6][2] = {{1.0 / 3, 1.0 / 3}, {0.1, 0.1}, {0.8, 0.1}, {0.1, 0.8}, {0.45, 0.05}, {0.05, 0.5}};
    std::vector<PatchCoord> coords;
    for (uint32_t p = 0; p < patches; ++p)
        for (const auto& uv : kUv) coords.push_back({p, uv[0], uv[1]});
    return coords;
}

// A normal moves by about 10 delta / (|du| sin(du, dv)) when the control points move by delta
// (a quintic's partials are 5 differences of points). Where a patch is small against its
// distance from the origin, or its partials are nearly parallel (slivers, folded fans), float
// control points cannot resolve 1e-4 rad even when rounded exactly (delta one ulp of the
// coordinates; on cgal_cow the CPU's own table rounded to float misses 1e-4 rad): the tolerance
// there is that resolution.
inline double normalTolerance(const PatchSample& s) {
    const double ulp = std::ldexp(1.0, -23) * std::max({std::abs(s.position.x), std::abs(s.position.y), std::abs(s.position.z)});
    const double sine = glm::length(glm::cross(s.du, s.dv)) / (glm::length(s.du) * glm::length(s.dv));
    return std::max(kNormalTolerance, 10.0 * ulp / (std::min(glm::length(s.du), glm::length(s.dv)) * sine));
}

} // namespace quintess::test
