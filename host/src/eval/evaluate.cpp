// CPU reference evaluator: exact (double precision) position and first and second partial
// derivatives of quintic triangular Bezier patches and rational BB spline patches.
//
// Both types are evaluated as homogeneous polynomials H(u,v) = (wx, wy, wz, w) followed by the
// quotient rule, so one code path serves the rational BB patches and the polynomial (w = 1)
// triangles.
#include "quintess/evaluate.h"

#include <cmath>

#include "bernstein.h"
#include "gregory_blend.h"

namespace quintess {
namespace {

struct Homogeneous {
    glm::dvec4 h{0.0}, hu{0.0}, hv{0.0}, huu{0.0}, huv{0.0}, hvv{0.0};
};

Homogeneous evalQuinticTriangle(const glm::dvec4* b, double u, double v, int order) {
    using eval::triangleBernstein;
    using eval::triangleIndex;
    Homogeneous r;
    const double w = 1.0 - u - v;
    double basis[21];
    triangleBernstein(5, w, u, v, basis);
    for (int i = 0; i < 21; ++i) r.h += basis[i] * b[i];
    if (order >= 1) {
        // Forward differences of the net in the u and v directions, degree 4.
        triangleBernstein(4, w, u, v, basis);
        for (int k = 0; k <= 4; ++k)
            for (int j = 0; j + k <= 4; ++j) {
                const double B = basis[triangleIndex(4, j, k)];
                const glm::dvec4& b0 = b[triangleIndex(5, j, k)];
                r.hu += B * (b[triangleIndex(5, j + 1, k)] - b0);
                r.hv += B * (b[triangleIndex(5, j, k + 1)] - b0);
            }
        r.hu *= 5.0;
        r.hv *= 5.0;
    }
    if (order >= 2) {
        triangleBernstein(3, w, u, v, basis);
        for (int k = 0; k <= 3; ++k)
            for (int j = 0; j + k <= 3; ++j) {
                const double B = basis[triangleIndex(3, j, k)];
                const glm::dvec4& b00 = b[triangleIndex(5, j, k)];
                const glm::dvec4& b10 = b[triangleIndex(5, j + 1, k)];
                const glm::dvec4& b01 = b[triangleIndex(5, j, k + 1)];
                r.huu += B * (b[triangleIndex(5, j + 2, k)] - 2.0 * b10 + b00);
                r.huv += B * (b[triangleIndex(5, j + 1, k + 1)] - b10 - b01 + b00);
                r.hvv += B * (b[triangleIndex(5, j, k + 2)] - 2.0 * b01 + b00);
            }
        r.huu *= 20.0;
        r.huv *= 20.0;
        r.hvv *= 20.0;
    }
    return r;
}

Homogeneous evalBBSurface(const glm::dvec4* p, double u, double v, int order) {
    const eval::BBBasis bu = eval::bbBasis(u), bv = eval::bbBasis(v);
    Homogeneous r;
    for (int row = 0; row < 4; ++row) {
        glm::dvec4 s{0.0}, su{0.0}, suu{0.0};
        for (int col = 0; col < 4; ++col) {
            const glm::dvec4& q = p[4 * row + col];
            s += bu.value[col] * q;
            su += bu.d1[col] * q;
            suu += bu.d2[col] * q;
        }
        r.h += bv.value[row] * s;
        if (order >= 1) {
            r.hu += bv.value[row] * su;
            r.hv += bv.d1[row] * s;
        }
        if (order >= 2) {
            r.huu += bv.value[row] * suu;
            r.huv += bv.d1[row] * su;
            r.hvv += bv.d2[row] * s;
        }
    }
    return r;
}

Homogeneous evalBBCurve(const glm::dvec4* p, double t, int order) {
    const eval::BBBasis b = eval::bbBasis(t);
    Homogeneous r;
    for (int i = 0; i < 4; ++i) {
        r.h += b.value[i] * p[i];
        if (order >= 1) r.hu += b.d1[i] * p[i];
        if (order >= 2) r.huu += b.d2[i] * p[i];
    }
    return r;
}

// The quintic with mean twists plus the three twists' blend terms (gregory_blend.h).
Homogeneous evalGregoryTriangle(const glm::dvec4* points, double u, double v, int order) {
    glm::dvec4 quintic[21], delta[3];
    eval::splitGregory(points, quintic, delta);
    Homogeneous r = evalQuinticTriangle(quintic, u, v, order);
    for (int c = 0; c < 3; ++c) {
        const eval::TwistBlend g = eval::twistBlend(c, u, v);
        r.h += g.g * delta[c];
        if (order >= 1) r.hu += g.gu * delta[c], r.hv += g.gv * delta[c];
        if (order >= 2) r.huu += g.guu * delta[c], r.huv += g.guv * delta[c], r.hvv += g.gvv * delta[c];
    }
    return r;
}

Homogeneous evalHomogeneous(PatchType type, const glm::dvec4* points, double u, double v,
                            int order) {
    switch (type) {
    case PatchType::QuinticTriangle: return evalQuinticTriangle(points, u, v, order);
    case PatchType::GregoryTriangle: return evalGregoryTriangle(points, u, v, order);
    case PatchType::BBSurface: return evalBBSurface(points, u, v, order);
    case PatchType::BBCurve: return evalBBCurve(points, u, order);
    }
    return {};
}

glm::dvec3 xyz(const glm::dvec4& h) { return glm::dvec3(h); }

} // namespace

PatchSample evaluateControlPoints(PatchType type, const glm::dvec4* points, double u, double v,
                                  int derivatives) {
    // A degenerate normal needs second derivatives for its fallback.
    const int order = derivatives >= 1 ? 2 : 0;
    const Homogeneous H = evalHomogeneous(type, points, u, v, order);
    PatchSample s;
    const double iw = 1.0 / H.h.w;
    s.position = xyz(H.h) * iw;
    if (derivatives < 1) return s;
    // Quotient rule for P = X / w.
    s.du = (xyz(H.hu) - s.position * H.hu.w) * iw;
    s.dv = (xyz(H.hv) - s.position * H.hv.w) * iw;
    s.duu = (xyz(H.huu) - 2.0 * s.du * H.hu.w - s.position * H.huu.w) * iw;
    s.duv = (xyz(H.huv) - s.du * H.hv.w - s.dv * H.hu.w - s.position * H.huv.w) * iw;
    s.dvv = (xyz(H.hvv) - 2.0 * s.dv * H.hv.w - s.position * H.hvv.w) * iw;
    if (type != PatchType::BBCurve) {
        glm::dvec3 n = glm::cross(s.du, s.dv);
        const double scale = glm::dot(s.du, s.du) + glm::dot(s.dv, s.dv);
        if (glm::dot(n, n) <= 1e-28 * scale * scale) {
            // Collapsed corner or pole: cross(du, dv) vanishes, so take the first nonzero term of
            // its expansion along the domain diagonal (du + dv directions).
            n = glm::cross(s.duu, s.dv) + glm::cross(s.du, s.duv) + glm::cross(s.duv, s.dv) +
                glm::cross(s.du, s.dvv);
        }
        const double len = glm::length(n);
        s.normal = len > 0.0 ? n / len : glm::dvec3(0.0);
    }
    if (derivatives < 2) s.duu = s.duv = s.dvv = glm::dvec3(0.0);
    return s;
}

PatchSample evaluatePatch(const PatchTable& table, const PatchCoord& coord, int derivatives) {
    const uint32_t n = pointsPerPatch(table.type);
    glm::dvec4 points[kMaxPointsPerPatch];
    for (uint32_t i = 0; i < n; ++i) points[i] = table.point(coord.patch, i);
    return evaluateControlPoints(table.type, points, coord.u, coord.v, derivatives);
}

void evaluatePatches(const PatchTable& table, const PatchCoord* coords, size_t count,
                     const EvalOutputs& out) {
    int derivatives = 0;
    if (out.du || out.dv || out.normal) derivatives = 1;
    if (out.duu || out.duv || out.dvv) derivatives = 2;
    auto put = [](double* buffer, const BufferDescriptor& d, size_t i, const glm::dvec3& value) {
        if (!buffer) return;
        double* dst = buffer + d.offset + i * d.stride;
        dst[0] = value.x;
        dst[1] = value.y;
        dst[2] = value.z;
    };
    for (size_t i = 0; i < count; ++i) {
        const PatchSample s = evaluatePatch(table, coords[i], derivatives);
        put(out.position, out.positionDesc, i, s.position);
        put(out.du, out.duDesc, i, s.du);
        put(out.dv, out.dvDesc, i, s.dv);
        put(out.duu, out.duuDesc, i, s.duu);
        put(out.duv, out.duvDesc, i, s.duv);
        put(out.dvv, out.dvvDesc, i, s.dvv);
        put(out.normal, out.normalDesc, i, s.normal);
    }
    evaluatePatchAttributes(table, coords, count, out.attributes, out.attributeCount);
}

} // namespace quintess
