// Polygon triangulation: the fan from the first corner, and ear clipping for concave polygons.
//
// Ear clipping (Meisters, "Polygons have ears", 1975; O(n^2) as in Eberly, "Triangulation by Ear
// Clipping") in the plane of the Newell normal (Sutherland et al., "A characterization of ten
// hidden-surface algorithms", 1974), which is robust for non-planar polygons. Corners at the same
// position as an ear's corner are not tested against it: keyhole polygons, whose outline runs
// twice along a bridge, then clip too.
#include "mesh_polygon.h"

#include <cmath>

namespace quintess::mesh {
namespace {

double cross2(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

// Whether p lies in the closed triangle (a, b, c), counter-clockwise.
bool inTriangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return cross2(b - a, p - a) >= 0 && cross2(c - b, p - b) >= 0 && cross2(a - c, p - c) >= 0;
}

void earClip(const std::vector<glm::dvec2>& q, std::vector<std::array<uint32_t, 3>>& triangles) {
    const size_t n = q.size();
    std::vector<uint32_t> prev(n), next(n);
    for (size_t i = 0; i < n; ++i) prev[i] = uint32_t((i + n - 1) % n), next[i] = uint32_t((i + 1) % n);
    const auto isEar = [&](uint32_t c) {
        const uint32_t a = prev[c], b = next[c];
        if (!(cross2(q[c] - q[a], q[b] - q[c]) > 0)) return false;
        for (uint32_t r = next[b]; r != a; r = next[r]) {
            if (q[r] == q[a] || q[r] == q[b] || q[r] == q[c]) continue;
            if (inTriangle(q[r], q[a], q[c], q[b])) return false;
        }
        return true;
    };
    uint32_t c = 0;
    for (size_t left = n; left > 3; --left) {
        // the first ear from c on; if rounding leaves none, the most convex corner
        uint32_t ear = c, best = c;
        double bestTurn = -HUGE_VAL;
        bool found = false;
        for (size_t k = 0; k < left && !found; ++k, ear = next[ear]) {
            if (isEar(ear)) {
                found = true;
                break;
            }
            const double turn = cross2(q[ear] - q[prev[ear]], q[next[ear]] - q[ear]);
            if (turn > bestTurn) bestTurn = turn, best = ear;
        }
        if (!found) ear = best;
        triangles.push_back({prev[ear], ear, next[ear]});
        next[prev[ear]] = next[ear];
        prev[next[ear]] = prev[ear];
        c = next[ear];
    }
    triangles.push_back({prev[c], c, next[c]});
}

} // namespace

bool triangulatePolygon(const std::vector<glm::dvec3>& positions, const uint32_t* corners, size_t n, bool clip,
                        std::vector<std::array<uint32_t, 3>>& triangles) {
    triangles.clear();
    const auto fan = [&] {
        for (uint32_t k = 1; k + 1 < n; ++k) triangles.push_back({0, k, k + 1});
        return false;
    };
    if (!clip || n <= 3 || n > kMaxEarClippedCorners) return fan();
    glm::dvec3 normal(0.0);
    for (size_t i = 0; i < n; ++i) normal += glm::cross(positions[corners[i]], positions[corners[(i + 1) % n]]);
    const double length = glm::length(normal);
    if (!(length > 0) || !std::isfinite(length)) return fan();
    normal /= length;
    bool folds = false;
    const glm::dvec3 p0 = positions[corners[0]];
    for (size_t k = 1; k + 1 < n && !folds; ++k) {
        const glm::dvec3 e1 = positions[corners[k]] - p0, e2 = positions[corners[k + 1]] - p0;
        folds = glm::dot(glm::cross(e1, e2), normal) < -1e-12 * glm::length(e1) * glm::length(e2);
    }
    if (!folds) return fan();
    const glm::dvec3 u = glm::normalize(std::abs(normal.x) < 0.9 ? glm::cross(normal, glm::dvec3(1, 0, 0))
                                                                 : glm::cross(normal, glm::dvec3(0, 1, 0)));
    const glm::dvec3 v = glm::cross(normal, u);
    std::vector<glm::dvec2> q(n);
    for (size_t i = 0; i < n; ++i) q[i] = {glm::dot(positions[corners[i]], u), glm::dot(positions[corners[i]], v)};
    earClip(q, triangles);
    return true;
}

} // namespace quintess::mesh
