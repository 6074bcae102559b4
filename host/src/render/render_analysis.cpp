// CPU-side data of the renderer, all from the double-precision reference evaluator
// (evaluate.h): normal jumps along edges (g1-error mode), curvature ranges, the control net.
#include <algorithm>
#include <cmath>
#include <utility>

#include "eval/gregory_blend.h"
#include "quintess/evaluate.h"
#include "quintess_shared.h"
#include "render_shared.glsl"
#include "render_internal.h"

namespace quintess::render {
namespace {

// (u, v) of edge parameter t on edge e of a triangle patch, t from corner e to corner (e+1)%3.
glm::dvec2 edgePoint(uint32_t e, double t) {
    if (e == 0) return {t, 0.0};
    if (e == 1) return {1.0 - t, t};
    return {0.0, 1.0 - t};
}

double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// The shader's curvature formulas in double (render_surface.frag).
double curvature(const PatchSample& s, bool gaussian) {
    const double E = glm::dot(s.du, s.du), F = glm::dot(s.du, s.dv), G = glm::dot(s.dv, s.dv);
    const double L = glm::dot(s.duu, s.normal), M = glm::dot(s.duv, s.normal), N = glm::dot(s.dvv, s.normal);
    const double det = E * G - F * F;
    if (!(det > 1e-300)) return std::nan("");
    return gaussian ? (L * N - M * M) / det : -(E * N - 2.0 * F * M + G * L) / (2.0 * det);
}

} // namespace

std::vector<float> computeEdgeJumps(const PatchTable& table) {
    constexpr uint32_t S = QUINTESS_RENDER_EDGE_SAMPLES;
    if (!isTrianglePatch(table.type)) return {-1.0f};
    std::vector<float> jumps(size_t(table.patchCount()) * 3 * S, -1.0f);
    if (table.edges.size() != size_t(table.patchCount()) * 3) return jumps;
    for (uint32_t p = 0; p < table.patchCount(); ++p)
        for (uint32_t e = 0; e < 3; ++e) {
            const PatchEdge& edge = table.edges[3 * p + e];
            if (edge.neighbourPatch == UINT32_MAX || (edge.flags & (kEdgeBoundary | kEdgeCrease))) continue;
            for (uint32_t i = 0; i < S; ++i) {
                const double t = double(i) / double(S - 1);
                const glm::dvec2 a = edgePoint(e, t), b = edgePoint(edge.neighbourEdge, 1.0 - t);
                const PatchSample sa = evaluatePatch(table, {p, a.x, a.y}, 1);
                const PatchSample sb = evaluatePatch(table, {edge.neighbourPatch, b.x, b.y}, 1);
                jumps[(size_t(p) * 3 + e) * S + i] = float(angleBetween(sa.normal, sb.normal));
            }
        }
    return jumps;
}

std::vector<glm::vec4> controlNetLines(const PatchTable& table) {
    std::vector<glm::vec4> lines;
    auto add = [&](uint32_t patch, uint32_t a, uint32_t b) {
        lines.push_back(glm::vec4(table.point(patch, a)));
        lines.push_back(glm::vec4(table.point(patch, b)));
    };
    // The triangular net of 21 points (homogeneous, quintic order).
    auto addTriangleNet = [&](const glm::dvec4* b) {
        for (uint32_t k = 0; k <= 4; ++k)
            for (uint32_t j = 0; j + k <= 4; ++j) {
                const uint32_t i0 = quinticIndex(j, k), iu = quinticIndex(j + 1, k), iv = quinticIndex(j, k + 1);
                for (auto [a, c] : {std::pair{i0, iu}, std::pair{i0, iv}, std::pair{iu, iv}}) {
                    lines.push_back(glm::vec4(b[a]));
                    lines.push_back(glm::vec4(b[c]));
                }
            }
    };
    for (uint32_t p = 0; p < table.patchCount(); ++p) {
        if (table.type == PatchType::QuinticTriangle) {
            glm::dvec4 points[21];
            for (uint32_t i = 0; i < 21; ++i) points[i] = table.point(p, i);
            addTriangleNet(points);
        } else if (table.type == PatchType::GregoryTriangle) {
            // The net of the quintic with mean twists (the surface's polynomial part), and each
            // corner's two twist copies joined through their mean: all 24 points are line ends.
            glm::dvec4 points[24], quintic[21], delta[3];
            for (uint32_t i = 0; i < 24; ++i) points[i] = table.point(p, i);
            eval::splitGregory(points, quintic, delta);
            addTriangleNet(quintic);
            for (uint32_t c = 0; c < 3; ++c) add(p, eval::kGregoryTwistSlot[c], 21 + c);
        } else if (table.type == PatchType::BBSurface) {
            for (uint32_t r = 0; r < 4; ++r)
                for (uint32_t c = 0; c < 3; ++c) {
                    add(p, 4 * r + c, 4 * r + c + 1);
                    add(p, 4 * c + r, 4 * (c + 1) + r);
                }
        } else {
            for (uint32_t i = 0; i < 3; ++i) add(p, i, i + 1);
        }
    }
    return lines;
}

void curvaturePercentiles(const PatchTable& table, bool gaussian, double* lo, double* hi) {
    std::vector<double> values;
    if (table.type != PatchType::BBCurve) {
        const uint32_t n = 6;
        for (uint32_t p = 0; p < table.patchCount(); ++p)
            for (uint32_t i = 0; i <= n; ++i)
                for (uint32_t j = 0; j <= n; ++j) {
                    if (isTrianglePatch(table.type) && i + j > n) continue;
                    const double c = curvature(evaluatePatch(table, {p, double(i) / n, double(j) / n}, 2), gaussian);
                    if (std::isfinite(c)) values.push_back(c);
                }
    }
    if (values.empty()) {
        *lo = -1.0;
        *hi = 1.0;
        return;
    }
    auto at = [&](double q) {
        const size_t k = std::min(values.size() - 1, size_t(q * double(values.size() - 1) + 0.5));
        std::nth_element(values.begin(), values.begin() + ptrdiff_t(k), values.end());
        return values[k];
    };
    double a = at(0.02), b = at(0.98);
    // A (nearly) constant field: widen to +-1% of its magnitude so the map stays defined.
    const double scale = std::max(std::abs(a), std::abs(b));
    const double minWidth = std::max(0.02 * scale, 1e-12);
    if (b - a < minWidth) {
        const double mid = 0.5 * (a + b);
        a = mid - 0.5 * minWidth;
        b = mid + 0.5 * minWidth;
    }
    *lo = a;
    *hi = b;
}

} // namespace quintess::render
