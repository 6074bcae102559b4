// quintess — patch evaluation in GLSL (float): the GPU twin of host/src/common/evaluate.cpp.
//
// Composable: a renderer may #include this (after quintess_shared.h) in its own stages.
// Every patch type is evaluated as a homogeneous polynomial H(u,v) = (wx, wy, wz, w) followed by
// the quotient rule, as on the CPU. Control points come in a local array `cp`, in the per-type
// order of patch_table.h (quintic: index(j,k) = k*(13-k)/2 + j; BB surface: 4*row + col).
#ifndef QUINTESS_EVAL_GLSL
#define QUINTESS_EVAL_GLSL

struct QtHomogeneous {
    vec4 h, hu, hv, huu, huv, hvv;
};

struct QtSample {
    vec3 position, du, dv, duu, duv, dvv, normal;
};

int qtTriangleIndex(int n, int j, int k) { return k * (2 * n + 3 - k) / 2 + j; }

// Triangular Bernstein polynomials of degree n <= 5 at barycentric (w, u, v), in
// qtTriangleIndex(n, j, k) order (weight w^i u^j v^k, i = n - j - k).
void qtTriangleBernstein(int n, float w, float u, float v, out float basis[21]) {
    const float factorial[6] = float[6](1.0, 1.0, 2.0, 6.0, 24.0, 120.0);
    float pw[6], pu[6], pv[6];
    pw[0] = 1.0; pu[0] = 1.0; pv[0] = 1.0;
    for (int k = 1; k <= 5; ++k) {
        pw[k] = pw[k - 1] * w;
        pu[k] = pu[k - 1] * u;
        pv[k] = pv[k - 1] * v;
    }
    int idx = 0;
    for (int k = 0; k <= n; ++k)
        for (int j = 0; j + k <= n; ++j) {
            int i = n - j - k;
            basis[idx++] = factorial[n] / (factorial[i] * factorial[j] * factorial[k]) * pw[i] * pu[j] * pv[k];
        }
    for (; idx < 21; ++idx) basis[idx] = 0.0;
}

QtHomogeneous qtEvalQuinticTriangle(vec4 cp[QT_MAX_POINTS_PER_PATCH], float u, float v, int order) {
    QtHomogeneous r;
    r.h = r.hu = r.hv = r.huu = r.huv = r.hvv = vec4(0.0);
    float w = 1.0 - u - v;
    float basis[21];
    qtTriangleBernstein(5, w, u, v, basis);
    for (int i = 0; i < 21; ++i) r.h += basis[i] * cp[i];
    if (order >= 1) {
        // Forward differences of the net in the u and v directions, degree 4.
        qtTriangleBernstein(4, w, u, v, basis);
        for (int k = 0; k <= 4; ++k)
            for (int j = 0; j + k <= 4; ++j) {
                float B = basis[qtTriangleIndex(4, j, k)];
                vec4 b0 = cp[qtTriangleIndex(5, j, k)];
                r.hu += B * (cp[qtTriangleIndex(5, j + 1, k)] - b0);
                r.hv += B * (cp[qtTriangleIndex(5, j, k + 1)] - b0);
            }
        r.hu *= 5.0;
        r.hv *= 5.0;
    }
    if (order >= 2) {
        qtTriangleBernstein(3, w, u, v, basis);
        for (int k = 0; k <= 3; ++k)
            for (int j = 0; j + k <= 3; ++j) {
                float B = basis[qtTriangleIndex(3, j, k)];
                vec4 b00 = cp[qtTriangleIndex(5, j, k)];
                vec4 b10 = cp[qtTriangleIndex(5, j + 1, k)];
                vec4 b01 = cp[qtTriangleIndex(5, j, k + 1)];
                r.huu += B * (cp[qtTriangleIndex(5, j + 2, k)] - 2.0 * b10 + b00);
                r.huv += B * (cp[qtTriangleIndex(5, j + 1, k + 1)] - b10 - b01 + b00);
                r.hvv += B * (cp[qtTriangleIndex(5, j, k + 2)] - 2.0 * b01 + b00);
            }
        r.huu *= 20.0;
        r.huv *= 20.0;
        r.hvv *= 20.0;
    }
    return r;
}

// Fang & Zhu's BB spline basis BB_i(t) = sum_k M[i][k] t^k (bernstein.h kBBMatrix) and its first
// and second derivatives.
void qtBBBasis(float t, out vec4 value, out vec4 d1, out vec4 d2) {
    const float M[24] = float[24](
        0.0, -0.5, 0.5, 1.5, -2.5, 1.0,
        1.0, 0.0, -1.0, -4.5, 7.5, -3.0,
        0.0, 0.5, 0.5, 4.5, -7.5, 3.0,
        0.0, 0.0, 0.0, -1.5, 2.5, -1.0);
    for (int i = 0; i < 4; ++i) {
        int m = 6 * i;
        float p = M[m + 5], d = 5.0 * M[m + 5], dd = 20.0 * M[m + 5];
        for (int k = 4; k >= 0; --k) p = p * t + M[m + k];
        for (int k = 4; k >= 1; --k) d = d * t + float(k) * M[m + k];
        for (int k = 4; k >= 2; --k) dd = dd * t + float(k * (k - 1)) * M[m + k];
        value[i] = p;
        d1[i] = d;
        d2[i] = dd;
    }
}

QtHomogeneous qtEvalBBSurface(vec4 cp[QT_MAX_POINTS_PER_PATCH], float u, float v, int order) {
    vec4 bu, bu1, bu2, bv, bv1, bv2;
    qtBBBasis(u, bu, bu1, bu2);
    qtBBBasis(v, bv, bv1, bv2);
    QtHomogeneous r;
    r.h = r.hu = r.hv = r.huu = r.huv = r.hvv = vec4(0.0);
    for (int row = 0; row < 4; ++row) {
        vec4 s = vec4(0.0), su = vec4(0.0), suu = vec4(0.0);
        for (int col = 0; col < 4; ++col) {
            vec4 q = cp[4 * row + col];
            s += bu[col] * q;
            su += bu1[col] * q;
            suu += bu2[col] * q;
        }
        r.h += bv[row] * s;
        r.hu += bv[row] * su;
        r.hv += bv1[row] * s;
        r.huu += bv[row] * suu;
        r.huv += bv1[row] * su;
        r.hvv += bv2[row] * s;
    }
    return r;
}

QtHomogeneous qtEvalBBCurve(vec4 cp[QT_MAX_POINTS_PER_PATCH], float t) {
    vec4 b, b1, b2;
    qtBBBasis(t, b, b1, b2);
    QtHomogeneous r;
    r.h = r.hu = r.hv = r.huu = r.huv = r.hvv = vec4(0.0);
    for (int i = 0; i < 4; ++i) {
        r.h += b[i] * cp[i];
        r.hu += b1[i] * cp[i];
        r.huu += b2[i] * cp[i];
    }
    return r;
}

// Position, derivatives (quotient rule for P = X / w) and the unit geometric normal; at a
// degenerate point (du x dv ~ 0, e.g. a collapsed corner) the normal is the first non-zero
// term of the expansion of du x dv along the domain diagonal, as on the CPU.
QtSample qtEvaluate(uint patchType, vec4 cp[QT_MAX_POINTS_PER_PATCH], float u, float v) {
    QtHomogeneous H;
    if (patchType == QT_PATCH_QUINTIC_TRIANGLE) H = qtEvalQuinticTriangle(cp, u, v, 2);
    else if (patchType == QT_PATCH_BB_SURFACE) H = qtEvalBBSurface(cp, u, v, 2);
    else H = qtEvalBBCurve(cp, u);
    QtSample s;
    float iw = 1.0 / H.h.w;
    s.position = H.h.xyz * iw;
    s.du = (H.hu.xyz - s.position * H.hu.w) * iw;
    s.dv = (H.hv.xyz - s.position * H.hv.w) * iw;
    s.duu = (H.huu.xyz - 2.0 * s.du * H.hu.w - s.position * H.huu.w) * iw;
    s.duv = (H.huv.xyz - s.du * H.hv.w - s.dv * H.hu.w - s.position * H.huv.w) * iw;
    s.dvv = (H.hvv.xyz - 2.0 * s.dv * H.hv.w - s.position * H.hvv.w) * iw;
    s.normal = vec3(0.0);
    if (patchType != QT_PATCH_BB_CURVE) {
        vec3 n = cross(s.du, s.dv);
        float scale = dot(s.du, s.du) + dot(s.dv, s.dv);
        if (dot(n, n) <= float(QT_DEGENERATE_NORMAL_EPS) * scale * scale)
            n = cross(s.duu, s.dv) + cross(s.du, s.duv) + cross(s.duv, s.dv) + cross(s.du, s.dvv);
        float len = length(n);
        s.normal = len > 0.0 ? n / len : vec3(0.0);
    }
    return s;
}

#endif // QUINTESS_EVAL_GLSL
