// quintess — patch evaluation in GLSL (float): the GPU twin of the CPU reference evaluator
// (evaluate.h).
//
// Composable: a renderer may #include this (after quintess_shared.h) in its own stages.
// Every patch type is evaluated as a homogeneous polynomial H(u,v) = (wx, wy, wz, w) followed by
// the quotient rule, as on the CPU. Control points come in a local array `cp`, in the per-type
// order of patch_table.h (quintic: index(j,k) = k*(13-k)/2 + j; BB surface: 4*row + col; Gregory
// triangle: the quintic's 21 with the twist copies of the edges leaving the corners, then the
// copies of the edges arriving at corners 0, 1, 2).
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

QtHomogeneous qtEvalQuinticTriangle(vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], float u, float v, int order) {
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

QtHomogeneous qtEvalBBSurface(vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], float u, float v, int order) {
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

QtHomogeneous qtEvalBBCurve(vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], float t) {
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

// ---- Gregory triangles -----------------------------------------------------------------------
// As on the CPU: the quintic with mean twists plus sum_c g_c(u, v) (T_out - T_in), with
// g_c = 10 l0^3 H(l1, l2), H(y, z) = y z (y - z) / (y + z), (l0, l1, l2) = (w, u, v) rotated to
// start at corner c. With d = y + z, s = y / d, t = z / d:
//   H = d^2 s t (s - t),  H_y = d t (s^2 + 2 s t - t^2),  H_z = d s (s^2 - 2 s t - t^2),
//   H_yy = 4 t^3,  H_yz = s^3 + 3 s^2 t - 3 s t^2 - t^3,  H_zz = -4 s^3.
// That is the CPU's quotient form rewritten so that nothing grows as d -> 0 (its 1 / d^3
// overflows float near a corner). Below QUINTESS_GREGORY_CORNER_EPS the terms are 0, the corner limit.

struct QtTwistBlend {
    float g, gu, gv, guu, guv, gvv;
};

// g_c and its partials in (u, v) up to `order` (a constant; members not computed are 0).
QtTwistBlend qtTwistBlend(int c, float u, float v, int order) {
    // One rounding, relative to w: near corners 1 and 2 the direction of approach (s, t below)
    // is set by w, and 1 - u - v would round it to 1e-7 absolute.
    float w = (1.0 - max(u, v)) - min(u, v);
    float x = c == 0 ? w : c == 1 ? u : v;
    // Clamped: where rounding puts (u, v) a hair outside the domain, s and t stay in [0, 1].
    float y = max(c == 0 ? u : c == 1 ? v : w, 0.0);
    float z = max(c == 0 ? v : c == 1 ? w : u, 0.0);
    // d/du and d/dv of (x, y, z).
    vec3 a = c == 0 ? vec3(-1.0, 1.0, 0.0) : c == 1 ? vec3(1.0, 0.0, -1.0) : vec3(0.0, -1.0, 1.0);
    vec3 b = c == 0 ? vec3(-1.0, 0.0, 1.0) : c == 1 ? vec3(0.0, 1.0, -1.0) : vec3(1.0, -1.0, 0.0);
    float d = y + z;
    bool corner = !(d > float(QUINTESS_GREGORY_CORNER_EPS));
    float id = corner ? 0.0 : 1.0 / d;
    d = corner ? 0.0 : d;
    float s = y * id, t = z * id; // every term below has a factor s or t: 0 at the corner
    float x2 = x * x, x3 = x2 * x;
    QtTwistBlend r;
    r.gu = r.gv = r.guu = r.guv = r.gvv = 0.0;
    float h = d * d * s * t * (s - t);
    r.g = 10.0 * x3 * h;
    if (order >= 1) {
        float hy = d * t * (s * s + 2.0 * s * t - t * t);
        float hz = d * s * (s * s - 2.0 * s * t - t * t);
        vec3 grad = vec3(30.0 * x2 * h, 10.0 * x3 * hy, 10.0 * x3 * hz);
        r.gu = dot(a, grad);
        r.gv = dot(b, grad);
        if (order >= 2) {
            float hyy = 4.0 * t * t * t, hzz = -4.0 * s * s * s;
            float hyz = s * s * s + 3.0 * s * s * t - 3.0 * s * t * t - t * t * t;
            // Symmetric Hessian of 10 x^3 H(y, z) in (x, y, z), by columns.
            mat3 hess = mat3(60.0 * x * h, 30.0 * x2 * hy, 30.0 * x2 * hz,
                             30.0 * x2 * hy, 10.0 * x3 * hyy, 10.0 * x3 * hyz,
                             30.0 * x2 * hz, 10.0 * x3 * hyz, 10.0 * x3 * hzz);
            vec3 ha = hess * a, hb = hess * b;
            r.guu = dot(a, ha);
            r.guv = dot(b, ha);
            r.gvv = dot(b, hb);
        }
    }
    return r;
}

// Replaces the twist copies in cp[7], cp[9], cp[16] (b_311, b_131, b_113) by the means of each
// corner's two copies and returns the differences T_out - T_in (w = 0).
void qtSplitGregory(inout vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], out vec4 delta[3]) {
    delta[0] = cp[7] - cp[21];
    delta[1] = cp[9] - cp[22];
    delta[2] = cp[16] - cp[23];
    cp[7] = 0.5 * (cp[7] + cp[21]);
    cp[9] = 0.5 * (cp[9] + cp[22]);
    cp[16] = 0.5 * (cp[16] + cp[23]);
}

// Adds corner c's blend term to the homogeneous quintic H (members up to `order`).
void qtAddTwistBlend(inout QtHomogeneous H, int c, vec4 delta, float u, float v, int order) {
    QtTwistBlend g = qtTwistBlend(c, u, v, order);
    H.h += g.g * delta;
    if (order >= 1) {
        H.hu += g.gu * delta;
        H.hv += g.gv * delta;
    }
    if (order >= 2) {
        H.huu += g.guu * delta;
        H.huv += g.guv * delta;
        H.hvv += g.gvv * delta;
    }
}

// The three corners' terms, each with a constant corner index.
QtHomogeneous qtAddTwistBlends(QtHomogeneous H, vec4 delta[3], float u, float v, int order) {
    qtAddTwistBlend(H, 0, delta[0], u, v, order);
    qtAddTwistBlend(H, 1, delta[1], u, v, order);
    qtAddTwistBlend(H, 2, delta[2], u, v, order);
    return H;
}

// Position and derivatives of P = X / w from the homogeneous H (quotient rule), up to `order`
// (0, 1 or 2; members not computed are 0), and with `normal` (needs order 2, for the
// degenerate-point fallback) the unit geometric normal of a surface: at a degenerate point
// (du x dv ~ 0, e.g. a collapsed corner) the first non-zero term of the expansion of du x dv
// along the domain diagonal, as on the CPU. Curves and normal = false: s.normal = 0.
QtSample qtQuotient(uint patchType, QtHomogeneous H, int order, bool normal) {
    QtSample s;
    s.du = s.dv = s.duu = s.duv = s.dvv = s.normal = vec3(0.0);
    float iw = 1.0 / H.h.w;
    s.position = H.h.xyz * iw;
    if (order >= 1) {
        s.du = (H.hu.xyz - s.position * H.hu.w) * iw;
        s.dv = (H.hv.xyz - s.position * H.hv.w) * iw;
    }
    if (order >= 2) {
        s.duu = (H.huu.xyz - 2.0 * s.du * H.hu.w - s.position * H.huu.w) * iw;
        s.duv = (H.huv.xyz - s.du * H.hv.w - s.dv * H.hu.w - s.position * H.huv.w) * iw;
        s.dvv = (H.hvv.xyz - 2.0 * s.dv * H.hv.w - s.position * H.hvv.w) * iw;
    }
    if (normal && order >= 2 && patchType != QUINTESS_PATCH_BB_CURVE) {
        vec3 n = cross(s.du, s.dv);
        float scale = dot(s.du, s.du) + dot(s.dv, s.dv);
        if (dot(n, n) <= float(QUINTESS_DEGENERATE_NORMAL_EPS) * scale * scale)
            n = cross(s.duu, s.dv) + cross(s.du, s.duv) + cross(s.duv, s.dv) + cross(s.du, s.dvv);
        float len = length(n);
        s.normal = len > 0.0 ? n / len : vec3(0.0);
    }
    return s;
}

// Position, first and second derivatives and the unit geometric normal (qtQuotient).
// Gregory triangles share the quintic's code (one copy of it in a stage that takes any type:
// lavapipe's compile time grows with each).
QtSample qtEvaluate(uint patchType, vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], float u, float v) {
    QtHomogeneous H;
    bool gregory = patchType == QUINTESS_PATCH_GREGORY_TRIANGLE;
    vec4 delta[3];
    if (gregory) qtSplitGregory(cp, delta);
    if (patchType == QUINTESS_PATCH_QUINTIC_TRIANGLE || gregory) H = qtEvalQuinticTriangle(cp, u, v, 2);
    else if (patchType == QUINTESS_PATCH_BB_SURFACE) H = qtEvalBBSurface(cp, u, v, 2);
    else H = qtEvalBBCurve(cp, u);
    if (gregory) H = qtAddTwistBlends(H, delta, u, v, 2);
    return qtQuotient(patchType, H, 2, true);
}

// ---- Unrolled evaluation (the compute evaluator's kernels) -----------------------------------
// The same polynomials as above, written out so that every index into `cp` is a constant and the
// amount of work is chosen by `order` (pass a constant, e.g. a specialization constant, and the
// unused parts fold away): 0 = H only, 1 = also the first partials, 2 = also the second partials;
// members that are not computed are 0. The loops above have bounds that only become constant
// after inlining, and the private arrays they index dynamically end up in memory on CPU
// implementations (lavapipe: several times slower), so the compute evaluator uses these.
// The quintic sums are the Bernstein forms of the loops above, term by term in the same order
// (multinomial coefficient times the monomial, w = 1 - u - v), as fma chains (one rounding per
// term; CPU implementations do not fuse a * b + c by themselves).

QtHomogeneous qtEvalQuinticTriangleUnrolled(vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], float u, float v, int order) {
    float w = 1.0 - u - v;
    float w1 = w, w2 = w * w, w3 = w2 * w, w4 = w2 * w2, w5 = w4 * w;
    float u1 = u, u2 = u * u, u3 = u2 * u, u4 = u2 * u2, u5 = u4 * u;
    float v1 = v, v2 = v * v, v3 = v2 * v, v4 = v2 * v2, v5 = v4 * v;
    QtHomogeneous r;
    r.h = r.hu = r.hv = r.huu = r.huv = r.hvv = vec4(0.0);
    r.h = fma(vec4(w5), cp[0], vec4(0.0));
    r.h = fma(vec4(5.0 * w4 * u1), cp[1], r.h);
    r.h = fma(vec4(10.0 * w3 * u2), cp[2], r.h);
    r.h = fma(vec4(10.0 * w2 * u3), cp[3], r.h);
    r.h = fma(vec4(5.0 * w1 * u4), cp[4], r.h);
    r.h = fma(vec4(u5), cp[5], r.h);
    r.h = fma(vec4(5.0 * w4 * v1), cp[6], r.h);
    r.h = fma(vec4(20.0 * w3 * u1 * v1), cp[7], r.h);
    r.h = fma(vec4(30.0 * w2 * u2 * v1), cp[8], r.h);
    r.h = fma(vec4(20.0 * w1 * u3 * v1), cp[9], r.h);
    r.h = fma(vec4(5.0 * u4 * v1), cp[10], r.h);
    r.h = fma(vec4(10.0 * w3 * v2), cp[11], r.h);
    r.h = fma(vec4(30.0 * w2 * u1 * v2), cp[12], r.h);
    r.h = fma(vec4(30.0 * w1 * u2 * v2), cp[13], r.h);
    r.h = fma(vec4(10.0 * u3 * v2), cp[14], r.h);
    r.h = fma(vec4(10.0 * w2 * v3), cp[15], r.h);
    r.h = fma(vec4(20.0 * w1 * u1 * v3), cp[16], r.h);
    r.h = fma(vec4(10.0 * u2 * v3), cp[17], r.h);
    r.h = fma(vec4(5.0 * w1 * v4), cp[18], r.h);
    r.h = fma(vec4(5.0 * u1 * v4), cp[19], r.h);
    r.h = fma(vec4(v5), cp[20], r.h);
    if (order >= 1) {
        r.hu = fma(vec4(w4), (cp[1] - cp[0]), vec4(0.0));
        r.hu = fma(vec4(4.0 * w3 * u1), (cp[2] - cp[1]), r.hu);
        r.hu = fma(vec4(6.0 * w2 * u2), (cp[3] - cp[2]), r.hu);
        r.hu = fma(vec4(4.0 * w1 * u3), (cp[4] - cp[3]), r.hu);
        r.hu = fma(vec4(u4), (cp[5] - cp[4]), r.hu);
        r.hu = fma(vec4(4.0 * w3 * v1), (cp[7] - cp[6]), r.hu);
        r.hu = fma(vec4(12.0 * w2 * u1 * v1), (cp[8] - cp[7]), r.hu);
        r.hu = fma(vec4(12.0 * w1 * u2 * v1), (cp[9] - cp[8]), r.hu);
        r.hu = fma(vec4(4.0 * u3 * v1), (cp[10] - cp[9]), r.hu);
        r.hu = fma(vec4(6.0 * w2 * v2), (cp[12] - cp[11]), r.hu);
        r.hu = fma(vec4(12.0 * w1 * u1 * v2), (cp[13] - cp[12]), r.hu);
        r.hu = fma(vec4(6.0 * u2 * v2), (cp[14] - cp[13]), r.hu);
        r.hu = fma(vec4(4.0 * w1 * v3), (cp[16] - cp[15]), r.hu);
        r.hu = fma(vec4(4.0 * u1 * v3), (cp[17] - cp[16]), r.hu);
        r.hu = fma(vec4(v4), (cp[19] - cp[18]), r.hu);
        r.hv = fma(vec4(w4), (cp[6] - cp[0]), vec4(0.0));
        r.hv = fma(vec4(4.0 * w3 * u1), (cp[7] - cp[1]), r.hv);
        r.hv = fma(vec4(6.0 * w2 * u2), (cp[8] - cp[2]), r.hv);
        r.hv = fma(vec4(4.0 * w1 * u3), (cp[9] - cp[3]), r.hv);
        r.hv = fma(vec4(u4), (cp[10] - cp[4]), r.hv);
        r.hv = fma(vec4(4.0 * w3 * v1), (cp[11] - cp[6]), r.hv);
        r.hv = fma(vec4(12.0 * w2 * u1 * v1), (cp[12] - cp[7]), r.hv);
        r.hv = fma(vec4(12.0 * w1 * u2 * v1), (cp[13] - cp[8]), r.hv);
        r.hv = fma(vec4(4.0 * u3 * v1), (cp[14] - cp[9]), r.hv);
        r.hv = fma(vec4(6.0 * w2 * v2), (cp[15] - cp[11]), r.hv);
        r.hv = fma(vec4(12.0 * w1 * u1 * v2), (cp[16] - cp[12]), r.hv);
        r.hv = fma(vec4(6.0 * u2 * v2), (cp[17] - cp[13]), r.hv);
        r.hv = fma(vec4(4.0 * w1 * v3), (cp[18] - cp[15]), r.hv);
        r.hv = fma(vec4(4.0 * u1 * v3), (cp[19] - cp[16]), r.hv);
        r.hv = fma(vec4(v4), (cp[20] - cp[18]), r.hv);
        r.hu *= 5.0;
        r.hv *= 5.0;
    }
    if (order >= 2) {
        r.huu = fma(vec4(w3), (cp[2] - 2.0 * cp[1] + cp[0]), vec4(0.0));
        r.huu = fma(vec4(3.0 * w2 * u1), (cp[3] - 2.0 * cp[2] + cp[1]), r.huu);
        r.huu = fma(vec4(3.0 * w1 * u2), (cp[4] - 2.0 * cp[3] + cp[2]), r.huu);
        r.huu = fma(vec4(u3), (cp[5] - 2.0 * cp[4] + cp[3]), r.huu);
        r.huu = fma(vec4(3.0 * w2 * v1), (cp[8] - 2.0 * cp[7] + cp[6]), r.huu);
        r.huu = fma(vec4(6.0 * w1 * u1 * v1), (cp[9] - 2.0 * cp[8] + cp[7]), r.huu);
        r.huu = fma(vec4(3.0 * u2 * v1), (cp[10] - 2.0 * cp[9] + cp[8]), r.huu);
        r.huu = fma(vec4(3.0 * w1 * v2), (cp[13] - 2.0 * cp[12] + cp[11]), r.huu);
        r.huu = fma(vec4(3.0 * u1 * v2), (cp[14] - 2.0 * cp[13] + cp[12]), r.huu);
        r.huu = fma(vec4(v3), (cp[17] - 2.0 * cp[16] + cp[15]), r.huu);
        r.huv = fma(vec4(w3), (cp[7] - cp[1] - cp[6] + cp[0]), vec4(0.0));
        r.huv = fma(vec4(3.0 * w2 * u1), (cp[8] - cp[2] - cp[7] + cp[1]), r.huv);
        r.huv = fma(vec4(3.0 * w1 * u2), (cp[9] - cp[3] - cp[8] + cp[2]), r.huv);
        r.huv = fma(vec4(u3), (cp[10] - cp[4] - cp[9] + cp[3]), r.huv);
        r.huv = fma(vec4(3.0 * w2 * v1), (cp[12] - cp[7] - cp[11] + cp[6]), r.huv);
        r.huv = fma(vec4(6.0 * w1 * u1 * v1), (cp[13] - cp[8] - cp[12] + cp[7]), r.huv);
        r.huv = fma(vec4(3.0 * u2 * v1), (cp[14] - cp[9] - cp[13] + cp[8]), r.huv);
        r.huv = fma(vec4(3.0 * w1 * v2), (cp[16] - cp[12] - cp[15] + cp[11]), r.huv);
        r.huv = fma(vec4(3.0 * u1 * v2), (cp[17] - cp[13] - cp[16] + cp[12]), r.huv);
        r.huv = fma(vec4(v3), (cp[19] - cp[16] - cp[18] + cp[15]), r.huv);
        r.hvv = fma(vec4(w3), (cp[11] - 2.0 * cp[6] + cp[0]), vec4(0.0));
        r.hvv = fma(vec4(3.0 * w2 * u1), (cp[12] - 2.0 * cp[7] + cp[1]), r.hvv);
        r.hvv = fma(vec4(3.0 * w1 * u2), (cp[13] - 2.0 * cp[8] + cp[2]), r.hvv);
        r.hvv = fma(vec4(u3), (cp[14] - 2.0 * cp[9] + cp[3]), r.hvv);
        r.hvv = fma(vec4(3.0 * w2 * v1), (cp[15] - 2.0 * cp[11] + cp[6]), r.hvv);
        r.hvv = fma(vec4(6.0 * w1 * u1 * v1), (cp[16] - 2.0 * cp[12] + cp[7]), r.hvv);
        r.hvv = fma(vec4(3.0 * u2 * v1), (cp[17] - 2.0 * cp[13] + cp[8]), r.hvv);
        r.hvv = fma(vec4(3.0 * w1 * v2), (cp[18] - 2.0 * cp[15] + cp[11]), r.hvv);
        r.hvv = fma(vec4(3.0 * u1 * v2), (cp[19] - 2.0 * cp[16] + cp[12]), r.hvv);
        r.hvv = fma(vec4(v3), (cp[20] - 2.0 * cp[18] + cp[15]), r.hvv);
        r.huu *= 20.0;
        r.huv *= 20.0;
        r.hvv *= 20.0;
    }
    return r;
}

// qtBBBasis as vector Horner schemes (component i = BB_i), the same operations per component.
void qtBBBasisUnrolled(float t, int order, out vec4 value, out vec4 d1, out vec4 d2) {
    const vec4 c0 = vec4(0.0, 1.0, 0.0, 0.0), c1 = vec4(-0.5, 0.0, 0.5, 0.0),
               c2 = vec4(0.5, -1.0, 0.5, 0.0), c3 = vec4(1.5, -4.5, 4.5, -1.5),
               c4 = vec4(-2.5, 7.5, -7.5, 2.5), c5 = vec4(1.0, -3.0, 3.0, -1.0);
    value = ((((c5 * t + c4) * t + c3) * t + c2) * t + c1) * t + c0;
    d1 = d2 = vec4(0.0);
    if (order >= 1) d1 = (((5.0 * c5 * t + 4.0 * c4) * t + 3.0 * c3) * t + 2.0 * c2) * t + c1;
    if (order >= 2) d2 = ((20.0 * c5 * t + 12.0 * c4) * t + 6.0 * c3) * t + 2.0 * c2;
}

QtHomogeneous qtEvalBBSurfaceUnrolled(vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], float u, float v, int order) {
    vec4 bu, bu1, bu2, bv, bv1, bv2;
    qtBBBasisUnrolled(u, order, bu, bu1, bu2);
    qtBBBasisUnrolled(v, order, bv, bv1, bv2);
    QtHomogeneous r;
    r.h = r.hu = r.hv = r.huu = r.huv = r.hvv = vec4(0.0);
#define QUINTESS_BB_ROW(row)                                                                            \
    {                                                                                             \
        vec4 q0 = cp[4 * row], q1 = cp[4 * row + 1], q2 = cp[4 * row + 2], q3 = cp[4 * row + 3];  \
        vec4 s = bu.x * q0 + bu.y * q1 + bu.z * q2 + bu.w * q3;                                   \
        r.h += bv[row] * s;                                                                       \
        if (order >= 1) {                                                                         \
            vec4 su = bu1.x * q0 + bu1.y * q1 + bu1.z * q2 + bu1.w * q3;                          \
            r.hu += bv[row] * su;                                                                 \
            r.hv += bv1[row] * s;                                                                 \
            if (order >= 2) {                                                                     \
                vec4 suu = bu2.x * q0 + bu2.y * q1 + bu2.z * q2 + bu2.w * q3;                     \
                r.huu += bv[row] * suu;                                                           \
                r.huv += bv1[row] * su;                                                           \
                r.hvv += bv2[row] * s;                                                            \
            }                                                                                     \
        }                                                                                         \
    }
    QUINTESS_BB_ROW(0) QUINTESS_BB_ROW(1) QUINTESS_BB_ROW(2) QUINTESS_BB_ROW(3)
#undef QUINTESS_BB_ROW
    return r;
}

QtHomogeneous qtEvalBBCurveUnrolled(vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], float t, int order) {
    vec4 b, b1, b2;
    qtBBBasisUnrolled(t, order, b, b1, b2);
    QtHomogeneous r;
    r.h = r.hu = r.hv = r.huu = r.huv = r.hvv = vec4(0.0);
    r.h = b.x * cp[0] + b.y * cp[1] + b.z * cp[2] + b.w * cp[3];
    if (order >= 1) r.hu = b1.x * cp[0] + b1.y * cp[1] + b1.z * cp[2] + b1.w * cp[3];
    if (order >= 2) r.huu = b2.x * cp[0] + b2.y * cp[1] + b2.z * cp[2] + b2.w * cp[3];
    return r;
}

// qtEvaluate with the work chosen by `order` (as above; the normal needs order 2) and `normal`
// (false: s.normal = 0). Members not computed are 0.
QtSample qtEvaluateUnrolled(uint patchType, vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], float u, float v, int order,
                            bool normal) {
    QtHomogeneous H;
    bool gregory = patchType == QUINTESS_PATCH_GREGORY_TRIANGLE;
    vec4 delta[3];
    if (gregory) qtSplitGregory(cp, delta);
    if (patchType == QUINTESS_PATCH_QUINTIC_TRIANGLE || gregory) H = qtEvalQuinticTriangleUnrolled(cp, u, v, order);
    else if (patchType == QUINTESS_PATCH_BB_SURFACE) H = qtEvalBBSurfaceUnrolled(cp, u, v, order);
    else H = qtEvalBBCurveUnrolled(cp, u, order);
    if (gregory) H = qtAddTwistBlends(H, delta, u, v, order);
    return qtQuotient(patchType, H, order, normal);
}

#endif // QUINTESS_EVAL_GLSL
