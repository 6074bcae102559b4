// adaptiveLevelNeeded (vk_tessellation.h) and adaptivePatchLevelBounds (vk_internal.h): the
// control stage's adaptive edge level (quintess_tess.glsl qtEdgeLevel4 / qtEdgeLevel6), in double
// on the CPU, for choosing how far to split patches before drawing and for bounding what an
// adaptive tessellation produces before it starts.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "quintess/vk_tessellation.h"
#include "vk_internal.h"

namespace quintess {
namespace {

// The highest level split patches reach (QUINTESS_TESS_MAX_SPLIT segments of 63).
constexpr double kHighestLevel = double(QUINTESS_TESS_MAX_SPLIT) * (double(QUINTESS_TESS_MAX_LEVEL) - 1.0);

// Local control points of each patch edge's boundary polygon (PatchEdge order; quintess_levels.glsl).
std::vector<std::vector<uint32_t>> boundaryPolygons(PatchType type) {
    auto q = [](uint32_t j, uint32_t k) { return k * (13 - k) / 2 + j; };
    if (isTrianglePatch(type)) {
        std::vector<std::vector<uint32_t>> e(3);
        for (uint32_t m = 0; m <= 5; ++m) {
            e[0].push_back(q(m, 0));
            e[1].push_back(q(5 - m, m));
            e[2].push_back(q(0, 5 - m));
        }
        return e;
    }
    if (type == PatchType::BBSurface) return {{4, 5, 6, 7}, {2, 6, 10, 14}, {8, 9, 10, 11}, {1, 5, 9, 13}};
    return {{0, 1, 2, 3}};
}

struct Projection {
    glm::dmat4 viewProjection;
    glm::dvec2 viewport;

    // Clip coordinates of homogeneous point h.
    glm::dvec4 clip(const glm::dvec4& h) const { return viewProjection * glm::dvec4(glm::dvec3(h) / h.w, 1.0); }
    // Pixels per world unit at h's depth (0 behind the eye), as qtPixelsPerUnit.
    double pixelsPerUnit(const glm::dvec4& h) const {
        const double w = clip(h).w;
        const glm::dvec3 row1(viewProjection[0][1], viewProjection[1][1], viewProjection[2][1]);
        return w <= 1e-6 ? 0.0 : 0.5 * viewport.y * glm::length(row1) / w;
    }
};

// One patch edge's boundary polygon on screen: its length in pixels (the displacement allowance
// included), whether it reaches behind the eye, and whether it lies wholly outside one frustum
// plane.
struct EdgeOnScreen {
    double pixels = 0.0;
    bool behind = false;
    bool outside = false;
};

EdgeOnScreen edgeOnScreen(const PatchTable& table, uint32_t patch, const std::vector<uint32_t>& edge,
                          const Projection& proj, double displacementBound) {
    EdgeOnScreen e;
    glm::dvec2 previous{};
    uint32_t outside = 63; // clip planes every point lies outside of
    for (size_t m = 0; m < edge.size(); ++m) {
        const glm::dvec4 c = proj.clip(table.point(patch, edge[m]));
        outside &= (c.x < -c.w ? 1u : 0u) | (c.x > c.w ? 2u : 0u) | (c.y < -c.w ? 4u : 0u) | (c.y > c.w ? 8u : 0u) |
                   (c.z < 0.0 ? 16u : 0u) | (c.z > c.w ? 32u : 0u);
        e.behind = e.behind || c.w <= 1e-6;
        if (e.behind) continue;
        const glm::dvec2 screen = (glm::dvec2(c) / c.w * 0.5 + 0.5) * proj.viewport;
        if (m > 0) e.pixels += glm::distance(previous, screen);
        previous = screen;
    }
    e.outside = outside != 0;
    if (displacementBound > 0.0)
        e.pixels += displacementBound * (proj.pixelsPerUnit(table.point(patch, edge.front())) +
                                         proj.pixelsPerUnit(table.point(patch, edge.back())));
    return e;
}

} // namespace

float adaptiveLevelNeeded(const PatchTable& table, const TessellationParams& params) {
    if (params.adaptivePixels <= 0.0f) return params.uniformLevel;
    const Projection proj{glm::dmat4(params.viewProjection), glm::dvec2(params.viewport)};
    const std::vector<std::vector<uint32_t>> edges = boundaryPolygons(table.type);
    double highest = 1.0;
    for (uint32_t patch = 0; patch < table.patchCount(); ++patch)
        for (const std::vector<uint32_t>& edge : edges) {
            const EdgeOnScreen e = edgeOnScreen(table, patch, edge, proj, params.displacementBound);
            // Edges out of view, and edges reaching behind the eye (which the control stage draws
            // at the highest level whatever K is), do not choose K.
            if (e.behind || (e.outside && params.displacementBound <= 0.0f)) continue;
            highest = std::max(highest, e.pixels / double(params.adaptivePixels));
        }
    return float(std::min(highest, kHighestLevel));
}

namespace vk {

std::vector<float> adaptivePatchLevelBounds(const PatchTable& table, const TessellationParams& params) {
    const uint32_t k = tessellationSplit(params);
    const double top = k == 1 ? double(QUINTESS_TESS_MAX_LEVEL) : double(k) * (double(QUINTESS_TESS_MAX_LEVEL) - 1.0);
    std::vector<float> levels(table.patchCount(), float(params.uniformLevel));
    if (params.adaptivePixels <= 0.0f) return levels;
    const Projection proj{glm::dmat4(params.viewProjection), glm::dvec2(params.viewport)};
    const std::vector<std::vector<uint32_t>> edges = boundaryPolygons(table.type);
    for (uint32_t patch = 0; patch < table.patchCount(); ++patch) {
        double highest = 1.0;
        for (const std::vector<uint32_t>& edge : edges) {
            // Every edge counts here, out of view or not; behind the eye the stage's screen
            // length means nothing, so such an edge may get the highest level. A little slack
            // for the stage's float arithmetic.
            const EdgeOnScreen e = edgeOnScreen(table, patch, edge, proj, params.displacementBound);
            highest = std::max(highest, e.behind ? top : 1.0001 * e.pixels / double(params.adaptivePixels));
        }
        levels[patch] = float(std::min(highest, top));
    }
    return levels;
}

} // namespace vk

} // namespace quintess
