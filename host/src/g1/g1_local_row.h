// The two formulas of the local construction that every implementation must share (the GLSL
// compute construction, shaders/quintess_pose_row.glsl, evaluates them in float).
#pragma once

#include <glm/glm.hpp>

namespace quintess::g1 {

/// The boundary curve of an edge from a to b with quintic end tangents ta = c1 - c0 and
/// tb = c4 - c5: the cubic Hermite curve a, a + 5/3 ta, b + 5/3 tb, b elevated to degree 5.
/// Writes c1..c4.
inline void hermiteCurve(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& ta,
                         const glm::dvec3& tb, glm::dvec3 out[4]) {
    const glm::dvec3 p1 = a + (5.0 / 3.0) * ta, p2 = b + (5.0 / 3.0) * tb;
    out[0] = a + ta;
    out[1] = (a + 6.0 * p1 + 3.0 * p2) / 10.0;
    out[2] = (3.0 * p1 + 6.0 * p2 + b) / 10.0;
    out[3] = b + tb;
}

/// The row next to a patch edge from corner a to corner b (the points with barycentric index 1
/// at the third corner c): r1 (the twist at a that this edge owns), r2 (the middle point), r3
/// (the twist at b that this edge owns).
///
/// The cross-boundary derivative towards c, a(s) = 5 sum B^4_m(s) (r_m - c_m), is built as
/// a(s) = p(s) e(s) + q(s) d(s): e the tangent of the (cubic) boundary curve, d(s) the linear
/// blend of the unit directions na x e(0) and nb x e(1), p and q linear, their end values taken
/// from the fixed cross tangents at a and b (towardsA - a and towardsB - b, which lie in the
/// corners' tangent planes). The patch on the other side builds its own a*(s) in the same span
/// {e(s), d(s)} (its d is exactly -d: the formulas are symmetric), so the two tangent planes agree
/// along the whole edge: G1 without any scalar functions to divide by.
/// c: the quintic boundary curve c0 (= a) .. c5 (= b).
inline void gregoryRow(const glm::dvec3 c[6], const glm::dvec3& towardsA, const glm::dvec3& towardsB,
                       const glm::dvec3& na, const glm::dvec3& nb, glm::dvec3 row[3]) {
    // the cubic's control points and its derivative's (degree 2) Bernstein coefficients
    const glm::dvec3 q1 = c[0] + (5.0 / 3.0) * (c[1] - c[0]);
    const glm::dvec3 q2 = c[5] + (5.0 / 3.0) * (c[4] - c[5]);
    const glm::dvec3 E0 = 3.0 * (q1 - c[0]), E1 = 3.0 * (q2 - q1), E2 = 3.0 * (c[5] - q2);
    // cross tangents at the ends: a(0) = 5 (r0 - c0), a(1) = 5 (r4 - c4)
    const glm::dvec3 A0 = 5.0 * (towardsA - c[0]), A1 = 5.0 * (towardsB - c[4]);
    const glm::dvec3 d0 = glm::normalize(glm::cross(na, E0)), d1 = glm::normalize(glm::cross(nb, E2));
    const double p0 = glm::dot(A0, E0) / glm::dot(E0, E0), p1 = glm::dot(A1, E2) / glm::dot(E2, E2);
    const double k0 = glm::dot(A0, d0), k1 = glm::dot(A1, d1);
    // p e (degree 3) and q d (degree 2), elevated to degree 4: a_1, a_2, a_3
    const glm::dvec3 pe1 = (2.0 * p0 * E1 + p1 * E0) / 3.0, pe2 = (p0 * E2 + 2.0 * p1 * E1) / 3.0;
    const glm::dvec3 pe0 = p0 * E0, pe3 = p1 * E2;
    const glm::dvec3 qd0 = k0 * d0, qd1 = 0.5 * (k0 * d1 + k1 * d0), qd2 = k1 * d1;
    const glm::dvec3 a1 = 0.25 * pe0 + 0.75 * pe1 + 0.5 * qd0 + 0.5 * qd1;
    const glm::dvec3 a2 = 0.5 * pe1 + 0.5 * pe2 + (qd0 + 4.0 * qd1 + qd2) / 6.0;
    const glm::dvec3 a3 = 0.75 * pe2 + 0.25 * pe3 + 0.5 * qd1 + 0.5 * qd2;
    row[0] = c[1] + 0.2 * a1;
    row[1] = c[2] + 0.2 * a2;
    row[2] = c[3] + 0.2 * a3;
}

} // namespace quintess::g1
