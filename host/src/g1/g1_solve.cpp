// The G1 solve: one sparse equality-constrained least-squares problem for all inner points.
//
// Unknowns: the two middle points of every interior non-crease boundary curve and the six
// interior points of every patch, as displacements delta from their defaults (g1_defaults.cpp).
// Objective, summed over patches: thinPlateWeight * area * E_tp(delta) + pullWeight * |delta|^2,
// with E_tp the exact thin-plate energy (g1_energy.cpp) of the patch's change, over the triangle
// or, for needles and caps, over a less thin one (fairingTriangle); both terms are
// scale-free (E_tp ~ |delta|^2 / h^2). Fixed points (corners, tangent points, boundary and crease
// curves) have delta = 0, so there is no linear term.
// Constraints: every alpha = 1..3+d equation of every G1 edge (g1_equations.cpp), one scalar row
// shared by x, y and z, scaled to unit norm.
//
// Deviation from the paper (which solves the equations edge by edge in closed form, (3-3)-(3-6),
// and breaks down when lambda_0 = lambda_1, mu = 0 or at X vertices; shared/MATH.md): the whole
// system is solved at once, so redundant and dependent equations are harmless as long as they are
// consistent (X vertex compatibility is arranged in g1_scalars.cpp). Method: iterative
// refinement of the exact KKT system [H A^T; A 0] [delta; y] = [0; r], using the regularised
// quasi-definite system [H A^T; A -eps I] as approximate inverse, applied through the SPD matrix
// K = H + A^T A / eps (sparse Cholesky; LU of the KKT matrix as fallback). This is the method of
// multipliers (Hestenes 1969, Powell 1969) written as refinement, so it converges to the exact
// constrained minimiser even when A is rank deficient and absorbs factorisation error. Each step
// is one pair of triangular solves for the three coordinates. Nearly dependent equations (edges
// with lambda_0 ~ lambda_1 and mu_0 ~ mu_1, common on sphere-like meshes, and many snapped X
// vertices) converge slowly, at about eps / (eps + sigma^2) per step, hence the small eps; the
// loop stops when refinement no longer gains and the builder rejects a relative residual above
// 1e-9. Where it crawls (a few slow modes), restarted GMRES on the same preconditioner takes over
// (gmresRefine). One factorisation of a whole big mesh grows faster than the mesh (about n^1.3):
// big meshes are solved in parts (g1_parts.cpp), each part by solvePart below.
#include <algorithm>
#include <cmath>

#include <Eigen/Sparse>
#ifdef QUINTESS_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#include <dlfcn.h>
#endif

#include "g1_internal.h"

namespace quintess::g1 {

namespace {
// Regularisations eps of the KKT system, relative to the mean diagonal of H, in the order they
// are tried (see `attempt` below). With 1e-10 alone, sphere966 hit the 100-step cap at G1 angle
// 3e-10 rad; 1e-13 reaches 4e-12 rad. 1e-15 factorises too inaccurately: the constraints are met
// but the minimum is not (the stationarity check below catches that). 1e-10 sits between 1e-11
// and 1e-9 for ill-conditioned systems where 1e-11 factorises too inaccurately and 1e-9
// converges too slowly (CGAL's anchor_dense.off with Loop normals: 1.3e-9 after 100 steps at
// 1e-9, 9.6e-11 after 220 at 1e-10). 1e-12: cheese.off with Loop normals, since its needles'
// fairness is measured over fairingTriangle, was not stationary at 1e-13 (it was before) and
// stalled at 5.0e-9 from 1e-11 on; at 1e-12 GMRES reaches 8.3e-10.
constexpr double kRegularisations[] = {1e-13, 1e-12, 1e-11, 1e-10, 1e-9};
// A relative residual below which a larger regularisation is not tried.
constexpr double kGoodEnough = 1e-11;
constexpr int kMaxIterations = 100;
// Slow but steady convergence may go on to this many steps, if it will reach kSlowTarget.
constexpr int kMaxSlowIterations = 400;
constexpr double kSlowTarget = 1e-10;
// Largest |H delta + A^T y| / |H delta| of an accepted solution.
constexpr double kStationarity = 1e-6;
constexpr double kTolerance = 1e-15;
// GMRES after a stalled refinement (see gmresRefine): restart length, restarts, and the largest
// relative residual it starts from (above, the factorisation is not worth refining).
constexpr int kGmresSteps = 40;
constexpr int kGmresRestarts = 4;
constexpr double kGmresFrom = 1e-4;
constexpr double kKrylovGoodEnough = 2.5e-10;
} // namespace

// CHOLMOD's supernodal kernels call BLAS. OpenBLAS's thread count is process-wide, so it is set
// for the duration of the solve only and restored afterwards (found at run time: the BLAS may
// be another implementation, then nothing is changed).
ScopedBlasThreads::ScopedBlasThreads(int threads) {
#ifdef QUINTESS_HAVE_CHOLMOD
    if (threads <= 0) return;
    auto get = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    set_ = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    if (!get || !set_) {
        set_ = nullptr;
        return;
    }
    saved_ = get();
    if (saved_ == threads) set_ = nullptr;
    else set_(threads);
#else
    (void)threads;
#endif
}
ScopedBlasThreads::~ScopedBlasThreads() {
    if (set_) set_(saved_);
}

PartOutput solvePart(const SolveInput& in, const SolvePart& part, const std::vector<glm::dvec3>& defaults,
                     std::vector<glm::dvec3>& points, std::vector<int32_t>& column, const G1Options& options) {
    const TriangleMesh& mesh = *in.mesh;
    const Layout& layout = *in.layout;
    const std::vector<Equation>& allEquations = *in.equations;
    PartOutput out;

    const int n = int(part.unknowns.size());
    for (int c = 0; c < n; ++c) column[part.unknowns[size_t(c)]] = c;

    // ---- objective (the same n x n matrix for x, y and z) ----
    const std::vector<uint32_t>& globalOf = part.unknowns;
    std::vector<Eigen::Triplet<double>> hTriplets;
    hTriplets.reserve(part.faces.size() * 36 + size_t(n));
    const auto& bary = patchBary();
    // linear: the energy's linear term, from fixed points that the parts solved before moved away
    // from their defaults (zero in a whole-mesh solve)
    Eigen::MatrixXd linear = Eigen::MatrixXd::Zero(n, 3);
    bool hasLinearTerm = false;
    for (const uint32_t t : part.faces) {
        const auto& tri = mesh.triangles[t];
        const glm::dvec3 p0 = mesh.positions[tri[0]], p1 = mesh.positions[tri[1]],
                         p2 = mesh.positions[tri[2]];
        // fairness over the triangle, or over a less thin one for needles and caps
        const std::array<glm::dvec3, 3> q = fairingTriangle(p0, p1, p2);
        const std::array<double, 441> K = thinPlateMatrix(q[0], q[1], q[2]);
        const double area = 0.5 * glm::length(glm::cross(q[1] - q[0], q[2] - q[0]));
        int local[21], col[21], count = 0, moved[21], movedCount = 0;
        glm::dvec3 change[21];
        for (int l = 0; l < 21; ++l) {
            const uint32_t i = layout.patchPoint(mesh, t, bary[l].n[0], bary[l].n[1], bary[l].n[2]);
            if (column[i] >= 0) local[count] = l, col[count] = column[i], ++count;
            else if (points[i] != defaults[i]) change[movedCount] = points[i] - defaults[i], moved[movedCount++] = l;
        }
        for (int a = 0; a < count; ++a) {
            for (int b = 0; b < movedCount; ++b) {
                const double w = options.thinPlateWeight * area * K[local[a] * 21 + moved[b]];
                linear(col[a], 0) += w * change[b].x, linear(col[a], 1) += w * change[b].y, linear(col[a], 2) += w * change[b].z;
                hasLinearTerm = true;
            }
            for (int b = 0; b < count; ++b)
                hTriplets.emplace_back(col[a], col[b],
                                       options.thinPlateWeight * area * K[local[a] * 21 + local[b]]);
            // boundary-curve points are numbered before the faces' interior points
            const bool onCurve = globalOf[size_t(col[a])] < layout.faceBase(0);
            hTriplets.emplace_back(col[a], col[a],
                                   options.pullWeight * (onCurve ? options.curvePullFactor : 1.0));
        }
    }
    Eigen::SparseMatrix<double> H(n, n);
    H.setFromTriplets(hTriplets.begin(), hTriplets.end());
    hTriplets = {};

    // ---- constraints A delta = r, rows scaled to unit norm ----
    const int m = int(part.equations.size());
    std::vector<Eigen::Triplet<double>> aTriplets;
    Eigen::MatrixXd r(m, 3);
    for (int row = 0; row < m; ++row) {
        const Equation& eq = allEquations[part.equations[size_t(row)]];
        double norm2 = 0.0;
        for (const auto& term : eq.terms) norm2 += term.second * term.second;
        const double inv = 1.0 / std::sqrt(norm2);
        glm::dvec3 rhs(0.0);
        for (const auto& [idx, w] : eq.terms) {
            rhs -= (w * inv) * points[idx];
            if (column[idx] >= 0) aTriplets.emplace_back(row, column[idx], w * inv);
        }
        r(row, 0) = rhs.x, r(row, 1) = rhs.y, r(row, 2) = rhs.z;
    }
    Eigen::SparseMatrix<double> A(m, n);
    A.setFromTriplets(aTriplets.begin(), aTriplets.end());
    aTriplets = {};

    double meanDiag = 0.0;
    for (int i = 0; i < n; ++i) meanDiag += H.coeff(i, i);
    meanDiag = n ? meanDiag / n : 1.0;
    // The exact KKT matrix [H A^T; A 0] is assembled only for the LU fallback below; the
    // refinement's residuals are computed from H, A and A^T (assembling it cost about 15% of a
    // 20k-face build).
    auto assembleKKT = [&](double eps) {
        std::vector<Eigen::Triplet<double>> kTriplets;
        kTriplets.reserve(size_t(H.nonZeros() + 2 * A.nonZeros() + m));
        for (int k = 0; k < H.outerSize(); ++k)
            for (Eigen::SparseMatrix<double>::InnerIterator itH(H, k); itH; ++itH)
                kTriplets.emplace_back(int(itH.row()), int(itH.col()), itH.value());
        for (int k = 0; k < A.outerSize(); ++k)
            for (Eigen::SparseMatrix<double>::InnerIterator itA(A, k); itA; ++itA) {
                kTriplets.emplace_back(n + int(itA.row()), int(itA.col()), itA.value());
                kTriplets.emplace_back(int(itA.col()), n + int(itA.row()), itA.value());
            }
        for (int row = 0; row < m; ++row) kTriplets.emplace_back(n + row, n + row, -eps);
        Eigen::SparseMatrix<double> kkt(n + m, n + m);
        kkt.setFromTriplets(kTriplets.begin(), kTriplets.end());
        return kkt;
    };
    if (options.progress) options.progress("factorising", 0.0);

    auto residual = [&](const Eigen::MatrixXd& res, uint32_t& worst) {
        double maxRel = 0.0;
        for (int row = 0; row < m; ++row) {
            const uint32_t global = part.equations[size_t(row)];
            const double rel = res.row(row).cwiseAbs().maxCoeff() / in.rowScale[global];
            if (rel > maxRel) maxRel = rel, worst = global;
        }
        return maxRel;
    };
    Eigen::MatrixXd rhs(n + m, 3);
    rhs.topRows(n) = -linear;
    rhs.bottomRows(m) = r;
    Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n + m, 3);
    out.residual = m ? residual(r, out.worstEquation) : 0.0;

    // Primary approximate inverse: the SPD normal-equations form K = H + A^T A / eps of the
    // regularised KKT system [H A^T; A -eps I] (sparse Cholesky, no pivoting, about 3x faster
    // than LU of the KKT matrix; the pattern is analysed once). The smaller eps, the faster the
    // refinement converges on nearly dependent equations (rate about eps / (eps + sigma^2) for
    // a singular value sigma of A H^-1/2) but the less accurate the factorisation; the
    // refinement absorbs that error while it is below 1. So: the smallest regularisation first,
    // larger ones if the refinement stalls above the tolerance or diverges, and LU with partial
    // pivoting of the regularised KKT matrix when Cholesky fails. The best result is kept.
    const Eigen::SparseMatrix<double> At = A.transpose();
    const Eigen::SparseMatrix<double> AtA = At * A;
#ifdef QUINTESS_HAVE_CHOLMOD
    // supernodal Cholesky (SuiteSparse CHOLMOD, METIS/AMD ordering, BLAS kernels)
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> ldlt;
    // AMD ordering only: CHOLMOD's default also tries METIS and keeps the better one, which took
    // longer than it saved (the factorising stage of icosphere(5) and (6) is about 30% shorter
    // with AMD alone; METIS alone was slower still)
    ldlt.cholmod().nmethods = 1;
    // silent: "matrix not positive definite" is a status the LU fallback below handles, and
    // CHOLMOD printed it (on stdout) for every such mesh; failures show in ldlt.info()
    ldlt.cholmod().print = 0;
    ldlt.cholmod().method[0].ordering = CHOLMOD_AMD;
#else
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
#endif
    if (m > 0) ldlt.analyzePattern(H + AtA);
    // (CHOLMOD's factorize dereferences the factor of a failed analysis: never call it then)
    const bool analysed = m > 0 && ldlt.info() == Eigen::Success;
    // res = [0; r] - [H A^T; A 0] x, for the three coordinates at once
    auto kktResidual = [&](const Eigen::MatrixXd& xk, Eigen::MatrixXd& res) {
        res.topRows(n) = -(H * xk.topRows(n) + At * xk.bottomRows(m));
        if (hasLinearTerm) res.topRows(n) -= linear;
        res.bottomRows(m) = r - A * xk.topRows(n);
    };
    // The builder's measures of an iterate: the worst relative equation residual, and
    // stationarity H delta + A^T y = 0 relative to |H delta| (a factorisation that is too
    // inaccurate meets the constraints but not the minimum).
    struct Assessment {
        double residual = HUGE_VAL;
        uint32_t worst = 0;
        bool stationary = false;
    };
    auto assess = [&](const Eigen::MatrixXd& xk, const Eigen::MatrixXd& res) {
        Assessment a;
        a.residual = residual(res.bottomRows(m), a.worst);
        double scale = (H * xk.topRows(n)).cwiseAbs().maxCoeff();
        if (hasLinearTerm) scale = std::max(scale, linear.cwiseAbs().maxCoeff());
        a.stationary = res.topRows(n).cwiseAbs().maxCoeff() <= kStationarity * scale;
        return a;
    };
    // The refinement in `attempt` below is Richardson's iteration on the preconditioned KKT
    // system; where a few nearly dependent equations make it crawl (CGAL's cheese.off: 0.994 per
    // step, 4.5e-9 after 100 steps), restarted GMRES on the same preconditioner
    // (right-preconditioned, one column at a time) takes over from its best iterate: Krylov methods remove a handful of slow
    // modes in a handful of steps, where Richardson needs thousands. It keeps the best
    // stationary iterate by the same measures.
    auto kktProduct = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
        Eigen::VectorXd product(n + m);
        product.head(n) = H * v.head(n) + At * v.tail(m);
        product.tail(m) = A * v.head(n);
        return product;
    };
    auto gmresRefine = [&](const auto& applyInverse, Eigen::MatrixXd xi, double& residualOut,
                           uint32_t& worstOut, uint32_t& iterationsOut, Eigen::MatrixXd& xOut) {
        Eigen::MatrixXd res(n + m, 3);
        for (int restart = 0; restart < kGmresRestarts; ++restart) {
            for (int c = 0; c < 3; ++c) {  // the coordinates are independent systems
                // (one column's product, not kktResidual's three: the rounding differs, and
                // nearly singular systems such as mpi_triang.off's amplify it)
                const Eigen::VectorXd r0 = rhs.col(c) - kktProduct(xi.col(c));
                const double beta = r0.norm();
                if (!(beta > 0.0) || !std::isfinite(beta)) continue;
                std::vector<Eigen::VectorXd> V;
                V.reserve(kGmresSteps + 1);
                V.push_back(r0 / beta);
                Eigen::MatrixXd Hm = Eigen::MatrixXd::Zero(kGmresSteps + 1, kGmresSteps);
                Eigen::VectorXd g = Eigen::VectorXd::Zero(kGmresSteps + 1), cs(kGmresSteps), sn(kGmresSteps);
                g(0) = beta;
                int steps = 0;
                for (int j = 0; j < kGmresSteps; ++j) {
                    const Eigen::VectorXd z = applyInverse(Eigen::MatrixXd(V[size_t(j)])).col(0);
                    Eigen::VectorXd w = kktProduct(z);
                    for (int i = 0; i <= j; ++i) {  // modified Gram-Schmidt
                        Hm(i, j) = w.dot(V[size_t(i)]);
                        w -= Hm(i, j) * V[size_t(i)];
                    }
                    Hm(j + 1, j) = w.norm();
                    for (int i = 0; i < j; ++i) {  // earlier Givens rotations
                        const double t = cs(i) * Hm(i, j) + sn(i) * Hm(i + 1, j);
                        Hm(i + 1, j) = -sn(i) * Hm(i, j) + cs(i) * Hm(i + 1, j);
                        Hm(i, j) = t;
                    }
                    const double d = std::hypot(Hm(j, j), Hm(j + 1, j));
                    steps = j + 1;
                    if (!(d > 0.0) || !std::isfinite(d)) { steps = j; break; }
                    cs(j) = Hm(j, j) / d, sn(j) = Hm(j + 1, j) / d;
                    const double wn = Hm(j + 1, j);
                    Hm(j, j) = d, Hm(j + 1, j) = 0.0;
                    g(j + 1) = -sn(j) * g(j), g(j) = cs(j) * g(j);
                    if (!(wn > 1e-300)) break;  // exact solution in the Krylov space
                    V.push_back(w / wn);
                    if (std::abs(g(j + 1)) <= 1e-14 * beta) break;
                }
                if (steps == 0) continue;
                const Eigen::VectorXd y = Hm.topLeftCorner(steps, steps).triangularView<Eigen::Upper>().solve(g.head(steps));
                Eigen::VectorXd u = Eigen::VectorXd::Zero(n + m);
                for (int i = 0; i < steps; ++i) u += y(i) * V[size_t(i)];
                xi.col(c) += applyInverse(Eigen::MatrixXd(u)).col(0);
            }
            kktResidual(xi, res);
            const Assessment a = assess(xi, res);
            if (!std::isfinite(a.residual)) return;
            if (a.stationary && a.residual < residualOut) {
                residualOut = a.residual, worstOut = a.worst;
                iterationsOut += uint32_t(kGmresSteps);
                xOut = xi;
            }
            if (a.stationary && a.residual <= kGoodEnough) return;
        }
    };
    bool usedKrylov = false;
    auto attempt = [&](double relativeEps, Eigen::MatrixXd& xOut, double& residualOut,
                       uint32_t& worstOut, uint32_t& iterationsOut) {
        const double eps = relativeEps / meanDiag;
        if (analysed) ldlt.factorize(H + (1.0 / eps) * AtA);
        const bool useLU = !analysed || ldlt.info() != Eigen::Success;
        Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
        if (useLU) {
            const Eigen::SparseMatrix<double> regularised = assembleKKT(eps);
            lu.analyzePattern(regularised);
            lu.factorize(regularised);
            if (lu.info() != Eigen::Success) return;
        }
        // all three coordinates at once (one multi-column triangular solve)
        auto applyInverse = [&](const Eigen::MatrixXd& b) -> Eigen::MatrixXd {
            if (useLU) return lu.solve(b);
            Eigen::MatrixXd d(n + m, b.cols());
            d.topRows(n) = ldlt.solve(b.topRows(n) + (1.0 / eps) * (At * b.bottomRows(m)));
            d.bottomRows(m) = (1.0 / eps) * (A * d.topRows(n) - b.bottomRows(m));
            return d;
        };
        // iterative refinement on the exact KKT system [H A^T; A 0] [delta; y] = [0; r]
        // (restarted GMRES from the start was no faster where this converges; gmresRefine takes
        // over where it crawls)
        Eigen::MatrixXd xi = Eigen::MatrixXd::Zero(n + m, 3), res = rhs;
        double best = HUGE_VAL, previous = HUGE_VAL;
        Eigen::MatrixXd xBest;  // the iterate with the smallest residual, where GMRES starts
        for (int it = 0; it < kMaxSlowIterations; ++it) {
            xi += applyInverse(res);
            kktResidual(xi, res);
            const Assessment a = assess(xi, res);
            const double rel = a.residual;
            const bool stationary = a.stationary;
            const uint32_t worst = a.worst;
            if (options.progress) options.progress("solving", std::min(1.0, it / 20.0));
            if (!std::isfinite(rel)) break;
            if (rel < best) best = rel, xBest = xi;
            if (stationary && rel < residualOut) {
                residualOut = rel, worstOut = worst, iterationsOut = uint32_t(it + 1);
                xOut = xi;
            }
            if (stationary && rel <= kTolerance) break;
            if (rel > 1e3 * best) break;  // diverging: the factorisation is too inaccurate
            // stop when refinement no longer gains (nearly dependent equations converge slowly)
            if (it % 10 == 9) {
                if (best > 0.99 * previous) break;
                // past kMaxIterations, go on only while the rate of the last 10 steps reaches
                // kSlowTarget within kMaxSlowIterations (CGAL's cheese.off crawls at 0.983 per
                // step and stood at 2.3e-9 after 100, above the builder's 1e-9; it goes on to
                // 3.6e-10, where the rate slows further and the projection stops it)
                if (it + 1 >= kMaxIterations) {
                    const double rate = best / previous;
                    const double needed = best <= kSlowTarget ? 0.0 : 10.0 * std::log(kSlowTarget / best) / std::log(rate);
                    if (best <= kSlowTarget || it + 1 + needed > kMaxSlowIterations) break;
                }
                previous = best;
            }
        }
        if (residualOut > kGoodEnough && std::isfinite(best) && best < kGmresFrom) {
            usedKrylov = true;
            gmresRefine(applyInverse, xBest, residualOut, worstOut, iterationsOut, xOut);
        }
    };
    if (m > 0) {
        double bestResidual = HUGE_VAL;
        for (double relativeEps : kRegularisations) {
            attempt(relativeEps, x, bestResidual, out.worstEquation, out.iterations);
            // after GMRES, a residual well inside the builder's 1e-9 is final: GMRES stalls
            // where the factorisation's accuracy ends, and the larger regularisations only
            // repeat the crawl (cheese.off: 2.0e-10 after the first, 90 s for all four)
            if (bestResidual <= kGoodEnough || (usedKrylov && bestResidual <= kKrylovGoodEnough)) break;
        }
        if (bestResidual < HUGE_VAL) out.residual = bestResidual;
    } else if (hasLinearTerm && n > 0) {
        // no equations: the energy's minimum, H delta = -linear
        Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> llt(H);
        if (llt.info() == Eigen::Success) x.topRows(n) = llt.solve(-linear);
    }
    const Eigen::MatrixXd delta = x.topRows(n);
    for (int c = 0; c < n; ++c) {
        const uint32_t i = part.unknowns[size_t(c)];
        points[i] += glm::dvec3(delta(c, 0), delta(c, 1), delta(c, 2));
        column[i] = -1;
    }
    return out;
}

SolvePart wholeMesh(const SolveInput& in) {
    SolvePart whole;
    whole.faces.resize(in.layout->faceCount);
    for (uint32_t t = 0; t < whole.faces.size(); ++t) whole.faces[t] = t;
    whole.equations.resize(in.equations->size());
    for (uint32_t i = 0; i < whole.equations.size(); ++i) whole.equations[i] = i;
    for (uint32_t i = 0; i < in.isUnknown.size(); ++i)
        if (in.isUnknown[i]) whole.unknowns.push_back(i);
    return whole;
}

SolveOutput solveG1(const SolveInput& in, std::vector<glm::dvec3> points, const G1Options& options) {
    const uint32_t faceCount = in.layout->faceCount;
    const uint32_t partFaces = options.partFaces;
    SolveOutput out;
    if (partFaces > 0 && faceCount > kPartsFrom * uint64_t(partFaces)) {
        if (std::optional<SolveOutput> parts = solveInParts(in, points, options)) return std::move(*parts);
    }
    const SolvePart whole = wholeMesh(in);
    std::vector<int32_t> column(points.size(), -1);
    const ScopedBlasThreads blasThreads(options.solverThreads);
    const std::vector<glm::dvec3> defaults = points;
    const PartOutput part = solvePart(in, whole, defaults, points, column, options);
    out.points = std::move(points);
    out.iterations = part.iterations;
    out.residual = part.residual;
    out.worstEquation = part.worstEquation;
    return out;
}

} // namespace quintess::g1
