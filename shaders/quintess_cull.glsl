// quintess — the back-face test of the control stage for every surface patch type.
// Composable: include after quintess_instances.glsl (qtBackFacingQuintic). docs/RENDERER.md
// ("Culling in the control stage") states the argument; in short:
// For H = (X, w), the homogeneous patch, and E the homogeneous eye ((e, 1), or (d, 0) for an
// orthographic camera, d towards the viewer), g = det[H; H_u; H_v; E] = -w^3 (x_u x x_v) . (e - x)
// (orthographic: -w^3 (x_u x x_v) . d), with x = X / w. Expanded in the Bernstein forms of H,
// H_u and H_v, g is a nonnegative combination of det[b_c; D1_a; D2_b; E] over the homogeneous
// Bernstein points b_c and forward differences D1_a, D2_b. When every weight is positive and
// every such determinant is positive, g > 0 and w > 0 on the whole domain: the patch faces away
// from the eye at every point. Polynomial BB surfaces bound the determinants through a cone of
// the points b_c; rational patches sum them into g's exact Bernstein coefficients (single terms
// take both signs there). Both in a frame centred on the patch and scaled to its size.
#ifndef QUINTESS_CULL_GLSL
#define QUINTESS_CULL_GLSL

// dot(x, qtCross4(a, b, c)) = det[x; a; b; c] (rows).
vec4 qtCross4(vec4 a, vec4 b, vec4 c) {
    return vec4(dot(a.yzw, cross(b.yzw, c.yzw)), -dot(a.xzw, cross(b.xzw, c.xzw)),
                dot(a.xyw, cross(b.xyw, c.xyw)), -dot(a.xyz, cross(b.xyz, c.xyz)));
}

// Moves the n homogeneous points b (weights > 0, else false) and the eye into the frame
// x' = (x - centre) / radius, a map of positive determinant (no determinant changes sign), where
// the determinants below are well scaled. False also when the points coincide.
bool qtCentredFrame(inout vec4 b[36], int n, inout vec4 eye) {
    vec3 centre = vec3(0.0);
    [[dont_unroll]] for (int i = 0; i < n; ++i) {
        if (!(b[i].w > 0.0)) return false;
        centre += b[i].xyz / b[i].w;
    }
    centre /= float(n);
    float radius = 0.0;
    [[dont_unroll]] for (int i = 0; i < n; ++i) radius = max(radius, distance(b[i].xyz / b[i].w, centre));
    if (!(radius > 0.0)) return false;
    const float s = 1.0 / radius;
    [[dont_unroll]] for (int i = 0; i < n; ++i) b[i] = vec4((b[i].xyz - b[i].w * centre) * s, b[i].w);
    eye = vec4((eye.xyz - eye.w * centre) * s, eye.w);
    return true;
}

// A cone bounding the n (centred) points: axis `axis`, sin of the half angle `sinPhi` (widened
// by 1e-3 in cos). False when there is no such cone narrower than 90 degrees.
bool qtPointCone(vec4 b[36], int n, out vec4 axis, out float sinPhi) {
    sinPhi = 1.0;
    vec4 sum = vec4(0.0);
    [[dont_unroll]] for (int i = 0; i < n; ++i) sum += normalize(b[i]);
    axis = normalize(sum);
    float cosPhi = 1.0;
    [[dont_unroll]] for (int i = 0; i < n; ++i) cosPhi = min(cosPhi, dot(axis, normalize(b[i])));
    cosPhi -= 1e-3;
    if (cosPhi <= 0.0) return false;
    sinPhi = sqrt(max(0.0, 1.0 - cosPhi * cosPhi));
    return true;
}

// det[p; d1; d2; eye] > 0 for every p in the cone (axis, sinPhi): K = qtCross4(d1, d2, eye) lies
// within 90 degrees minus the half angle of the axis (with 1e-3 to spare), so the angle between K
// and any p of the cone is below 90 degrees.
bool qtConeSeesPositive(vec4 axis, float sinPhi, vec4 d1, vec4 d2, vec4 eye) {
    vec4 k = qtCross4(d1, d2, eye);
    return dot(axis, k) > length(k) * min(1.0, sinPhi + 1e-3);
}

// det[b; d1; d2; eye]: one term of g.
float qtTerm(vec4 b, vec4 d1, vec4 d2, vec4 eye) { return dot(b, qtCross4(d1, d2, eye)); }

// True when every coefficient of g (with the terms summed into it) is positive with a margin of
// 1e-4 of the sum of the terms' magnitudes, which float rounding of these sums stays far below.
bool qtAllPositive(float g[225], float magnitude[225], int n) {
    [[dont_unroll]] for (int m = 0; m < n; ++m)
        if (!(g[m] > 1e-4 * magnitude[m])) return false;
    return true;
}

// A rational quintic triangle (positive weights): b_c its 21 points, D1_a, D2_b the 15 forward
// differences of the net in u and v (H_u = 5 sum B4_a D1_a, H_v = 5 sum B4_b D2_b). With
// weights that vary, single terms det[b_c; D1_a; D2_b; E] take both signs where g does not, so
// the test takes g's exact Bernstein coefficients of degree 13 instead: the coefficient of
// multi-index m sums, over c + a + b = m, multinomial(5; c) multinomial(4; a) multinomial(4; b)
// times the term (a positive factor 1 / multinomial(13; m) left out). g > 0 on the domain when
// every coefficient is > 0. The corners' coefficients (single terms) are tested first: a patch
// seen at a corner is rejected before the 4,725 terms.
bool qtBackFacingRationalQuintic(vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], vec4 eye) {
    vec4 b[36];
    for (int i = 0; i < 36; ++i) b[i] = i < 21 ? cp[i] : vec4(0.0);
    if (!qtCentredFrame(b, 21, eye)) return false;
    vec4 d1[15], d2[15];
    ivec2 jk4[15], jk5[21];
    float m4[15], m5[21];
    const float factorial[6] = float[6](1.0, 1.0, 2.0, 6.0, 24.0, 120.0);
    int n = 0;
    for (int k = 0; k <= 4; ++k)
        for (int j = 0; j + k <= 4; ++j) {
            vec4 b0 = b[k * (13 - k) / 2 + j];
            d1[n] = b[k * (13 - k) / 2 + j + 1] - b0;
            d2[n] = b[(k + 1) * (12 - k) / 2 + j] - b0;
            jk4[n] = ivec2(j, k);
            m4[n] = 24.0 / (factorial[4 - j - k] * factorial[j] * factorial[k]);
            ++n;
        }
    n = 0;
    for (int k = 0; k <= 5; ++k)
        for (int j = 0; j + k <= 5; ++j) {
            jk5[n] = ivec2(j, k);
            m5[n] = 120.0 / (factorial[5 - j - k] * factorial[j] * factorial[k]);
            ++n;
        }
    // Corners w = 1, u = 1, v = 1: b_0, b_5, b_20 with the differences there.
    if (!(qtTerm(b[0], d1[0], d2[0], eye) > 0.0) || !(qtTerm(b[5], d1[4], d2[4], eye) > 0.0) ||
        !(qtTerm(b[20], d1[14], d2[14], eye) > 0.0))
        return false;
    float g[225], magnitude[225];
    for (int m = 0; m < 225; ++m) g[m] = magnitude[m] = 0.0;
    [[dont_unroll]] for (int a = 0; a < 15; ++a)
        [[dont_unroll]] for (int e = 0; e < 15; ++e) {
            vec4 k = qtCross4(d1[a], d2[e], eye);
            float weight = m4[a] * m4[e];
            ivec2 jk = jk4[a] + jk4[e];
            [[dont_unroll]] for (int c = 0; c < 21; ++c) {
                float t = weight * m5[c] * dot(b[c], k);
                ivec2 m = jk + jk5[c];
                int index = m.y * (29 - m.y) / 2 + m.x; // qtTriangleIndex(13, j, k)
                g[index] += t;
                magnitude[index] += abs(t);
            }
        }
    return qtAllPositive(g, magnitude, 105);
}

// The Bernstein points of a BB curve segment: BB_i(t) = sum_j N[i][j] B5_j(t) (from Fang and
// Zhu's power form, qtBBBasis), so c_j = sum_i N[i][j] q_i.
void qtBBToBernstein(vec4 q0, vec4 q1, vec4 q2, vec4 q3, out vec4 c[6]) {
    c[0] = q1;
    c[1] = q1 + 0.1 * (q2 - q0);
    c[2] = 0.9 * q1 + 0.25 * q2 - 0.15 * q0;
    c[3] = 0.25 * q1 + 0.9 * q2 - 0.15 * q3;
    c[4] = q2 + 0.1 * (q1 - q3);
    c[5] = q2;
}

// A BB surface's 36 Bernstein points as a tensor-product Bezier patch of degree (5, 5), b[6 j + i]
// (i along u): H = sum B5_i(u) B5_j(v) b_ij, H_u = 5 sum B4_i(u) B5_j(v) (b_i+1,j - b_ij), H_v alike.
void qtBBBernsteinPoints(vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], out vec4 b[36]) {
    vec4 rows[24]; // each row of 4 along u as 6 Bernstein points
    for (int r = 0; r < 4; ++r) {
        vec4 c[6];
        qtBBToBernstein(cp[4 * r], cp[4 * r + 1], cp[4 * r + 2], cp[4 * r + 3], c);
        for (int i = 0; i < 6; ++i) rows[6 * r + i] = c[i];
    }
    for (int i = 0; i < 6; ++i) {
        vec4 c[6];
        qtBBToBernstein(rows[i], rows[6 + i], rows[12 + i], rows[18 + i], c);
        for (int j = 0; j < 6; ++j) b[6 * j + i] = c[j];
    }
}

// A polynomial BB surface (every weight equal): every term det[b_c; D_u a; D_v b; E] is
// bounded through the cone of the points (qtConeSeesPositive): 900 tests, no sums.
bool qtBackFacingPolynomialBBSurface(vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], vec4 eye) {
    vec4 b[36];
    qtBBBernsteinPoints(cp, b);
    vec4 axis;
    float sinPhi;
    if (!qtCentredFrame(b, 36, eye) || !qtPointCone(b, 36, axis, sinPhi)) return false;
    [[dont_unroll]] for (int a = 0; a < 30; ++a) {
        int ia = a % 5, ja = a / 5; // D_u at (ia, ja): i in 0..4, j in 0..5
        vec4 du = b[6 * ja + ia + 1] - b[6 * ja + ia];
        [[dont_unroll]] for (int c = 0; c < 30; ++c) {
            int ic = c % 6, jc = c / 6; // D_v at (ic, jc): i in 0..5, j in 0..4
            if (!qtConeSeesPositive(axis, sinPhi, du, b[6 * (jc + 1) + ic] - b[6 * jc + ic], eye)) return false;
        }
    }
    return true;
}

// A rational BB surface (positive Bernstein weights): g's exact Bernstein coefficients of degree
// (14, 14), as for the rational quintic, from the 32,400 terms; corners first.
bool qtBackFacingRationalBBSurface(vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], vec4 eye) {
    vec4 b[36];
    qtBBBernsteinPoints(cp, b);
    if (!qtCentredFrame(b, 36, eye)) return false;
    const float c4[5] = float[5](1.0, 4.0, 6.0, 4.0, 1.0);
    const float c5[6] = float[6](1.0, 5.0, 10.0, 10.0, 5.0, 1.0);
    // Corners (u, v) = (0, 0), (1, 0), (0, 1), (1, 1).
    if (!(qtTerm(b[0], b[1] - b[0], b[6] - b[0], eye) > 0.0) ||
        !(qtTerm(b[5], b[5] - b[4], b[11] - b[5], eye) > 0.0) ||
        !(qtTerm(b[30], b[31] - b[30], b[30] - b[24], eye) > 0.0) ||
        !(qtTerm(b[35], b[35] - b[34], b[35] - b[29], eye) > 0.0))
        return false;
    float g[225], magnitude[225];
    for (int m = 0; m < 225; ++m) g[m] = magnitude[m] = 0.0;
    [[dont_unroll]] for (int a = 0; a < 30; ++a) {
        int ia = a % 5, ja = a / 5; // D_u at (ia, ja): i in 0..4, j in 0..5
        vec4 du = b[6 * ja + ia + 1] - b[6 * ja + ia];
        [[dont_unroll]] for (int e = 0; e < 30; ++e) {
            int ie = e % 6, je = e / 6; // D_v at (ie, je): i in 0..5, j in 0..4
            vec4 k = qtCross4(du, b[6 * (je + 1) + ie] - b[6 * je + ie], eye);
            float weight = c4[ia] * c5[ja] * c5[ie] * c4[je];
            [[dont_unroll]] for (int c = 0; c < 36; ++c) {
                int ic = c % 6, jc = c / 6;
                float t = weight * c5[ic] * c5[jc] * dot(b[c], k);
                int index = 15 * (jc + ja + je) + ic + ia + ie;
                g[index] += t;
                magnitude[index] += abs(t);
            }
        }
    }
    return qtAllPositive(g, magnitude, 225);
}

// The control stage's back-face test (true: cull). Polynomial quintics keep the cone of normals
// (qtBackFacingQuintic, tighter for a near eye); Gregory triangles are never culled: the
// derivative of their rational twist blend has no sign, so no nonnegative combination bounds it.
bool qtBackFacing(uint patchType, vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], vec4 eye) {
    if (patchType == QUINTESS_PATCH_QUINTIC_TRIANGLE) {
        bool polynomial = true;
        for (int i = 1; i < 21; ++i) polynomial = polynomial && cp[i].w == cp[0].w;
        return polynomial ? qtBackFacingQuintic(cp, eye) : qtBackFacingRationalQuintic(cp, eye);
    }
    if (patchType == QUINTESS_PATCH_BB_SURFACE) {
        bool polynomial = true;
        for (int i = 1; i < 16; ++i) polynomial = polynomial && cp[i].w == cp[0].w;
        return polynomial ? qtBackFacingPolynomialBBSurface(cp, eye) : qtBackFacingRationalBBSurface(cp, eye);
    }
    return false;
}

#endif // QUINTESS_CULL_GLSL
