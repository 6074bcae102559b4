// quintess — the two formulas of the local G1 construction that every implementation shares
// (host/src/g1/g1_local_row.h, whose comments explain them), in float.
#ifndef QUINTESS_POSE_ROW_GLSL
#define QUINTESS_POSE_ROW_GLSL

// In float, a sum of absolute positions rounds at the positions' magnitude, which on a small
// patch far from the origin is many times the construction's own error: both formulas are
// evaluated on the Hermite data (d = b - a and the end tangents), relative to a, and the callers
// add a once. The results are the same polynomials; the CPU's c_m - c_0 are ta, and so on.

// The boundary curve from a to b (d = b - a) with quintic end tangents ta = c1 - c0 and
// tb = c4 - c5: the cubic Hermite curve a, a + 5/3 ta, b + 5/3 tb, b elevated to degree 5.
// Writes c1 - a, c2 - a, c3 - a (c4 is b + tb).
void qtHermiteCurve(vec3 d, vec3 ta, vec3 tb, out vec3 offset[3]) {
    offset[0] = ta;
    offset[1] = 0.3 * d + ta + 0.5 * tb;  // (a + 6 p1 + 3 p2) / 10 - a
    offset[2] = 0.7 * d + 0.5 * ta + tb;  // (3 p1 + 6 p2 + b) / 10 - a
}

// The row r1, r2, r3 next to a patch edge from corner a to corner b (its boundary curve given by
// d = b - a, ta and tb as for qtHermiteCurve), from the fixed cross tangents towards the third
// corner, crossA = towardsA - c0 and crossB = towardsB - c4, and the corner normals na, nb.
// Writes r_m - a.
void qtGregoryRow(vec3 d, vec3 ta, vec3 tb, vec3 crossA, vec3 crossB, vec3 na, vec3 nb, out vec3 row[3]) {
    vec3 c[3];
    qtHermiteCurve(d, ta, tb, c);
    // the cubic's derivative (degree 2) Bernstein coefficients: 3 (q1 - c0), 3 (q2 - q1), 3 (c5 - q2)
    vec3 E0 = 5.0 * ta, E1 = 3.0 * d + 5.0 * (tb - ta), E2 = -5.0 * tb;
    vec3 A0 = 5.0 * crossA, A1 = 5.0 * crossB;
    vec3 d0 = normalize(cross(na, E0)), d1 = normalize(cross(nb, E2));
    float p0 = dot(A0, E0) / dot(E0, E0), p1 = dot(A1, E2) / dot(E2, E2);
    float k0 = dot(A0, d0), k1 = dot(A1, d1);
    vec3 pe1 = (2.0 * p0 * E1 + p1 * E0) / 3.0, pe2 = (p0 * E2 + 2.0 * p1 * E1) / 3.0;
    vec3 pe0 = p0 * E0, pe3 = p1 * E2;
    vec3 qd0 = k0 * d0, qd1 = 0.5 * (k0 * d1 + k1 * d0), qd2 = k1 * d1;
    vec3 a1 = 0.25 * pe0 + 0.75 * pe1 + 0.5 * qd0 + 0.5 * qd1;
    vec3 a2 = 0.5 * pe1 + 0.5 * pe2 + (qd0 + 4.0 * qd1 + qd2) / 6.0;
    vec3 a3 = 0.75 * pe2 + 0.25 * pe3 + 0.5 * qd1 + 0.5 * qd2;
    row[0] = c[0] + 0.2 * a1;
    row[1] = c[1] + 0.2 * a2;
    row[2] = c[2] + 0.2 * a3;
}

#endif // QUINTESS_POSE_ROW_GLSL
