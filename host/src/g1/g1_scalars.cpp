// Scalar functions nu, mu, lambda of every interior edge (Jiang, section 3, equation (3-2),
// alpha = 0 and alpha = 5; quadratic functions at X vertices after shared/MATH.md).
//
// End values: the alpha = 0 equation nu_0 a_0 + mu_0 e_0 + lambda_0 c_0 = 0 lies in the tangent
// plane at a and fixes (nu_0 : mu_0 : lambda_0); the same at b. At an X vertex the two cross
// tangents are collinear and the edge tangent drops out: mu = 0 exactly (relative to the
// vertex), lambda / nu = the length ratio.
// Each end's scale is free (the end equations are homogeneous), and the ratio of the two scales
// picks which linear functions the edge gets. We take nu + lambda = 2 at each end. The paper's
// nu = 1 has two faults. (1) It is not symmetric in the two patches: the edge's G1 equations,
// and so the surface, depended on which of the two half-edges has the smaller index, i.e. on
// the order of the triangles (a perturbed icosphere(3) moved by 0.13 of its bounding-box
// diagonal when the triangle list was reversed; with nu + lambda = 2, swapping the patches maps
// (nu, mu, lambda) to (lambda, -(nu + mu + lambda), nu) and the equations to themselves).
// (2) Where one end's projected corner is nearly 0 or 180 deg, lambda is huge there relative to
// nu (169 at a vertex of CGAL's hand.off, 6.4 at the other end), and a linear function carries
// that value halfway along the edge, where the equations then forced a middle point 130 edge
// lengths out; normalised, the same edge has lambda = 1 at both ends and hand.off's largest
// excursion is 0.94.
//
// Deviation from the paper (which uses linear functions everywhere): at an X vertex the four
// alpha = 1 equations (the vertex's twists) form a singular cyclic system (det = 1 - (-1)^4 = 0,
// MATH.md), so G1 needs one 2D compatibility condition s^T f = 0 per X vertex, where s is the
// left null vector of the twist coefficients and f the rest of the four equations. With linear
// functions f is fixed by the tangents and the condition can fail (skew octahedron). Edges at X
// vertices therefore get quadratic functions (degree-6 identity, alpha = 0..6), and their
// middle coefficients (nu_1, mu_1, lambda_1), which enter f linearly, are the smallest change
// from degree elevation that meets every X vertex's condition: one sparse least-norm problem
// min |z|^2 s.t. C z = -g, solved as (C C^T) y = -g, z = C^T y, in the unknowns
// z = (d nu_1, d mu_1 + (d nu_1 + d lambda_1) / 2, d lambda_1), whose norm, unlike that of
// (d nu_1, d mu_1, d lambda_1), does not change when the edge is seen from its other patch
// (the map above turns z into (z_2, -z_1, z_0)): the change is the same for any triangle order.
#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include "g1_internal.h"

namespace quintess::g1 {

namespace {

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

// Relative smallest singular value of a valence-4 vertex's alpha = 1 system below which the
// vertex counts as nearly X and gets the compatibility treatment.
// Disabled (0: exact and snapped X vertices only): with 0.2 it also caught nearly-X vertices
// but made the alternating torus worse (excursion 1.56 instead of 0.11) and did not fix the skew
// octahedron; snapping (g1_tangents.cpp) is what works there.
constexpr double kNearX = 0.0;

bool isG1Edge(const MeshTopology& topo, const std::vector<uint8_t>& creases, uint32_t h) {
    return topo.twin[h] != kNoHalfedge && !creases[h];
}

} // namespace

Result<ScalarResult> computeScalars(const TriangleMesh& mesh, const MeshTopology& topo,
                                    const Layout& layout, const std::vector<uint8_t>& creases,
                                    const Tangents& tangents,
                                    const std::vector<glm::dvec3>& P) {
    ScalarResult out;
    out.edges.resize(layout.edgeCount);
    std::vector<int32_t> quadIndex(layout.edgeCount, -1);
    for (uint32_t e = 0; e < layout.edgeCount; ++e) {
        const uint32_t h = layout.canonical[e];
        EdgeScalars& s = out.edges[e];
        if (!isG1Edge(topo, creases, h)) {
            s.degree = 0;
            continue;
        }
        const EdgeFrame f = edgeFrame(mesh, layout, topo, e);
        const bool xa = tangents.isX[halfedgeOrigin(mesh, h)] != 0;
        const bool xb = tangents.isX[halfedgeTarget(mesh, h)] != 0;
        double mu0, la0, muRel1, la1;
        endValues(P[f.p[0]] - P[f.c[0]], P[f.c[1]] - P[f.c[0]], P[f.q[0]] - P[f.c[0]],
                  tangents.muZero[2 * e] != 0, mu0, la0);
        endValues(P[f.p[4]] - P[f.c[5]], P[f.c[4]] - P[f.c[5]], P[f.q[4]] - P[f.c[5]],
                  tangents.muZero[2 * e + 1] != 0, muRel1, la1);
        // back from the vertex-relative form at b: a_4 = tP - r, e_4 = -r, c_4 = tQ - r
        const double mu1 = -muRel1 - 1.0 - la1;
        (void)xa, (void)xb;
        {
            s.degree = 1;
            // nu + lambda = 2 at each end (see the header comment; lambda > 0 on a fold-free
            // fan, |lambda| keeps the scale finite and positive on any other)
            const double k0 = 2.0 / (1.0 + std::abs(la0)), k1 = 2.0 / (1.0 + std::abs(la1));
            s.nu[0] = k0, s.nu[1] = k1;
            s.mu[0] = k0 * mu0, s.mu[1] = k1 * mu1;
            s.la[0] = k0 * la0, s.la[1] = k1 * la1;
        }
    }
    // ---- X and nearly-X vertices ----
    // The alpha = 1 equations of the four edges at an interior valence-4 vertex, in the four
    // twists and the four boundary points next to the tangent points (whose coefficients are
    // 4 mu: zero at an X vertex, small at a nearly-X one), form a 4 x 8 system V [w; c] = -f.
    // When its smallest singular value is small, meeting it needs twists of size
    // |u^T f| / sigma_min (u: the left singular vector); quadratic scalar functions on the four
    // edges let us make u^T f = 0 instead. For an exact X vertex this is the compatibility
    // condition of MATH.md (u = the left null vector of the twist matrix).
    struct VertexSystem {
        uint32_t outH[4];
        Eigen::Matrix<double, 4, 8> V;
        glm::dvec3 f[4], grad[4][3];
    };
    auto vertexSystem = [&](uint32_t v, const std::vector<EdgeScalars>& edges, VertexSystem& vs) {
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
            EdgeScalars s = edges[e];
            if (s.degree == 1) {  // elevate: same end coefficients, so the same V
                s.degree = 2;
                s.nu[2] = s.nu[1], s.mu[2] = s.mu[1], s.la[2] = s.la[1];
                s.nu[1] = 0.5 * (s.nu[0] + s.nu[2]), s.mu[1] = 0.5 * (s.mu[0] + s.mu[2]),
                s.la[1] = 0.5 * (s.la[0] + s.la[2]);
            }
            const Equation eq = edgeEquation(fr, s, atStart ? 1 : 5);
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
    };
    std::vector<uint32_t> compatVertices;
    VertexSystem vs;
    for (uint32_t v = 0; v < layout.vertexCount; ++v) {
        const uint32_t h0 = topo.vertexHalfedge[v];
        if (h0 == kNoHalfedge || topo.isBoundaryVertex[v]) continue;
        int valence = 0;
        bool allG1 = true;
        for (uint32_t h = h0; valence < 5;) {
            ++valence;
            allG1 = allG1 && isG1Edge(topo, creases, h);
            h = topo.nextAroundOrigin(h);
            if (h == h0) break;
        }
        if (valence != 4 || !allG1) continue;
        bool nearX = tangents.isX[v] != 0;
        if (!nearX) {
            vertexSystem(v, out.edges, vs);
            Eigen::JacobiSVD<Eigen::Matrix<double, 4, 8>> svd(vs.V);
            const auto& sv = svd.singularValues();
            nearX = sv[3] < kNearX * sv[0];
        }
        if (!nearX) continue;
        compatVertices.push_back(v);
        for (uint32_t h = h0, k = 0; k < 4; ++k, h = topo.nextAroundOrigin(h)) {
            const uint32_t e = layout.edgeOf[h];
            if (quadIndex[e] >= 0) continue;
            EdgeScalars& s = out.edges[e];
            s.degree = 2;
            s.nu[2] = s.nu[1], s.mu[2] = s.mu[1], s.la[2] = s.la[1];
            s.nu[1] = 0.5 * (s.nu[0] + s.nu[2]), s.mu[1] = 0.5 * (s.mu[0] + s.mu[2]),
            s.la[1] = 0.5 * (s.la[0] + s.la[2]);
            quadIndex[e] = int32_t(out.quadraticEdges++);
        }
    }
    if (compatVertices.empty()) return out;

    // ---- compatibility: rows 2 per vertex, unknowns 3 per quadratic edge ----
    std::vector<Eigen::Triplet<double>> cTriplets;
    std::vector<double> g;
    std::vector<uint32_t> rowVertex;
    double lengthScale = 0.0;
    for (uint32_t v : compatVertices) {
        vertexSystem(v, out.edges, vs);
        const uint32_t* outH = vs.outH;
        const glm::dvec3* f = vs.f;
        for (int i = 0; i < 4; ++i) lengthScale = std::max(lengthScale, glm::length(vs.grad[i][1]));
        auto& grad = vs.grad;
        Eigen::JacobiSVD<Eigen::Matrix<double, 4, 8>> svd(vs.V, Eigen::ComputeFullU);
        const Eigen::Vector4d sv = svd.matrixU().col(3);
        const glm::dvec3 n = glm::normalize(glm::cross(P[layout.edgePoint(outH[0], 1)] - P[v],
                                                       P[layout.edgePoint(outH[1], 1)] - P[v]));
        const glm::dvec3 b1 = glm::normalize(P[layout.edgePoint(outH[0], 1)] - P[v]);
        const glm::dvec3 b2 = glm::cross(n, b1);
        glm::dvec3 g0(0.0);
        for (int i = 0; i < 4; ++i) g0 += sv[i] * f[i];
        for (int r = 0; r < 2; ++r) {
            const glm::dvec3& axis = r == 0 ? b1 : b2;
            const int row = int(g.size());
            for (int i = 0; i < 4; ++i) {
                const int q = quadIndex[layout.edgeOf[outH[i]]];
                // unknowns z = (d nu_1, d mu_1 + (d nu_1 + d lambda_1) / 2, d lambda_1): see the header
                const glm::dvec3 dz[3] = {grad[i][0] - 0.5 * grad[i][1], grad[i][1],
                                          grad[i][2] - 0.5 * grad[i][1]};
                for (int c = 0; c < 3; ++c)
                    cTriplets.emplace_back(row, 3 * q + c,
                                           sv[i] * glm::dot(dz[c], axis));
            }
            g.push_back(glm::dot(g0, axis));
            rowVertex.push_back(v);
        }
    }
    const int rows = int(g.size()), cols = int(3 * out.quadraticEdges);
    Eigen::SparseMatrix<double> C(rows, cols);
    C.setFromTriplets(cTriplets.begin(), cTriplets.end());
    // nu and lambda must stay positive along the edge (a sign change turns one patch over
    // against the other: CGAL's cow.off got lambda_1 = -0.84 between end values 0.82 and 0.62,
    // and normals pi apart mid-edge). Their middle coefficients are therefore kept at or above
    // kMinMiddle x the smaller end value: a bound the least-norm change crosses fixes that
    // unknown at the bound, and the rest is solved again (an active set; mu is free).
    constexpr double kMinMiddle = 0.25;
    Eigen::VectorXd fixedDelta = Eigen::VectorXd::Zero(cols);
    Eigen::VectorXd freeMask = Eigen::VectorXd::Ones(cols);
    Eigen::VectorXd delta = Eigen::VectorXd::Zero(cols);
    Eigen::VectorXd res;
    const Eigen::VectorXd rhs = -Eigen::Map<Eigen::VectorXd>(g.data(), rows);
    std::vector<uint32_t> quadEdges;
    for (uint32_t e = 0; e < layout.edgeCount; ++e)
        if (quadIndex[e] >= 0) quadEdges.push_back(e);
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
        const Eigen::VectorXd target = rhs - C * fixedDelta;
        Eigen::VectorXd freeDelta = CD.transpose() * ldlt.solve(target);
        for (int it = 0; it < 3; ++it)  // iterative refinement against the regularisation
            freeDelta += CD.transpose() * ldlt.solve(target - CD * freeDelta);
        delta = fixedDelta + freeMask.cwiseProduct(freeDelta);
        res = C * delta - rhs;
        bool clamped = false;
        for (uint32_t e : quadEdges) {
            const EdgeScalars& s = out.edges[e];
            const int q = quadIndex[e];
            const double* ends[2] = {s.nu, s.la};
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
    for (uint32_t e : quadEdges) {
        EdgeScalars& s = out.edges[e];
        const double* z = &delta[3 * quadIndex[e]];
        s.nu[1] += z[0];
        s.mu[1] += z[1] - 0.5 * (z[0] + z[2]);
        s.la[1] += z[2];
    }
    int worst = 0;
    for (int i = 0; i < rows; ++i)
        if (std::abs(res[i]) > std::abs(res[worst])) worst = i;
    out.compatibilityResidual = rows ? std::abs(res[worst]) / lengthScale : 0.0;
    if (out.compatibilityResidual > 1e-9)
        return Error{"G1 construction: the compatibility condition at X vertex " +
                     std::to_string(rowVertex[worst]) + " cannot be met (residual " +
                     std::to_string(out.compatibilityResidual) + ")"};
    return out;
}

} // namespace quintess::g1
