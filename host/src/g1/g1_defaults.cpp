// Default control points: a degree-elevated cubic patch per triangle (PN triangles' layout,
// Vlachos et al. 2001, with our tangent rule).
//
// The cubic has the corners, the edge points a + (5/3) t (t = the quintic tangent vector, so that
// after elevation the quintic tangent point is exactly a + t) and PN's centre E + (E - V)/2
// (E: mean of the six edge points, V: mean of the corners). Degree elevation 3 -> 5 gives all 21
// points: the boundary curves are the elevated cubic Hermite curves (used as they are on boundary
// and crease edges: no G1 condition there), and the inner points are the starting values and the
// pull targets of the G1 solve. The surface is C0 but not G1; g1_solve.cpp makes the smallest
// change that is.
#include "g1_internal.h"

namespace quintess::g1 {

namespace {

constexpr double kFactorial[6] = {1, 1, 2, 6, 24, 120};

double multinomial(int n, int a, int b, int c) {
    return kFactorial[n] / (kFactorial[a] * kFactorial[b] * kFactorial[c]);
}

} // namespace

std::vector<glm::dvec3> defaultPoints(const TriangleMesh& mesh, const MeshTopology& topo,
                                      const Layout& layout, const Tangents& tangents) {
    (void)topo;
    std::vector<glm::dvec3> pts(layout.pointCount(), glm::dvec3(0.0));
    for (uint32_t v = 0; v < layout.vertexCount; ++v) pts[v] = mesh.positions[v];
    for (uint32_t e = 0; e < layout.edgeCount; ++e) {
        const uint32_t h = layout.canonical[e];
        const glm::dvec3 a = mesh.positions[halfedgeOrigin(mesh, h)];
        const glm::dvec3 b = mesh.positions[halfedgeTarget(mesh, h)];
        const glm::dvec3 ta = tangents.atEnd[2 * e], tb = tangents.atEnd[2 * e + 1];
        const glm::dvec3 p1 = a + (5.0 / 3.0) * ta, p2 = b + (5.0 / 3.0) * tb;
        const uint32_t base = layout.edgeBase(e);
        pts[base + 0] = a + ta;
        pts[base + 1] = (a + 6.0 * p1 + 3.0 * p2) / 10.0;
        pts[base + 2] = (3.0 * p1 + 6.0 * p2 + b) / 10.0;
        pts[base + 3] = b + tb;
    }
    const auto& bary = patchBary();
    for (uint32_t t = 0; t < layout.faceCount; ++t) {
        // cubic control points by barycentric index (n0, n1, n2), n0+n1+n2 = 3
        glm::dvec3 cubic[4][4];
        const auto& tri = mesh.triangles[t];
        glm::dvec3 edgeSum(0.0), cornerSum(0.0);
        for (int c = 0; c < 3; ++c) {
            int n[3] = {0, 0, 0};
            n[c] = 3;
            cubic[n[1]][n[2]] = mesh.positions[tri[c]];
            cornerSum += mesh.positions[tri[c]];
        }
        for (int e = 0; e < 3; ++e) {
            const uint32_t h = 3 * t + e;
            const glm::dvec3 a = mesh.positions[tri[e]], b = mesh.positions[tri[(e + 1) % 3]];
            const glm::dvec3 ta = pts[layout.edgePoint(h, 1)] - a;
            const glm::dvec3 tb = pts[layout.edgePoint(h, 4)] - b;
            int n[3] = {0, 0, 0};
            n[e] = 2;
            n[(e + 1) % 3] = 1;
            cubic[n[1]][n[2]] = a + (5.0 / 3.0) * ta;
            edgeSum += cubic[n[1]][n[2]];
            int m[3] = {0, 0, 0};
            m[e] = 1;
            m[(e + 1) % 3] = 2;
            cubic[m[1]][m[2]] = b + (5.0 / 3.0) * tb;
            edgeSum += cubic[m[1]][m[2]];
        }
        const glm::dvec3 E = edgeSum / 6.0, V = cornerSum / 3.0;
        cubic[1][1] = E + 0.5 * (E - V);
        // elevate: b5_n = sum_{m <= n} C3(m) C2(n - m) / C5(n) b3_m, for the 6 interior points
        for (const Bary& b : bary) {
            if (b.n[0] == 0 || b.n[1] == 0 || b.n[2] == 0) continue;
            glm::dvec3 sum(0.0);
            for (int m1 = 0; m1 <= 3; ++m1)
                for (int m2 = 0; m1 + m2 <= 3; ++m2) {
                    const int m0 = 3 - m1 - m2;
                    const int d0 = b.n[0] - m0, d1 = b.n[1] - m1, d2 = b.n[2] - m2;
                    if (d0 < 0 || d1 < 0 || d2 < 0) continue;
                    sum += multinomial(3, m0, m1, m2) * multinomial(2, d0, d1, d2) * cubic[m1][m2];
                }
            pts[layout.patchPoint(mesh, t, b.n[0], b.n[1], b.n[2])] =
                sum / multinomial(5, b.n[0], b.n[1], b.n[2]);
        }
    }
    return pts;
}

} // namespace quintess::g1
