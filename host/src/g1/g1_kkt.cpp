// The KKT system of one part of the G1 solve, solved exactly by refinement with the regularised
// system as approximate inverse: the method of multipliers (Hestenes 1969, Powell 1969) written
// as refinement, exact even where A is rank deficient. Richardson's iteration first, restarted
// GMRES on the same preconditioner where it crawls. docs/CONCEPTS.md, "The G1 solve".
#include "g1_kkt.h"

#include <algorithm>
#include <cmath>

namespace quintess::g1 {

namespace {
// Regularisations eps relative to the mean diagonal of H, tried in this order; each was added
// for a mesh the others failed (docs/CONCEPTS.md, "The G1 solve").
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
// GMRES after a stalled refinement: restart length, restarts, and the largest relative residual
// it starts from (above, the factorisation is not worth refining).
constexpr int kGmresSteps = 40;
constexpr int kGmresRestarts = 4;
constexpr double kGmresFrom = 1e-4;
// After GMRES, a residual this far inside the builder's 1e-9 is final: GMRES stalls where the
// factorisation's accuracy ends, and larger regularisations only repeat the crawl.
constexpr double kKrylovGoodEnough = 2.5e-10;
} // namespace

KktSystem::KktSystem(Objective objectiveIn, Constraints constraintsIn)
    : n(int(objectiveIn.H.rows())), m(int(constraintsIn.A.rows())), objective(std::move(objectiveIn)),
      constraints(std::move(constraintsIn)) {
    rhs.resize(n + m, 3);
    rhs.topRows(n) = -objective.linear;
    rhs.bottomRows(m) = constraints.r;
    At = constraints.A.transpose();
    AtA = At * constraints.A;
}

double KktSystem::meanDiagonal() const {
    double mean = 0.0;
    for (int i = 0; i < n; ++i) mean += objective.H.coeff(i, i);
    return n ? mean / n : 1.0;
}

void KktSystem::residual(const Eigen::MatrixXd& x, Eigen::MatrixXd& res) const {
    res.topRows(n) = -(objective.H * x.topRows(n) + At * x.bottomRows(m));
    if (objective.hasLinearTerm) res.topRows(n) -= objective.linear;
    res.bottomRows(m) = constraints.r - constraints.A * x.topRows(n);
}

Eigen::VectorXd KktSystem::product(const Eigen::VectorXd& v) const {
    Eigen::VectorXd product(n + m);
    product.head(n) = objective.H * v.head(n) + At * v.tail(m);
    product.tail(m) = constraints.A * v.head(n);
    return product;
}

// Assembled only for the LU fallback: the refinement's residuals come from H, A and A^T
// (assembling it cost about 15% of a 20k-face build).
Eigen::SparseMatrix<double> KktSystem::regularised(double eps) const {
    const Eigen::SparseMatrix<double>& H = objective.H;
    const Eigen::SparseMatrix<double>& A = constraints.A;
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(size_t(H.nonZeros() + 2 * A.nonZeros() + m));
    for (int k = 0; k < H.outerSize(); ++k)
        for (Eigen::SparseMatrix<double>::InnerIterator itH(H, k); itH; ++itH)
            triplets.emplace_back(int(itH.row()), int(itH.col()), itH.value());
    for (int k = 0; k < A.outerSize(); ++k)
        for (Eigen::SparseMatrix<double>::InnerIterator itA(A, k); itA; ++itA) {
            triplets.emplace_back(n + int(itA.row()), int(itA.col()), itA.value());
            triplets.emplace_back(int(itA.col()), n + int(itA.row()), itA.value());
        }
    for (int row = 0; row < m; ++row) triplets.emplace_back(n + row, n + row, -eps);
    Eigen::SparseMatrix<double> kkt(n + m, n + m);
    kkt.setFromTriplets(triplets.begin(), triplets.end());
    return kkt;
}

double KktSystem::rowResidual(const Eigen::MatrixXd& rows, uint32_t& worstRow) const {
    double maxRel = 0.0;
    for (int row = 0; row < m; ++row) {
        const double rel = rows.row(row).cwiseAbs().maxCoeff() / constraints.rowScale[size_t(row)];
        if (rel > maxRel) maxRel = rel, worstRow = uint32_t(row);
    }
    return maxRel;
}

Assessment KktSystem::assess(const Eigen::MatrixXd& x, const Eigen::MatrixXd& res) const {
    Assessment a;
    a.residual = rowResidual(res.bottomRows(m), a.worstRow);
    double scale = (objective.H * x.topRows(n)).cwiseAbs().maxCoeff();
    if (objective.hasLinearTerm) scale = std::max(scale, objective.linear.cwiseAbs().maxCoeff());
    a.stationary = res.topRows(n).cwiseAbs().maxCoeff() <= kStationarity * scale;
    return a;
}

KktPreconditioner::KktPreconditioner() {
#ifdef QUINTESS_HAVE_CHOLMOD
    // AMD ordering only: CHOLMOD's default also tries METIS and keeps the better one, which took
    // longer than it saved (docs/PERFORMANCE.md)
    cholesky_.cholmod().nmethods = 1;
    cholesky_.cholmod().method[0].ordering = CHOLMOD_AMD;
    // silent: "matrix not positive definite" is a status the LU fallback handles, and CHOLMOD
    // printed it on stdout
    cholesky_.cholmod().print = 0;
#endif
}

KktPreconditioner::~KktPreconditioner() = default;

bool KktPreconditioner::analyse(const KktSystem& system) {
    cholesky_.analyzePattern(system.objective.H + system.AtA);
    // (CHOLMOD's factorize dereferences the factor of a failed analysis: never call it then)
    analysed_ = cholesky_.info() == Eigen::Success;
    return analysed_;
}

bool KktPreconditioner::factorise(const KktSystem& system, double eps) {
    factorised_ = nullptr;
    eps_ = eps;
    lu_.reset();
    if (analysed_) {
        cholesky_.factorize(system.objective.H + (1.0 / eps) * system.AtA);
        if (cholesky_.info() == Eigen::Success) {
            factorised_ = &system;
            return true;
        }
    }
    const Eigen::SparseMatrix<double> regularised = system.regularised(eps);
    lu_ = std::make_unique<Eigen::SparseLU<Eigen::SparseMatrix<double>>>();
    lu_->analyzePattern(regularised);
    lu_->factorize(regularised);
    if (lu_->info() != Eigen::Success) {
        lu_.reset();
        return false;
    }
    factorised_ = &system;
    return true;
}

// With Cholesky: the regularised system's Schur complement form, d_delta = K^-1 (b_delta +
// A^T b_y / eps), d_y = (A d_delta - b_y) / eps.
Eigen::MatrixXd KktPreconditioner::apply(const Eigen::MatrixXd& b) const {
    if (lu_) return lu_->solve(b);
    const int n = factorised_->n, m = factorised_->m;
    Eigen::MatrixXd d(n + m, b.cols());
    d.topRows(n) = cholesky_.solve(b.topRows(n) + (1.0 / eps_) * (factorised_->At * b.bottomRows(m)));
    d.bottomRows(m) = (1.0 / eps_) * (factorised_->constraints.A * d.topRows(n) - b.bottomRows(m));
    return d;
}

Eigen::MatrixXd refineRichardson(const KktSystem& system, const KktPreconditioner& preconditioner,
                                 KktSolution& best, double& smallest, const Progress& progress) {
    Eigen::MatrixXd xi = Eigen::MatrixXd::Zero(system.n + system.m, 3), res = system.rhs;
    double previous = HUGE_VAL;
    smallest = HUGE_VAL;
    Eigen::MatrixXd xSmallest;
    for (int it = 0; it < kMaxSlowIterations; ++it) {
        xi += preconditioner.apply(res);
        system.residual(xi, res);
        const Assessment a = system.assess(xi, res);
        const double rel = a.residual;
        if (progress) progress("solving", std::min(1.0, it / 20.0));
        if (!std::isfinite(rel)) break;
        if (rel < smallest) smallest = rel, xSmallest = xi;
        if (a.stationary && rel < best.residual) {
            best.residual = rel, best.worstRow = a.worstRow, best.iterations = uint32_t(it + 1);
            best.x = xi;
        }
        if (a.stationary && rel <= kTolerance) break;
        if (rel > 1e3 * smallest) break;  // diverging: the factorisation is too inaccurate
        // stop when refinement no longer gains (nearly dependent equations converge slowly)
        if (it % 10 == 9) {
            if (smallest > 0.99 * previous) break;
            // past kMaxIterations, go on only while the rate of the last 10 steps reaches
            // kSlowTarget within kMaxSlowIterations
            if (it + 1 >= kMaxIterations) {
                const double rate = smallest / previous;
                const double needed =
                    smallest <= kSlowTarget ? 0.0 : 10.0 * std::log(kSlowTarget / smallest) / std::log(rate);
                if (smallest <= kSlowTarget || it + 1 + needed > kMaxSlowIterations) break;
            }
            previous = smallest;
        }
    }
    return xSmallest;
}

void refineGmres(const KktSystem& system, const KktPreconditioner& preconditioner, Eigen::MatrixXd x,
                 KktSolution& best) {
    const int size = system.n + system.m;
    Eigen::MatrixXd res(size, 3);
    for (int restart = 0; restart < kGmresRestarts; ++restart) {
        for (int c = 0; c < 3; ++c) {  // the coordinates are independent systems
            // (one column's product, not residual()'s three: the rounding differs, and nearly
            // singular systems such as mpi_triang.off's amplify it)
            const Eigen::VectorXd r0 = system.rhs.col(c) - system.product(x.col(c));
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
                const Eigen::VectorXd z = preconditioner.apply(Eigen::MatrixXd(V[size_t(j)])).col(0);
                Eigen::VectorXd w = system.product(z);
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
                if (!(d > 0.0) || !std::isfinite(d)) {
                    steps = j;
                    break;
                }
                cs(j) = Hm(j, j) / d, sn(j) = Hm(j + 1, j) / d;
                const double wn = Hm(j + 1, j);
                Hm(j, j) = d, Hm(j + 1, j) = 0.0;
                g(j + 1) = -sn(j) * g(j), g(j) = cs(j) * g(j);
                if (!(wn > 1e-300)) break;  // exact solution in the Krylov space
                V.push_back(w / wn);
                if (std::abs(g(j + 1)) <= 1e-14 * beta) break;
            }
            if (steps == 0) continue;
            const Eigen::VectorXd y =
                Hm.topLeftCorner(steps, steps).triangularView<Eigen::Upper>().solve(g.head(steps));
            Eigen::VectorXd u = Eigen::VectorXd::Zero(size);
            for (int i = 0; i < steps; ++i) u += y(i) * V[size_t(i)];
            x.col(c) += preconditioner.apply(Eigen::MatrixXd(u)).col(0);
        }
        system.residual(x, res);
        const Assessment a = system.assess(x, res);
        if (!std::isfinite(a.residual)) return;
        if (a.stationary && a.residual < best.residual) {
            best.residual = a.residual, best.worstRow = a.worstRow;
            best.iterations += uint32_t(kGmresSteps);
            best.x = x;
        }
        if (a.stationary && a.residual <= kGoodEnough) return;
    }
}

// Richardson, then GMRES where it crawls; true when GMRES ran.
bool refine(const KktSystem& system, const KktPreconditioner& preconditioner, KktSolution& best,
            const Progress& progress) {
    double smallest = HUGE_VAL;
    const Eigen::MatrixXd xSmallest = refineRichardson(system, preconditioner, best, smallest, progress);
    if (best.residual > kGoodEnough && std::isfinite(smallest) && smallest < kGmresFrom) {
        refineGmres(system, preconditioner, xSmallest, best);
        return true;
    }
    return false;
}

double solveKktWith(const KktSystem& system, KktPreconditioner& preconditioner, KktSolution& best,
                    const Progress& progress) {
    const double meanDiagonal = system.meanDiagonal();
    // The smaller eps, the faster the refinement converges on nearly dependent equations but
    // the less accurate the factorisation: the smallest first, larger ones where the refinement
    // stalls above the tolerance or diverges.
    bool usedKrylov = false;
    double used = 0.0;
    for (const double relativeEps : kRegularisations) {
        if (preconditioner.factorise(system, relativeEps / meanDiagonal)) {
            const double before = best.residual;
            usedKrylov = refine(system, preconditioner, best, progress) || usedKrylov;
            if (best.residual < before) used = relativeEps;
        }
        if (best.residual <= kGoodEnough || (usedKrylov && best.residual <= kKrylovGoodEnough)) break;
    }
    return used;
}

void solveKkt(const KktSystem& system, KktSolution& best, const Progress& progress) {
    KktPreconditioner preconditioner;
    preconditioner.analyse(system);
    solveKktWith(system, preconditioner, best, progress);
}

} // namespace quintess::g1
