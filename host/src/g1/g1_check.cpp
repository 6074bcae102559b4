// checkG1Table: continuity and interpolation measured on the patches alone (tests, `quintess
// check`). Nothing here trusts the builder: normals come from the CPU evaluator (cross(du, dv)),
// the G1 residual is refitted per edge.
//
// g1_residual: for each G1 edge, the degree-6 identity nu a + mu e + lambda c = 0 with quadratic
// nu, mu, lambda (which contains the linear case by degree elevation) is a linear map from the
// 9 scalar coefficients to 7 vector coefficients (21 x 9, columns scaled to unit length); the
// edge is G1 with such functions iff the map has a null vector, so its smallest singular value
// over its largest is the relative residual.
#include <algorithm>
#include <cmath>
#include <map>

#include <Eigen/Dense>

#include "g1_internal.h"
#include "quintess/evaluate.h"

namespace quintess {

namespace {

constexpr double kBinomial[5][5] = {
    {1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0}, {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};

glm::dvec3 pointAt(const PatchTable& table, uint32_t patch, const int n[3]) {
    return glm::dvec3(table.point(patch, quinticIndex(uint32_t(n[1]), uint32_t(n[2]))));
}

double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// The geometric normal cross(du, dv) of a sample; zero where the patch is singular (du and dv
// parallel to rounding), which the angles below count as pi: atan2(0, 0) = 0 would pass a
// degenerate patch corner as a perfect one.
glm::dvec3 geometricNormal(const PatchSample& s) {
    const glm::dvec3 n = glm::cross(s.du, s.dv);
    return glm::length(n) > 1e-12 * glm::length(s.du) * glm::length(s.dv) ? n : glm::dvec3(0.0);
}

double normalAngle(const glm::dvec3& a, const glm::dvec3& b) {
    if (a == glm::dvec3(0.0) || b == glm::dvec3(0.0)) return M_PI;
    return angleBetween(a, b);
}

glm::dvec2 cornerParam(uint32_t c) {
    return c == 0 ? glm::dvec2(0, 0) : c == 1 ? glm::dvec2(1, 0) : glm::dvec2(0, 1);
}

// A point of the row next to patch edge `edge` (n[(edge + 2) % 3] == 1): on a Gregory patch, a
// twist there is the copy that edge owns (the one leaving its corner is in the quintic slot, the
// one arriving is point 21 + corner).
glm::dvec3 rowPointAt(const PatchTable& table, uint32_t patch, uint32_t edge, const int n[3]) {
    if (table.type == PatchType::GregoryTriangle) {
        const uint32_t arriving = (edge + 1) % 3;
        if (n[arriving] == 3) return glm::dvec3(table.point(patch, 21 + arriving));
    }
    return pointAt(table, patch, n);
}

double edgeResidual(const PatchTable& table, uint32_t tp, uint32_t e, uint32_t tq, uint32_t eq) {
    glm::dvec3 c[6], p[5], q[5];
    for (int m = 0; m <= 5; ++m) {
        int n[3] = {0, 0, 0};
        n[e] = 5 - m, n[(e + 1) % 3] = m;
        c[m] = pointAt(table, tp, n);
    }
    for (int m = 0; m <= 4; ++m) {
        int n[3] = {0, 0, 0};
        n[e] = 4 - m, n[(e + 1) % 3] = m, n[(e + 2) % 3] = 1;
        p[m] = rowPointAt(table, tp, e, n);
        int k[3] = {0, 0, 0};
        k[(eq + 1) % 3] = 4 - m, k[eq] = m, k[(eq + 2) % 3] = 1;
        q[m] = rowPointAt(table, tq, eq, k);
    }
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(21, 9);
    for (int j = 0; j <= 2; ++j)
        for (int i = 0; i <= 4; ++i) {
            const double w = kBinomial[4][i] * (j == 1 ? 2.0 : 1.0);
            const glm::dvec3 v[3] = {p[i] - c[i], c[i + 1] - c[i], q[i] - c[i]};
            for (int f = 0; f < 3; ++f)
                for (int x = 0; x < 3; ++x) M(3 * (i + j) + x, 3 * j + f) += w * v[f][x];
        }
    for (int col = 0; col < 9; ++col) {
        const double norm = M.col(col).norm();
        if (norm > 0.0) M.col(col) /= norm;
    }
    const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(M).singularValues();
    return s[8] / s[0];
}

} // namespace

G1CheckReport checkG1Table(const PatchTable& table) {
    G1CheckReport r;
    const uint32_t patches = table.patchCount();
    const double diag = boundingBox(table).diagonal();
    const bool hasEdges = table.edges.size() == size_t(patches) * 3;
    const bool hasSource = table.source.cornerVertices.size() == size_t(patches) * 3;

    for (uint32_t t = 0; t < patches; ++t) {
        const glm::dvec3 c[3] = {glm::dvec3(table.point(t, quinticIndex(0, 0))),
                                 glm::dvec3(table.point(t, quinticIndex(5, 0))),
                                 glm::dvec3(table.point(t, quinticIndex(0, 5)))};
        const double longest = std::max({glm::length(c[1] - c[0]), glm::length(c[2] - c[1]),
                                         glm::length(c[0] - c[2])});
        for (const g1::Bary& b : g1::patchBary()) {
            const glm::dvec3 flat = (double(b.n[0]) * c[0] + double(b.n[1]) * c[1] + double(b.n[2]) * c[2]) / 5.0;
            r.maxExcursion = std::max(r.maxExcursion, glm::length(pointAt(table, t, b.n) - flat) / longest);
            if (table.type == PatchType::GregoryTriangle)  // a twist's second copy
                for (uint32_t corner = 0; corner < 3; ++corner)
                    if (b.n[corner] == 3 && b.n[(corner + 1) % 3] == 1)
                        r.maxExcursion = std::max(
                            r.maxExcursion, glm::length(glm::dvec3(table.point(t, 21 + corner)) - flat) / longest);
            // the surface at the point's own parameters (n1, n2) / 5, where the flat triangle is `flat`
            const PatchSample s = evaluatePatch(table, {t, b.n[1] / 5.0, b.n[2] / 5.0}, 0);
            r.surfaceExcursion = std::max(r.surfaceExcursion, glm::length(s.position - flat) / longest);
        }
        if (!hasSource) continue;
        for (uint32_t k = 0; k < 3; ++k) {
            const glm::dvec2 uv = cornerParam(k);
            const PatchSample s = evaluatePatch(table, {t, uv.x, uv.y}, 1);
            const uint32_t v = table.source.cornerVertices[size_t(t) * 3 + k];
            if (v < table.source.points.size())
                r.interpMaxError = std::max(
                    r.interpMaxError, glm::length(s.position - table.source.points[v]) / diag);
            if (table.source.cornerNormals.size() == size_t(patches) * 3)
                r.normalMaxAngleRad =
                    std::max(r.normalMaxAngleRad,
                             normalAngle(geometricNormal(s), table.source.cornerNormals[size_t(t) * 3 + k]));
        }
    }
    if (!hasEdges) return r;

    constexpr int kSamples = 16;
    for (uint32_t t = 0; t < patches; ++t)
        for (uint32_t e = 0; e < 3; ++e) {
            const PatchEdge& pe = table.edges[size_t(t) * 3 + e];
            if (pe.flags & kEdgeBoundary || pe.neighbourPatch >= patches) continue;
            const uint32_t tq = pe.neighbourPatch, eq = pe.neighbourEdge;
            if (tq < t || (tq == t && eq < e)) continue;  // each edge once
            const bool g1 = !(pe.flags & kEdgeCrease);
            for (int i = 0; i <= kSamples; ++i) {
                const double s = double(i) / kSamples;
                const glm::dvec2 a = (1 - s) * cornerParam(e) + s * cornerParam((e + 1) % 3);
                const glm::dvec2 b = s * cornerParam(eq) + (1 - s) * cornerParam((eq + 1) % 3);
                const PatchSample sp = evaluatePatch(table, {t, a.x, a.y}, 1);
                const PatchSample sq = evaluatePatch(table, {tq, b.x, b.y}, 1);
                r.c0MaxGap = std::max(r.c0MaxGap, glm::length(sp.position - sq.position) / diag);
                if (g1)
                    r.g1MaxAngleRad = std::max(
                        r.g1MaxAngleRad,
                        normalAngle(geometricNormal(sp), geometricNormal(sq)));
            }
            if (g1) r.g1Residual = std::max(r.g1Residual, edgeResidual(table, t, e, tq, eq));
        }

    // X vertices: group corners by vertex; interior G1 valence 4 with collinear opposite tangents
    if (!hasSource) return r;
    std::map<uint32_t, std::vector<std::pair<uint32_t, uint32_t>>> corners;
    for (uint32_t t = 0; t < patches; ++t)
        for (uint32_t k = 0; k < 3; ++k)
            corners[table.source.cornerVertices[size_t(t) * 3 + k]].push_back({t, k});
    for (const auto& [v, list] : corners) {
        if (list.size() != 4) continue;
        bool interior = true;
        std::vector<glm::dvec3> tangents;
        for (const auto& [t, k] : list) {
            for (uint32_t e : {k, (k + 2) % 3}) {
                const PatchEdge& pe = table.edges[size_t(t) * 3 + e];
                interior = interior && !(pe.flags & (kEdgeBoundary | kEdgeCrease));
            }
            int n0[3] = {0, 0, 0}, n1[3] = {0, 0, 0}, n2[3] = {0, 0, 0};
            n0[k] = 5;
            n1[k] = 4, n1[(k + 1) % 3] = 1;
            n2[k] = 4, n2[(k + 2) % 3] = 1;
            const glm::dvec3 corner = pointAt(table, t, n0);
            for (const glm::dvec3& d : {pointAt(table, t, n1) - corner, pointAt(table, t, n2) - corner})
                if (std::find(tangents.begin(), tangents.end(), d) == tangents.end())
                    tangents.push_back(d);
        }
        if (!interior || tangents.size() != 4) continue;
        int paired = 0;
        for (size_t i = 0; i < 4; ++i)
            for (size_t j = 0; j < 4; ++j) {
                const glm::dvec3 a = glm::normalize(tangents[i]), b = glm::normalize(tangents[j]);
                if (i != j && glm::dot(a, b) < 0.0 && glm::length(glm::cross(a, b)) < 1e-8) ++paired;
            }
        if (paired == 4) ++r.xVertices;
    }
    return r;
}

} // namespace quintess
