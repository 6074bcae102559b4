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
// take both signs there); Gregory triangles first become polynomial (qtBackFacingGregory). All
// in a frame centred on the patch and scaled to its size.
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

// A Gregory triangle (positive weights). Its blend g_c = 10 l0^3 l1 l2 (l1 - l2) / (l1 + l2) is
// rational, but D = (u + v)(v + w)(w + u) clears every denominator: H' = D H is a polynomial
// triangle of degree 8 (D times the quintic with mean twists, plus D g_c times T_out - T_in,
// whose Bernstein coefficients are the constants below), and det[H'; H'_u; H'_v; E] = D^3 g.
// D > 0 inside the domain, so g > 0 there when every coefficient of D^3 g (degree 22, from
// 45 x 36 x 36 terms) is positive, except those within 3 of a corner, which D^3 makes exactly 0
// (skipped). At the corners the blends vanish to second order: g there is the quintic's corner
// term, tested first.
bool qtBackFacingGregory(vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], vec4 eye) {
    for (int i = 0; i < 24; ++i)
        if (!(cp[i].w > 0.0)) return false;
    if (!(qtTerm(cp[0], cp[1] - cp[0], cp[6] - cp[0], eye) > 0.0) ||
        !(qtTerm(cp[5], cp[5] - cp[4], cp[10] - cp[4], eye) > 0.0) ||
        !(qtTerm(cp[20], cp[19] - cp[18], cp[20] - cp[18], eye) > 0.0))
        return false;
    // The twist copies: their means in the quintic, their differences (weight 0) in the blends.
    vec4 delta[3] = vec4[3](cp[7] - cp[21], cp[9] - cp[22], cp[16] - cp[23]);
    if (delta[0].w != 0.0 || delta[1].w != 0.0 || delta[2].w != 0.0) return false;
    cp[7] = 0.5 * (cp[7] + cp[21]);
    cp[9] = 0.5 * (cp[9] + cp[22]);
    cp[16] = 0.5 * (cp[16] + cp[23]);
    const float factorial[9] = float[9](1.0, 1.0, 2.0, 6.0, 24.0, 120.0, 720.0, 5040.0, 40320.0);
    const float dBernstein[10] = float[10](0.0, 1.0 / 3.0, 1.0 / 3.0, 0.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0,
                                           1.0 / 3.0, 1.0 / 3.0, 0.0);
    vec4 h[45]; // H' in qtTriangleIndex(8, j, k) order
    for (int i = 0; i < 45; ++i) h[i] = vec4(0.0);
    for (int ka = 0; ka <= 3; ++ka)
        for (int ja = 0; ja + ka <= 3; ++ja) {
            float da = dBernstein[ka * (9 - ka) / 2 + ja] * 6.0 / (factorial[3 - ja - ka] * factorial[ja] * factorial[ka]);
            if (da == 0.0) continue;
            for (int kb = 0; kb <= 5; ++kb)
                for (int jb = 0; jb + kb <= 5; ++jb) {
                    int j = ja + jb, k = ka + kb;
                    float w = da * 120.0 / (factorial[5 - jb - kb] * factorial[jb] * factorial[kb]) *
                              (factorial[8 - j - k] * factorial[j] * factorial[k]) / 40320.0;
                    h[k * (19 - k) / 2 + j] += w * cp[kb * (13 - kb) / 2 + jb];
                }
        }
    const float a = 5.0 / 84.0, b = 1.0 / 28.0, c = 1.0 / 56.0;
    h[11] += a * delta[0]; h[12] += b * delta[0]; h[18] -= a * delta[0];
    h[20] += c * delta[0]; h[25] -= b * delta[0]; h[26] -= c * delta[0];
    h[13] -= b * delta[1]; h[14] -= a * delta[1]; h[20] -= c * delta[1];
    h[22] += a * delta[1]; h[27] += c * delta[1]; h[28] += b * delta[1];
    h[26] += c * delta[2]; h[27] -= c * delta[2]; h[31] += b * delta[2];
    h[33] -= b * delta[2]; h[36] += a * delta[2]; h[37] -= a * delta[2];
    // The centred frame from the points of positive weight (the corners of H' are 0).
    vec3 centre = vec3(0.0);
    float count = 0.0;
    for (int i = 0; i < 45; ++i)
        if (h[i].w > 0.0) {
            centre += h[i].xyz / h[i].w;
            count += 1.0;
        }
    centre /= count;
    float radius = 0.0;
    for (int i = 0; i < 45; ++i)
        if (h[i].w > 0.0) radius = max(radius, distance(h[i].xyz / h[i].w, centre));
    if (!(radius > 0.0)) return false;
    const float scale = 1.0 / radius;
    for (int i = 0; i < 45; ++i) h[i] = vec4((h[i].xyz - h[i].w * centre) * scale, h[i].w);
    eye = vec4((eye.xyz - eye.w * centre) * scale, eye.w);
    vec4 d1[36], d2[36];
    ivec2 jk7[36], jk8[45];
    float m7[36], m8[45];
    int n = 0;
    for (int k = 0; k <= 7; ++k)
        for (int j = 0; j + k <= 7; ++j) {
            vec4 b0 = h[k * (19 - k) / 2 + j];
            d1[n] = h[k * (19 - k) / 2 + j + 1] - b0;
            d2[n] = h[(k + 1) * (18 - k) / 2 + j] - b0;
            jk7[n] = ivec2(j, k);
            m7[n] = 5040.0 / (factorial[7 - j - k] * factorial[j] * factorial[k]);
            ++n;
        }
    n = 0;
    for (int k = 0; k <= 8; ++k)
        for (int j = 0; j + k <= 8; ++j) {
            jk8[n] = ivec2(j, k);
            m8[n] = 40320.0 / (factorial[8 - j - k] * factorial[j] * factorial[k]);
            ++n;
        }
    float g[276], magnitude[276];
    for (int m = 0; m < 276; ++m) g[m] = magnitude[m] = 0.0;
    [[dont_unroll]] for (int p = 0; p < 36; ++p)
        [[dont_unroll]] for (int q = 0; q < 36; ++q) {
            vec4 k = qtCross4(d1[p], d2[q], eye);
            float weight = m7[p] * m7[q];
            ivec2 jk = jk7[p] + jk7[q];
            [[dont_unroll]] for (int r = 0; r < 45; ++r) {
                float t = weight * m8[r] * dot(h[r], k);
                ivec2 m = jk + jk8[r];
                int index = m.y * (47 - m.y) / 2 + m.x; // qtTriangleIndex(22, j, k)
                g[index] += t;
                magnitude[index] += abs(t);
            }
        }
    [[dont_unroll]] for (int k = 0; k <= 22; ++k)
        [[dont_unroll]] for (int j = 0; j + k <= 22; ++j) {
            if (j + k <= 2 || j >= 20 || k >= 20) continue; // within 3 of a corner: 0
            int m = k * (47 - k) / 2 + j;
            if (!(g[m] > 1e-4 * magnitude[m])) return false;
        }
    return true;
}

// The control stage's back-face test (true: cull). Polynomial quintics keep the cone of normals
// (qtBackFacingQuintic, the cheapest); curves are never culled.
bool qtBackFacing(uint patchType, vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], vec4 eye) {
    if (patchType == QUINTESS_PATCH_QUINTIC_TRIANGLE) {
        bool polynomial = true;
        for (int i = 1; i < 21; ++i) polynomial = polynomial && cp[i].w == cp[0].w;
        return polynomial ? qtBackFacingQuintic(cp, eye) : qtBackFacingRationalQuintic(cp, eye);
    }
    if (patchType == QUINTESS_PATCH_GREGORY_TRIANGLE) return qtBackFacingGregory(cp, eye);
    if (patchType == QUINTESS_PATCH_BB_SURFACE) {
        bool polynomial = true;
        for (int i = 1; i < 16; ++i) polynomial = polynomial && cp[i].w == cp[0].w;
        return polynomial ? qtBackFacingPolynomialBBSurface(cp, eye) : qtBackFacingRationalBBSurface(cp, eye);
    }
    return false;
}

#endif // QUINTESS_CULL_GLSL
