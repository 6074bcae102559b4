// The local G1 construction of one pose: five data-parallel passes over the plan's arrays.
//
// 1. sectors    the normal of every sector (estimated or given), its planned tilt, and a frame
//               for frozen tangent directions;
// 2. vertices   (Fitted rule only) each vertex's umbilic weight and noise floor;
// 3. edge ends  the tangent vector of every boundary curve end: the chord projected onto the
//               tangent plane (creases: the intersection of the two planes; spread fans: the
//               planned direction in the sector frame), with the Arc or Fitted length;
// 4. edges      the boundary curves: cubic Hermite curves elevated to degree 5 (shared by both
//               patches of an edge);
// 5. half-edges the row next to each patch edge, from the split-twist Gregory construction
//               (g1_local_row.h): G1 by construction, whatever the data.
// Nothing here allocates; every pass writes only its own outputs, so ranges may run in parallel.
#include <algorithm>
#include <cmath>

#include "g1_local.h"
#include "g1_local_row.h"
#include "quintess_shared.h"

namespace quintess::g1 {

namespace {

struct Corner {
    glm::dvec3 p, next, prev;  ///< the corner's vertex and the other two, in triangle order
    glm::dvec3 cross;          ///< the face's cross product in its vertex order (cornerAt only)
};

// Inlined: these run for every corner of every pass, and most callers use only part of them.
[[gnu::always_inline]] inline Corner cornerPoints(const LocalPlan& plan, const glm::dvec3* positions, uint32_t h) {
    const uint32_t* tri = &plan.triangles[h - h % 3];
    const uint32_t c = h % 3;
    Corner k;
    k.p = positions[tri[c]];
    k.next = positions[tri[c == 2 ? 0 : c + 1]];
    k.prev = positions[tri[c == 0 ? 2 : c - 1]];
    return k;
}

[[gnu::always_inline]] inline Corner cornerAt(const LocalPlan& plan, const glm::dvec3* positions, uint32_t h) {
    Corner k = cornerPoints(plan, positions, h);
    const uint32_t* tri = &plan.triangles[h - h % 3];
    const glm::dvec3 p0 = positions[tri[0]], p1 = positions[tri[1]], p2 = positions[tri[2]];
    k.cross = glm::cross(p1 - p0, p2 - p0);
    return k;
}

glm::dvec3 safeNormalize(const glm::dvec3& v, const glm::dvec3& fallback) {
    const double len = glm::length(v);
    return len > 0.0 ? v / len : fallback;
}

// A unit vector in the plane of `n` along `chord` (any fixed one if the chord is along n).
glm::dvec3 inPlane(const glm::dvec3& chord, const glm::dvec3& n) {
    const glm::dvec3 t = chord - glm::dot(chord, n) * n;
    const double len = glm::length(t);
    if (len > 1e-300) return t / len;
    const glm::dvec3 axis = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    return glm::normalize(glm::cross(n, axis));
}

// The tangent direction at an edge end (as g1_tangents.cpp): creases take the only direction in
// both tangent planes, towards the chord; other edges the chord projected.
glm::dvec3 tangentDirection(const glm::dvec3& chord, const glm::dvec3& n1, const glm::dvec3& n2) {
    const glm::dvec3 cr = glm::cross(n1, n2);
    const double crLen = glm::length(cr);
    if (crLen > QUINTESS_POSE_CREASE_CROSS) {
        const glm::dvec3 t = cr / crLen;
        return glm::dot(t, chord) < 0.0 ? -t : t;
    }
    return inPlane(chord, n1);
}

// Sine of the chord's elevation below the tangent plane (> 0 on convex data); `length` is
// glm::length(chord), computed once by callers that need several.
double elevation(const glm::dvec3& chord, const glm::dvec3& normal, double length) {
    return -glm::dot(chord, normal) / length;
}

// The Fitted rule (g1_tangents.cpp, FittedLengths): its constants, shared with the shader.
constexpr double kEpsFraction = QUINTESS_POSE_EPS_FRACTION, kEpsDisagreement = QUINTESS_POSE_EPS_DISAGREEMENT,
                 kSpreadLimit = QUINTESS_POSE_SPREAD_LIMIT, kMaxFactor = QUINTESS_POSE_MAX_FACTOR;

} // namespace

void makeScratch(const LocalPlan& plan, PoseScratch& s) {
    s.sectorNormal.assign(plan.sectorCount, glm::dvec3(0.0));
    s.sectorX.assign(plan.sectorCount, glm::dvec3(0.0));
    s.sectorReference.assign(plan.fitted ? plan.sectorCount : 0, glm::dvec3(0.0));
    s.vertexFit.assign(plan.fitted ? plan.vertexCount : 0, glm::dvec2(0.0));
    s.tangent.assign(2 * size_t(plan.edgeCount), glm::dvec3(0.0));
    s.direction.assign(2 * size_t(plan.edgeCount), glm::dvec3(0.0));
}

void poseSectors(const LocalPlan& plan, const glm::dvec3* positions, const glm::dvec3* cornerNormals,
                 PoseScratch& s, uint32_t begin, uint32_t end) {
    for (uint32_t sector = begin; sector < end; ++sector) {
        glm::dvec3 sum(0.0), reference(0.0);
        const uint32_t first = plan.sectorCorner[plan.sectorStart[sector]];
        const bool sphere = plan.normals == PoseNormals::Sphere;
        for (uint32_t i = plan.sectorStart[sector]; i < plan.sectorStart[sector + 1]; ++i) {
            const uint32_t h = plan.sectorCorner[i];
            const Corner k = cornerAt(plan, positions, h);
            const glm::dvec3 e1 = k.next - k.p, e2 = k.prev - k.p;
            // Max's weights: the Sphere normal, and the Fitted rule's reference
            glm::dvec3 max(0.0);
            if (sphere || plan.fitted) max = k.cross / (glm::dot(e1, e1) * glm::dot(e2, e2));
            switch (plan.normals) {
            case PoseNormals::Given: sum += cornerNormals[h]; break;
            case PoseNormals::Area: sum += k.cross; break;
            case PoseNormals::Sphere: sum += max; break;
            case PoseNormals::Angle: {
                const double angle = std::atan2(glm::length(glm::cross(e1, e2)), glm::dot(e1, e2));
                sum += angle * glm::normalize(k.cross);
                break;
            }
            }
            if (plan.fitted) reference += max;
        }
        const Corner k = cornerAt(plan, positions, first);
        const glm::dvec3 faceNormal = safeNormalize(k.cross, glm::dvec3(0, 0, 1));
        glm::dvec3 n = safeNormalize(sum, faceNormal);
        const glm::dvec4 tilt = plan.sectorTilt[sector];
        if (tilt.w != 0.0) {
            const glm::dvec3 x = inPlane(k.next - k.p, n), y = glm::cross(n, x);
            n = glm::normalize(tilt.x * n + tilt.y * x + tilt.z * y);
        }
        s.sectorNormal[sector] = n;
        s.sectorX[sector] = inPlane(k.next - k.p, n);
        if (plan.fitted) s.sectorReference[sector] = safeNormalize(reference, n);
    }
}

void poseVertexFit(const LocalPlan& plan, const glm::dvec3* positions, PoseScratch& s, uint32_t begin,
                   uint32_t end) {
    for (uint32_t v = begin; v < end; ++v) {
        s.vertexFit[v] = glm::dvec2(0.0);
        if (plan.vertexExcluded[v] || plan.vertexStart[v] == plan.vertexStart[v + 1]) continue;
        double sumAbs = 0.0, kMin = HUGE_VAL, kMax = -HUGE_VAL, disagreement = 0.0;
        uint32_t count = 0, lastSector = UINT32_MAX;
        for (uint32_t i = plan.vertexStart[v]; i < plan.vertexStart[v + 1]; ++i) {
            const uint32_t h = plan.vertexCorner[i];
            const Corner k = cornerPoints(plan, positions, h);
            const uint32_t sector = plan.cornerSector[h];
            const glm::dvec3& n = s.sectorNormal[sector];
            const glm::dvec3& r = s.sectorReference[sector];
            for (const glm::dvec3 chord : {k.next - k.p, k.prev - k.p}) {
                const double len = glm::length(chord);
                sumAbs += std::abs(elevation(chord, n, len));
                ++count;
                const double curvature = 2.0 * elevation(chord, r, len) / len;
                kMin = std::min(kMin, curvature), kMax = std::max(kMax, curvature);
            }
            // the same for every corner of a sector: once per run of them
            if (sector != lastSector)
                disagreement = std::max(disagreement, std::atan2(glm::length(glm::cross(n, r)), glm::dot(n, r)));
            lastSector = sector;
        }
        const double eps = std::max(kEpsFraction * sumAbs / count, kEpsDisagreement * disagreement);
        double umbilic = 0.0;
        if (kMin * kMax > 0.0) {
            const double spread = (kMax - kMin) / (std::abs(kMax) + std::abs(kMin));
            umbilic = std::max(0.0, 1.0 - spread / kSpreadLimit);
        }
        s.vertexFit[v] = glm::dvec2(eps, umbilic);
    }
}

namespace {

glm::dvec3 endDirection(const LocalPlan& plan, const glm::dvec3* positions, const PoseScratch& s, uint32_t i) {
    const EdgeEnd& e = plan.ends[i];
    const glm::dvec3& n1 = s.sectorNormal[e.sector];
    if (e.flags & kEndFrozen) {
        const glm::dvec3 x = s.sectorX[e.sector], y = glm::cross(n1, x);
        return safeNormalize(plan.frozen[i].x * x + plan.frozen[i].y * y, x);
    }
    return tangentDirection(positions[e.other] - positions[e.vertex], n1, s.sectorNormal[e.otherSector]);
}

// The Arc length, times the Fitted factor on interior non-crease edges.
glm::dvec3 endTangent(const LocalPlan& plan, const glm::dvec3* positions, const PoseScratch& s, uint32_t i,
                      const glm::dvec3& dir) {
    const EdgeEnd& e = plan.ends[i];
    const glm::dvec3 chord = positions[e.other] - positions[e.vertex];
    const double len = glm::length(chord);
    const double cosPhi = std::clamp(glm::dot(dir, chord) / len, 0.0, 1.0);
    double factor = 1.0;
    if (plan.fitted && (e.flags & kEndG1) && s.vertexFit[e.vertex].y != 0.0) {
        const double eps = s.vertexFit[e.vertex].x, umbilic = s.vertexFit[e.vertex].y;
        const glm::dvec3& n1 = s.sectorNormal[e.sector];
        const double el = elevation(chord, n1, len), ref = elevation(chord, s.sectorReference[e.sector], len);
        const double den = el * el + eps * eps;
        if (den > 0.0)
            factor = 1.0 + umbilic * (std::clamp((ref * el + eps * eps) / den, 1.0 / kMaxFactor, kMaxFactor) - 1.0);
    }
    return (factor * 0.4 * len / (1.0 + cosPhi)) * dir;
}

} // namespace

void poseEnds(const LocalPlan& plan, const glm::dvec3* positions, PoseScratch& s, uint32_t begin,
              uint32_t end) {
    for (uint32_t i = begin; i < end; ++i) s.tangent[i] = endTangent(plan, positions, s, i, endDirection(plan, positions, s, i));
}

void poseEndDirections(const LocalPlan& plan, const glm::dvec3* positions, PoseScratch& s, uint32_t begin,
                       uint32_t end) {
    for (uint32_t i = begin; i < end; ++i) s.direction[i] = endDirection(plan, positions, s, i);
}

void poseEndLengths(const LocalPlan& plan, const glm::dvec3* positions, PoseScratch& s, uint32_t begin,
                    uint32_t end) {
    for (uint32_t i = begin; i < end; ++i) s.tangent[i] = endTangent(plan, positions, s, i, s.direction[i]);
}

void poseCurves(const LocalPlan& plan, const glm::dvec3* positions, const PoseScratch& s,
                glm::dvec4* points, uint32_t begin, uint32_t end) {
    for (uint32_t e = begin; e < end; ++e) {
        const uint32_t h = plan.canonical[e];
        const glm::dvec3 a = positions[plan.triangles[h]];
        const glm::dvec3 b = positions[plan.triangles[h - h % 3 + (h % 3 + 1) % 3]];
        glm::dvec3 curve[4];
        hermiteCurve(a, b, s.tangent[2 * e], s.tangent[2 * e + 1], curve);
        for (int m = 0; m < 4; ++m) points[plan.edgeBase(e) + uint32_t(m)] = glm::dvec4(curve[m], 1.0);
    }
}

void poseRows(const LocalPlan& plan, const glm::dvec3* positions, const PoseScratch& s,
              glm::dvec4* points, uint32_t begin, uint32_t end) {
    for (uint32_t h = begin; h < end; ++h) {
        const uint32_t t = h / 3, e = h % 3;
        const uint32_t* tri = &plan.triangles[3 * t];
        const uint32_t hn = 3 * t + (e + 1) % 3, hp = 3 * t + (e + 2) % 3;
        glm::dvec3 c[6];
        c[0] = positions[tri[e]];
        c[5] = positions[tri[(e + 1) % 3]];
        for (int m = 1; m <= 4; ++m) c[m] = glm::dvec3(points[plan.edgePoint(h, m)]);
        // the tangent points towards the third corner: on the curves of the other two edges
        const glm::dvec3 towardsA = glm::dvec3(points[plan.edgePoint(hp, 4)]);
        const glm::dvec3 towardsB = glm::dvec3(points[plan.edgePoint(hn, 1)]);
        const glm::dvec3& na = s.sectorNormal[plan.cornerSector[h]];
        const glm::dvec3& nb = s.sectorNormal[plan.cornerSector[hn]];
        glm::dvec3 row[3];
        gregoryRow(c, towardsA, towardsB, na, nb, row);
        for (int m = 0; m < 3; ++m) points[plan.rowBase(h) + uint32_t(m)] = glm::dvec4(row[m], 1.0);
    }
}

PoseFolds poseFolds(const LocalPlan& plan, const glm::dvec3* positions, const PoseScratch& s,
                    uint32_t begin, uint32_t end) {
    PoseFolds folds;
    for (uint32_t sector = begin; sector < end; ++sector)
        for (uint32_t i = plan.sectorStart[sector]; i < plan.sectorStart[sector + 1]; ++i) {
            const uint32_t h = plan.sectorCorner[i];
            if (glm::dot(cornerAt(plan, positions, h).cross, s.sectorNormal[sector]) > 0.0) continue;
            if (folds.count++ == 0) folds.firstVertex = plan.triangles[h];
        }
    return folds;
}

void poseAll(const LocalPlan& plan, const glm::dvec3* positions, const glm::dvec3* cornerNormals,
             PoseScratch& s, glm::dvec4* points) {
    for (uint32_t v = 0; v < plan.vertexCount; ++v) points[v] = glm::dvec4(positions[v], 1.0);
    poseSectors(plan, positions, cornerNormals, s, 0, plan.sectorCount);
    if (plan.fitted) poseVertexFit(plan, positions, s, 0, plan.vertexCount);
    poseEnds(plan, positions, s, 0, 2 * plan.edgeCount);
    poseCurves(plan, positions, s, points, 0, plan.edgeCount);
    poseRows(plan, positions, s, points, 0, 3 * plan.faceCount);
}

} // namespace quintess::g1
