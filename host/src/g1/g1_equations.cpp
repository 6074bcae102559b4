// The linear G1 equations of one edge (Jiang, section 3, equations (1-1) and (3-2)).
//
// Along an interior edge, oriented from a to b, with boundary curve c(t) (points c_0..c_5) and
// the two patches' next rows p (in P) and q (in Q), the paper's vectors are
//   a_i = p_i - c_i   (cross-boundary differences in P; the paper's a_i*),
//   e_i = c_{i+1} - c_i,
//   c_i = q_i - c_i   (cross-boundary differences in Q; the paper's a_i),
// each the Bezier coefficients of a degree-4 polynomial. G1 holds iff
//   nu(t) a(t) + mu(t) e(t) + lambda(t) c(t) = 0   with nu, lambda > 0,
// and with scalar functions of degree d (the paper: d = 1) that is a polynomial identity of
// degree 4 + d whose Bernstein coefficients are
//   sum_{i+j=alpha} C(4,i) C(d,j) (nu_j a_i + mu_j e_i + lambda_j c_i) = 0,  alpha = 0..4+d.
// (The common factor 1/C(4+d, alpha) is dropped; rows are rescaled by the solver anyway.)
// alpha = 0 and 4+d only involve tangent points and hold by the choice of the end values
// (g1_scalars.cpp); the others are the linear equations of the solve.
//
// Deviation from the paper: the paper solves these equations one at a time with fixed twists
// ((3-3)..(3-6)), which divides by zero when lambda_0 = lambda_1 or mu_0 = 0 (docs/PAPERS.md).
// Here they are only assembled; g1_solve.cpp satisfies all of them at once.
#include <algorithm>

#include "g1_internal.h"

namespace quintess::g1 {

namespace {

constexpr double kBinomial[5][5] = {
    {1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0}, {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};

void mergeTerms(std::vector<std::pair<uint32_t, double>>& terms) {
    std::sort(terms.begin(), terms.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    size_t out = 0;
    for (size_t i = 0; i < terms.size(); ++i) {
        if (out > 0 && terms[out - 1].first == terms[i].first)
            terms[out - 1].second += terms[i].second;
        else
            terms[out++] = terms[i];
    }
    terms.resize(out);
}

} // namespace

const std::array<Bary, 21>& patchBary() {
    static const std::array<Bary, 21> table = [] {
        std::array<Bary, 21> b{};
        for (int k = 0; k <= 5; ++k)
            for (int j = 0; j + k <= 5; ++j) b[quinticIndex(j, k)] = Bary{{5 - j - k, j, k}};
        return b;
    }();
    return table;
}

Layout makeLayout(const TriangleMesh& mesh, const MeshTopology& topo) {
    Layout l;
    l.vertexCount = uint32_t(mesh.positions.size());
    l.faceCount = uint32_t(mesh.triangles.size());
    const uint32_t halfedges = 3 * l.faceCount;
    l.edgeOf.assign(halfedges, 0);
    for (uint32_t h = 0; h < halfedges; ++h) {
        const uint32_t tw = topo.twin[h];
        if (tw == kNoHalfedge || h < tw) {
            l.edgeOf[h] = uint32_t(l.canonical.size());
            l.canonical.push_back(h);
        }
    }
    for (uint32_t h = 0; h < halfedges; ++h) {
        const uint32_t tw = topo.twin[h];
        if (tw != kNoHalfedge && tw < h) l.edgeOf[h] = l.edgeOf[tw];
    }
    l.edgeCount = uint32_t(l.canonical.size());
    return l;
}

uint32_t Layout::patchPoint(const TriangleMesh& mesh, uint32_t t, int n0, int n1, int n2) const {
    const int n[3] = {n0, n1, n2};
    for (int c = 0; c < 3; ++c)
        if (n[c] == 5) return mesh.triangles[t][c];
    for (int e = 0; e < 3; ++e) {
        if (n[(e + 2) % 3] != 0) continue;
        return edgePoint(3 * t + e, n[(e + 1) % 3]);  // m = index towards corner e+1
    }
    for (int c = 0; c < 3; ++c)
        if (n[c] == 3) return faceBase(t) + c;
    for (int e = 0; e < 3; ++e)
        if (n[(e + 2) % 3] == 1) return faceBase(t) + 3 + e;
    return UINT32_MAX;  // unreachable for n0+n1+n2 = 5
}

EdgeFrame edgeFrame(const TriangleMesh& mesh, const Layout& layout, const MeshTopology& topo,
                    uint32_t edge) {
    EdgeFrame f;
    f.edge = edge;
    f.h = layout.canonical[edge];
    f.twin = topo.twin[f.h];
    const uint32_t tp = f.h / 3, e = f.h % 3;
    const uint32_t tq = f.twin / 3, eq = f.twin % 3;
    for (int m = 0; m <= 5; ++m) {
        int n[3] = {0, 0, 0};
        n[e] = 5 - m;
        n[(e + 1) % 3] = m;
        f.c[m] = layout.patchPoint(mesh, tp, n[0], n[1], n[2]);
    }
    for (int m = 0; m <= 4; ++m) {
        int n[3] = {0, 0, 0};
        n[e] = 4 - m;
        n[(e + 1) % 3] = m;
        n[(e + 2) % 3] = 1;
        f.p[m] = layout.patchPoint(mesh, tp, n[0], n[1], n[2]);
        int k[3] = {0, 0, 0};
        k[(eq + 1) % 3] = 4 - m;  // Q runs b -> a: its corner eq+1 is a
        k[eq] = m;
        k[(eq + 2) % 3] = 1;
        f.q[m] = layout.patchPoint(mesh, tq, k[0], k[1], k[2]);
    }
    return f;
}

Equation edgeEquation(const EdgeFrame& f, const EdgeScalars& s, int alpha) {
    Equation eq;
    eq.edge = f.edge;
    eq.alpha = alpha;
    const int d = s.degree;
    for (int j = std::max(0, alpha - 4); j <= std::min(d, alpha); ++j) {
        const int i = alpha - j;
        const double w = kBinomial[4][i] * kBinomial[d][j];
        // nu a_i + mu e_i + lambda c_i with a_i = p_i - c_i, e_i = c_{i+1} - c_i, c_i = q_i - c_i
        eq.terms.push_back({f.p[i], w * s.nu[j]});
        eq.terms.push_back({f.q[i], w * s.lambda[j]});
        eq.terms.push_back({f.c[i + 1], w * s.mu[j]});
        eq.terms.push_back({f.c[i], -w * (s.nu[j] + s.mu[j] + s.lambda[j])});
    }
    mergeTerms(eq.terms);
    return eq;
}

void edgeEquations(const EdgeFrame& f, const EdgeScalars& s, std::vector<Equation>& out) {
    for (int alpha = 1; alpha <= 3 + s.degree; ++alpha) out.push_back(edgeEquation(f, s, alpha));
}

} // namespace quintess::g1
