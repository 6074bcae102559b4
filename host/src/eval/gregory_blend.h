// Internal: the split-twist quintic Gregory triangle as a quintic plus three blend terms, for the
// CPU evaluators (the GLSL evaluator, shaders/quintess_eval.glsl, has the same formulas).
//
// Corner c's twist is the blend (l1 T_out + l2 T_in) / (l1 + l2) of its two copies, where
// (l0, l1, l2) are the barycentric coordinates (w, u, v) rotated to start at c (l1 vanishes on
// the edge arriving at c, l2 on the edge leaving it). Writing the blend as the mean of the copies
// plus (T_out - T_in) (l1 - l2) / (2 (l1 + l2)), the patch is the quintic Q with mean twists plus
//   sum_c g_c(u, v) (T_out - T_in),  g_c = 10 l0^3 l1 l2 (l1 - l2) / (l1 + l2)
// (20 l0^3 l1 l2 is the twist's Bernstein polynomial). g_c is homogeneous of degree 2 in (l1, l2)
// near corner c, so it and its first derivatives vanish there; its second derivatives have no
// limit at the corner and are taken as 0 there (the mean twist).
#pragma once

#include <glm/glm.hpp>

#include "quintess/patch_table.h"

namespace quintess::eval {

/// The twist slots of corners 0, 1, 2 in the 21-point order: b_311, b_131, b_113.
constexpr uint32_t kGregoryTwistSlot[3] = {quinticIndex(1, 1), quinticIndex(3, 1), quinticIndex(1, 3)};

/// g_c and its partial derivatives in (u, v).
struct TwistBlend {
    double g = 0, gu = 0, gv = 0, guu = 0, guv = 0, gvv = 0;
};

/// Below this l1 + l2 the blend is taken at its corner limit (g and its derivatives 0): the
/// terms dropped are of order (l1 + l2)^2 |T_out - T_in|.
constexpr double kGregoryCornerEps = 1e-150;

inline TwistBlend twistBlend(int c, double u, double v) {
    const double l[3] = {1.0 - u - v, u, v};
    const double x = l[c], y = l[(c + 1) % 3], z = l[(c + 2) % 3];
    const double d = y + z;
    TwistBlend b;
    if (!(d > kGregoryCornerEps)) return b;
    // H(y, z) = y z (y - z) / d and its partials, from N = y^2 z - y z^2 with dd/dy = dd/dz = 1
    const double n = y * y * z - y * z * z;
    const double ny = 2.0 * y * z - z * z, nz = y * y - 2.0 * y * z;
    const double id = 1.0 / d, id2 = id * id, id3 = id2 * id;
    const double h = n * id, hy = (ny * d - n) * id2, hz = (nz * d - n) * id2;
    const double hyy = 2.0 * z * id - 2.0 * ny * id2 + 2.0 * n * id3;
    const double hyz = (2.0 * y - 2.0 * z) * id - (ny + nz) * id2 + 2.0 * n * id3;
    const double hzz = -2.0 * y * id - 2.0 * nz * id2 + 2.0 * n * id3;
    // G = 10 x^3 H; partials in (x, y, z)
    const double x2 = x * x, x3 = x2 * x;
    const double g[3] = {30.0 * x2 * h, 10.0 * x3 * hy, 10.0 * x3 * hz};
    const double gg[3][3] = {{60.0 * x * h, 30.0 * x2 * hy, 30.0 * x2 * hz},
                             {30.0 * x2 * hy, 10.0 * x3 * hyy, 10.0 * x3 * hyz},
                             {30.0 * x2 * hz, 10.0 * x3 * hyz, 10.0 * x3 * hzz}};
    // d/du = d/dl1 - d/dl0 and d/dv = d/dl2 - d/dl0, with l_k = (x, y, z)[(k - c) mod 3]
    double du[3], dv[3];  // in (x, y, z) order
    const double lu[3] = {-1.0, 1.0, 0.0}, lv[3] = {-1.0, 0.0, 1.0};
    for (int k = 0; k < 3; ++k) du[(k - c + 3) % 3] = lu[k], dv[(k - c + 3) % 3] = lv[k];
    b.g = 10.0 * x3 * h;
    for (int i = 0; i < 3; ++i) {
        b.gu += du[i] * g[i];
        b.gv += dv[i] * g[i];
        for (int j = 0; j < 3; ++j) {
            b.guu += du[i] * du[j] * gg[i][j];
            b.guv += du[i] * dv[j] * gg[i][j];
            b.gvv += dv[i] * dv[j] * gg[i][j];
        }
    }
    return b;
}

/// Splits a Gregory patch's 24 points into the quintic with mean twists (21 points) and the
/// three twist differences T_out - T_in (homogeneous; w is 0 for the differences).
inline void splitGregory(const glm::dvec4* points, glm::dvec4 quintic[21], glm::dvec4 delta[3]) {
    for (int i = 0; i < 21; ++i) quintic[i] = points[i];
    for (int c = 0; c < 3; ++c) {
        const uint32_t s = kGregoryTwistSlot[c];
        quintic[s] = 0.5 * (points[s] + points[21 + c]);
        delta[c] = points[s] - points[21 + c];
    }
}

} // namespace quintess::eval
