// Scalar functions nu, mu, lambda of every interior edge: their end values from the end
// equations (Jiang, section 3, equation (3-2) at alpha = 0 and alpha = 5), taken with
// nu + lambda = 2 at each end instead of the paper's nu = 1; and, instead of the paper's linear
// functions, quadratic ones on the edges of X vertices, whose middle coefficients make every X
// vertex's compatibility condition hold (the smallest such change from degree elevation).
// docs/CONCEPTS.md ("Scalar functions, and the order of the triangles"; "X vertices") and
// docs/PAPERS.md give the reasons.
#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include "g1_internal.h"

namespace quintess::g1 {

namespace {

// The middle coefficients of nu and lambda on a quadratic edge stay at or above this fraction of
// the smaller end value: positive along the edge (cow.off: docs/CONCEPTS.md, "X vertices").
constexpr double kMinMiddle = 0.25;
// Largest compatibility residual, relative to the X vertices' edge lengths, that is accepted.
constexpr double kMaxCompatibilityResidual = 1e-9;

// Solves t + mu r + lambda s = 0 in least squares (the three vectors are coplanar); with
// `collinear`, mu = 0 and lambda from t = -lambda s.
void endValues(const glm::dvec3& t, const glm::dvec3& r, const glm::dvec3& s, bool collinear,
               double& mu, double& lambda) {
    if (collinear) {
        mu = 0.0;
        lambda = -glm::dot(t, s) / glm::dot(s, s);
        return;
    }
    const double rr = glm::dot(r, r), rs = glm::dot(r, s), ss = glm::dot(s, s);
    const double rt = glm::dot(r, t), st = glm::dot(s, t);
    const double det = rr * ss - rs * rs;
    mu = (-rt * ss + st * rs) / det;
    lambda = (-st * rr + rt * rs) / det;
}

bool isG1Edge(const MeshTopology& topo, const std::vector<uint8_t>& creases, uint32_t h) {
    return topo.twin[h] != kNoHalfedge && !creases[h];
}

// The linear scalar functions of G1 edge e, from the tangent points at its two ends.
EdgeScalars linearScalars(const TriangleMesh& mesh, const MeshTopology& topo, const Layout& layout,
                          const Tangents& tangents, const std::vector<glm::dvec3>& P, uint32_t e) {
    const EdgeFrame f = edgeFrame(mesh, layout, topo, e);
    double mu0, lambda0, muRel1, lambda1;
    endValues(P[f.p[0]] - P[f.c[0]], P[f.c[1]] - P[f.c[0]], P[f.q[0]] - P[f.c[0]],
              tangents.muZero[2 * e] != 0, mu0, lambda0);
    endValues(P[f.p[4]] - P[f.c[5]], P[f.c[4]] - P[f.c[5]], P[f.q[4]] - P[f.c[5]],
              tangents.muZero[2 * e + 1] != 0, muRel1, lambda1);
    // back from the vertex-relative form at b: a_4 = tP - r, e_4 = -r, c_4 = tQ - r
    const double mu1 = -muRel1 - 1.0 - lambda1;
    // nu + lambda = 2 at each end (lambda > 0 on a fold-free fan, |lambda| keeps the scale
    // finite and positive on any other)
    const double k0 = 2.0 / (1.0 + std::abs(lambda0)), k1 = 2.0 / (1.0 + std::abs(lambda1));
    EdgeScalars s;
    s.degree = 1;
    s.nu[0] = k0, s.nu[1] = k1;
    s.mu[0] = k0 * mu0, s.mu[1] = k1 * mu1;
    s.lambda[0] = k0 * lambda0, s.lambda[1] = k1 * lambda1;
    return s;
}

// Degree elevation 1 -> 2: the same functions, with the middle coefficients the means of the ends.
void elevate(EdgeScalars& s) {
    s.degree = 2;
    s.nu[2] = s.nu[1], s.mu[2] = s.mu[1], s.lambda[2] = s.lambda[1];
    s.nu[1] = 0.5 * (s.nu[0] + s.nu[2]), s.mu[1] = 0.5 * (s.mu[0] + s.mu[2]),
    s.lambda[1] = 0.5 * (s.lambda[0] + s.lambda[2]);
}

// The X vertices (interior, valence 4, four G1 edges, all their edge ends snapped to mu = 0 by
// the tangent rule), whose edges become quadratic: quadIndex[e] numbers those edges.
std::vector<uint32_t> elevateAtXVertices(const MeshTopology& topo, const Layout& layout,
                                         const std::vector<uint8_t>& creases, const Tangents& tangents,
                                         ScalarResult& out, std::vector<int32_t>& quadIndex) {
    std::vector<uint32_t> xVertices;
    for (uint32_t v = 0; v < layout.vertexCount; ++v) {
        const uint32_t h0 = topo.vertexHalfedge[v];
        if (!tangents.isX[v] || h0 == kNoHalfedge || topo.isBoundaryVertex[v]) continue;
        int valence = 0;
        bool allG1 = true;
        for (uint32_t h = h0; valence < 5;) {
            ++valence;
            allG1 = allG1 && isG1Edge(topo, creases, h);
            h = topo.nextAroundOrigin(h);
            if (h == h0) break;
        }
        if (valence != 4 || !allG1) continue;
        xVertices.push_back(v);
        for (uint32_t h = h0, k = 0; k < 4; ++k, h = topo.nextAroundOrigin(h)) {
            const uint32_t e = layout.edgeOf[h];
            if (quadIndex[e] >= 0) continue;
            elevate(out.edges[e]);
            quadIndex[e] = int32_t(out.quadraticEdges++);
        }
    }
    return xVertices;
}

// The alpha = 1 equations of the four (quadratic) edges at an X vertex, in its four twists and
// the four boundary points next to its tangent points (coefficients 4 mu = 0 there), as a 4 x 8
// system V [w; c] = -f, f from the other points; grad: d f / d (nu_1, mu_1, lambda_1) per edge.
struct VertexSystem {
    uint32_t outH[4];
    Eigen::Matrix<double, 4, 8> V;
    glm::dvec3 f[4], grad[4][3];
};
void vertexSystem(const TriangleMesh& mesh, const MeshTopology& topo, const Layout& layout,
                  const std::vector<EdgeScalars>& edges, const std::vector<glm::dvec3>& P, uint32_t v,
                  VertexSystem& vs) {
    uint32_t h = topo.vertexHalfedge[v];
    for (int k = 0; k < 4; ++k) {
        vs.outH[k] = h;
        h = topo.nextAroundOrigin(h);
    }
    uint32_t column[8];
    for (int k = 0; k < 4; ++k) {
        column[k] = layout.faceBase(vs.outH[k] / 3) + vs.outH[k] % 3;  // twist of face k at v
        column[4 + k] = layout.edgePoint(vs.outH[k], 2);                // c2 seen from v
    }
    vs.V.setZero();
    for (int i = 0; i < 4; ++i) {
        const uint32_t e = layout.edgeOf[vs.outH[i]];
        const bool atStart = layout.canonical[e] == vs.outH[i];
        const EdgeFrame fr = edgeFrame(mesh, layout, topo, e);
        const Equation eq = edgeEquation(fr, edges[e], atStart ? 1 : 5);
        vs.f[i] = glm::dvec3(0.0);
        for (const auto& [idx, w] : eq.terms) {
            int k = 0;
            while (k < 8 && column[k] != idx) ++k;
            if (k < 8)
                vs.V(i, k) += w;
            else
                vs.f[i] += w * P[idx];
        }
        // d f / d (nu_1, mu_1, lambda_1): the j = 1 term, weight C(4,0 or 4) C(2,1) = 2
        const uint32_t pi = atStart ? fr.p[0] : fr.p[4], qi = atStart ? fr.q[0] : fr.q[4];
        const uint32_t ci = atStart ? fr.c[0] : fr.c[4], cn = atStart ? fr.c[1] : fr.c[5];
        vs.grad[i][0] = 2.0 * (P[pi] - P[ci]);
        vs.grad[i][1] = 2.0 * (P[cn] - P[ci]);
        vs.grad[i][2] = 2.0 * (P[qi] - P[ci]);
    }
}

// Every X vertex's compatibility condition s^T f = 0 (s: the left null vector of its V), two
// rows per vertex (the components in its tangent plane), linear in the middle coefficients of
// its edges: C z = rhs, 3 unknowns z per quadratic edge, z = (d nu_1, d mu_1 + (d nu_1 +
// d lambda_1) / 2, d lambda_1), whose norm does not depend on the edge's orientation.
struct CompatibilitySystem {
    Eigen::SparseMatrix<double> C;
    Eigen::VectorXd rhs;
    std::vector<uint32_t> rowVertex;
    double lengthScale = 0.0;           ///< longest edge tangent of the X vertices' edges
};
CompatibilitySystem compatibilitySystem(const TriangleMesh& mesh, const MeshTopology& topo,
                                        const Layout& layout, const ScalarResult& scalars,
                                        const std::vector<int32_t>& quadIndex,
                                        const std::vector<glm::dvec3>& P,
                                        const std::vector<uint32_t>& xVertices) {
    CompatibilitySystem sys;
    std::vector<Eigen::Triplet<double>> cTriplets;
    std::vector<double> g;
    VertexSystem vs;
    for (uint32_t v : xVertices) {
        vertexSystem(mesh, topo, layout, scalars.edges, P, v, vs);
        for (int i = 0; i < 4; ++i) sys.lengthScale = std::max(sys.lengthScale, glm::length(vs.grad[i][1]));
        Eigen::JacobiSVD<Eigen::Matrix<double, 4, 8>> svd(vs.V, Eigen::ComputeFullU);
        const Eigen::Vector4d sv = svd.matrixU().col(3);
        const glm::dvec3 n = glm::normalize(glm::cross(P[layout.edgePoint(vs.outH[0], 1)] - P[v],
                                                       P[layout.edgePoint(vs.outH[1], 1)] - P[v]));
        const glm::dvec3 b1 = glm::normalize(P[layout.edgePoint(vs.outH[0], 1)] - P[v]);
        const glm::dvec3 b2 = glm::cross(n, b1);
        glm::dvec3 g0(0.0);
        for (int i = 0; i < 4; ++i) g0 += sv[i] * vs.f[i];
        for (int r = 0; r < 2; ++r) {
            const glm::dvec3& axis = r == 0 ? b1 : b2;
            const int row = int(g.size());
            for (int i = 0; i < 4; ++i) {
                const int q = quadIndex[layout.edgeOf[vs.outH[i]]];
                const glm::dvec3 dz[3] = {vs.grad[i][0] - 0.5 * vs.grad[i][1], vs.grad[i][1],
                                          vs.grad[i][2] - 0.5 * vs.grad[i][1]};
                for (int c = 0; c < 3; ++c)
                    cTriplets.emplace_back(row, 3 * q + c, sv[i] * glm::dot(dz[c], axis));
            }
            g.push_back(glm::dot(g0, axis));
            sys.rowVertex.push_back(v);
        }
    }
    const int rows = int(g.size());
    sys.C.resize(rows, int(3 * scalars.quadraticEdges));
    sys.C.setFromTriplets(cTriplets.begin(), cTriplets.end());
    sys.rhs = -Eigen::Map<Eigen::VectorXd>(g.data(), rows);
    return sys;
}

// The least-norm z with C z = rhs, solved as (C C^T) y = rhs, z = C^T y, with an active set:
// where nu_1 or lambda_1 would fall below kMinMiddle x the smaller end value, that unknown is
// fixed at the bound and the rest solved again (mu is free). Sets `residual` to C z - rhs.
Result<Eigen::VectorXd> leastNormChange(const CompatibilitySystem& sys, const ScalarResult& scalars,
                                        const std::vector<int32_t>& quadIndex, Eigen::VectorXd& residual) {
    const Eigen::SparseMatrix<double>& C = sys.C;
    const int rows = int(C.rows()), cols = int(C.cols());
    Eigen::VectorXd fixedDelta = Eigen::VectorXd::Zero(cols);
    Eigen::VectorXd freeMask = Eigen::VectorXd::Ones(cols);
    Eigen::VectorXd delta = Eigen::VectorXd::Zero(cols);
    for (int pass = 0; pass < 20; ++pass) {
        const Eigen::SparseMatrix<double> CD = C * freeMask.asDiagonal();
        Eigen::SparseMatrix<double> CCt = CD * CD.transpose();
        double maxDiag = 0.0;
        for (int i = 0; i < rows; ++i) maxDiag = std::max(maxDiag, CCt.coeff(i, i));
        Eigen::SparseMatrix<double> reg(rows, rows);
        reg.setIdentity();
        CCt += (1e-14 * maxDiag) * reg;
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(CCt);
        if (ldlt.info() != Eigen::Success)
            return Error{"G1 construction: the X vertex compatibility system could not be factorised"};
        const Eigen::VectorXd target = sys.rhs - C * fixedDelta;
        Eigen::VectorXd freeDelta = CD.transpose() * ldlt.solve(target);
        for (int it = 0; it < 3; ++it)  // iterative refinement against the regularisation
            freeDelta += CD.transpose() * ldlt.solve(target - CD * freeDelta);
        delta = fixedDelta + freeMask.cwiseProduct(freeDelta);
        residual = C * delta - sys.rhs;
        bool clamped = false;
        for (uint32_t e = 0; e < quadIndex.size(); ++e) {
            if (quadIndex[e] < 0) continue;
            const EdgeScalars& s = scalars.edges[e];
            const int q = quadIndex[e];
            const double* ends[2] = {s.nu, s.lambda};
            for (int c = 0; c < 2; ++c) {
                const int col = 3 * q + 2 * c;  // nu_1 or lambda_1
                const double bound = kMinMiddle * std::min(ends[c][0], ends[c][2]);
                if (freeMask[col] == 0.0 || ends[c][1] + delta[col] >= bound) continue;
                freeMask[col] = 0.0;
                fixedDelta[col] = bound - ends[c][1];
                clamped = true;
            }
        }
        if (!clamped) break;
    }
    return delta;
}

// Meets every X vertex's compatibility condition by changing the middle coefficients of its
// quadratic edges.
Status meetCompatibility(const TriangleMesh& mesh, const MeshTopology& topo, const Layout& layout,
                         const std::vector<glm::dvec3>& P, const std::vector<uint32_t>& xVertices,
                         const std::vector<int32_t>& quadIndex, ScalarResult& out) {
    const CompatibilitySystem sys = compatibilitySystem(mesh, topo, layout, out, quadIndex, P, xVertices);
    Eigen::VectorXd res;
    const Result<Eigen::VectorXd> delta = leastNormChange(sys, out, quadIndex, res);
    if (!delta) return delta.error();
    for (uint32_t e = 0; e < layout.edgeCount; ++e) {
        if (quadIndex[e] < 0) continue;
        EdgeScalars& s = out.edges[e];
        const double* z = &(*delta)[3 * quadIndex[e]];
        s.nu[1] += z[0];
        s.mu[1] += z[1] - 0.5 * (z[0] + z[2]);
        s.lambda[1] += z[2];
    }
    const int rows = int(res.size());
    int worst = 0;
    for (int i = 0; i < rows; ++i)
        if (std::abs(res[i]) > std::abs(res[worst])) worst = i;
    out.compatibilityResidual = rows ? std::abs(res[worst]) / sys.lengthScale : 0.0;
    if (out.compatibilityResidual > kMaxCompatibilityResidual)
        return Error{"G1 construction: the compatibility condition at X vertex " +
                     std::to_string(sys.rowVertex[size_t(worst)]) + " cannot be met (residual " +
                     std::to_string(out.compatibilityResidual) + ")"};
    return Status::success();
}

} // namespace

Result<ScalarResult> computeScalars(const TriangleMesh& mesh, const MeshTopology& topo,
                                    const Layout& layout, const std::vector<uint8_t>& creases,
                                    const Tangents& tangents, const std::vector<glm::dvec3>& points) {
    ScalarResult out;
    out.edges.resize(layout.edgeCount);
    for (uint32_t e = 0; e < layout.edgeCount; ++e) {
        if (isG1Edge(topo, creases, layout.canonical[e])) out.edges[e] = linearScalars(mesh, topo, layout, tangents, points, e);
        else out.edges[e].degree = 0;
    }
    std::vector<int32_t> quadIndex(layout.edgeCount, -1);
    const std::vector<uint32_t> xVertices = elevateAtXVertices(topo, layout, creases, tangents, out, quadIndex);
    if (xVertices.empty()) return out;
    const Status met = meetCompatibility(mesh, topo, layout, points, xVertices, quadIndex, out);
    if (!met) return met.error();
    return out;
}

} // namespace quintess::g1
