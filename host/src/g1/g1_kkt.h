// Internal: the KKT system of one part of the G1 solve, its approximate inverse, and the
// refinement that solves it exactly (g1_kkt.cpp). Nothing here knows about patches: the G1
// assembly is in g1_solve.cpp. docs/CONCEPTS.md ("The G1 solve") gives the method and why.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Sparse>
#ifdef QUINTESS_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

namespace quintess::g1 {

/// Minimise 1/2 delta^T H delta + linear . delta: H (n x n, symmetric positive semidefinite) and
/// the linear term (n x 3, one column per coordinate; all zero unless hasLinearTerm).
struct Objective {
    Eigen::SparseMatrix<double> H;
    Eigen::MatrixXd linear;
    bool hasLinearTerm = false;
};

/// Subject to A delta = r: A (m x n), r (m x 3). A residual is measured per row, relative to
/// that row's rowScale.
struct Constraints {
    Eigen::SparseMatrix<double> A;
    Eigen::MatrixXd r;
    std::vector<double> rowScale;
};

/// How good an iterate is: the largest relative row residual and its row, and whether it is
/// stationary (|H delta + linear + A^T y| within a small fraction of |H delta| and |linear|;
/// an inaccurate factorisation meets the constraints but not the minimum).
struct Assessment {
    double residual = HUGE_VAL;
    uint32_t worstRow = 0;
    bool stationary = false;
};

/// The KKT system [H A^T; A 0] [delta; y] = [-linear; r] of an objective and its constraints,
/// for three right-hand sides (x, y and z) at once.
struct KktSystem {
    KktSystem(Objective objective, Constraints constraints);

    int n = 0, m = 0;                   ///< unknowns, equations
    Objective objective;
    Constraints constraints;
    Eigen::SparseMatrix<double> At;     ///< A^T
    Eigen::SparseMatrix<double> AtA;    ///< A^T A
    Eigen::MatrixXd rhs;                ///< [-linear; r], (n + m) x 3

    /// The mean of H's diagonal (1 without unknowns): the scale of a regularisation.
    double meanDiagonal() const;
    /// res = rhs - [H A^T; A 0] x, for the three columns.
    void residual(const Eigen::MatrixXd& x, Eigen::MatrixXd& res) const;
    /// [H A^T; A 0] v, for one column.
    Eigen::VectorXd product(const Eigen::VectorXd& v) const;
    /// The regularised KKT matrix [H A^T; A -eps I], assembled.
    Eigen::SparseMatrix<double> regularised(double eps) const;
    /// The largest row residual of `rows` (m x 3) relative to its rowScale, and its row.
    double rowResidual(const Eigen::MatrixXd& rows, uint32_t& worstRow) const;
    /// The measures of iterate x with residual res (from residual()).
    Assessment assess(const Eigen::MatrixXd& x, const Eigen::MatrixXd& res) const;
};

/// The best stationary iterate found so far, by its row residual.
struct KktSolution {
    Eigen::MatrixXd x;                  ///< [delta; y], (n + m) x 3
    double residual = HUGE_VAL;
    uint32_t worstRow = 0;
    uint32_t iterations = 0;            ///< refinement steps that led to it
};

/// An approximate inverse of a KKT system: the exact inverse of the regularised matrix
/// [H A^T; A -eps I] of the system it was last factorised for, applied through the symmetric
/// positive definite K = H + A^T A / eps (sparse Cholesky) or, where that fails, through LU of
/// the regularised KKT matrix.
/// analyse() once per sparsity pattern of H + A^T A, factorise() for every eps and every new
/// system of that pattern. apply() inverts the last factorised system, so that factorisation
/// can precondition a refinement on a slightly different system too; it reads that system's
/// A, so the system must outlive the factorisation's use.
class KktPreconditioner {
  public:
    KktPreconditioner();
    ~KktPreconditioner();
    KktPreconditioner(const KktPreconditioner&) = delete;
    KktPreconditioner& operator=(const KktPreconditioner&) = delete;

    /// The symbolic analysis (fill-reducing ordering) of the pattern of H + A^T A. False when
    /// it failed: factorise() then uses LU only.
    bool analyse(const KktSystem& system);
    /// The numeric factorisation for the regularisation eps (absolute): Cholesky of K where the
    /// pattern was analysed and K is positive definite to working accuracy, else LU. False when
    /// neither succeeded (apply() must not be called then).
    bool factorise(const KktSystem& system, double eps);
    /// [H A^T; A -eps I]^-1 b of the factorised system, for any number of columns at once.
    Eigen::MatrixXd apply(const Eigen::MatrixXd& b) const;

  private:
#ifdef QUINTESS_HAVE_CHOLMOD
    using Cholesky = Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>>;
#else
    using Cholesky = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>;
#endif
    Cholesky cholesky_;                 ///< of K = H + A^T A / eps
    bool analysed_ = false;
    std::unique_ptr<Eigen::SparseLU<Eigen::SparseMatrix<double>>> lu_;  ///< where Cholesky failed
    const KktSystem* factorised_ = nullptr;
    double eps_ = 0.0;
};

using Progress = std::function<void(const char* stage, double fraction)>;

/// Richardson's iteration on the exact system, x += P (rhs - K x) from x = 0 with P the
/// preconditioner, until it converges, stalls or diverges. Offers every stationary iterate to
/// `best`. Returns the iterate with the smallest row residual, stationary or not (where GMRES
/// can take over), and sets `smallest` to that residual.
Eigen::MatrixXd refineRichardson(const KktSystem& system, const KktPreconditioner& preconditioner,
                                 KktSolution& best, double& smallest, const Progress& progress);

/// Restarted GMRES on the exact system from x, right-preconditioned by the preconditioner, one
/// column at a time: removes the few slow modes on which Richardson's iteration crawls. Offers
/// the iterate after every restart to `best`.
void refineGmres(const KktSystem& system, const KktPreconditioner& preconditioner,
                 Eigen::MatrixXd x, KktSolution& best);

/// Solves a system with m > 0: analyses it once, then for each regularisation in turn
/// (smallest first) factorises and refines, until the residual is small enough. `best.x`
/// (zero of the system's size, unless a start is known) keeps its value when no stationary
/// iterate was found.
void solveKkt(const KktSystem& system, KktSolution& best, const Progress& progress);

/// solveKkt with the caller's preconditioner, already analysed for the system's pattern (it
/// stays factorised for the last regularisation tried). Returns the relative regularisation
/// (of kRegularisations) that gave `best`, or 0 when none improved it.
double solveKktWith(const KktSystem& system, KktPreconditioner& preconditioner, KktSolution& best,
                    const Progress& progress);

/// One refinement with the preconditioner as it is (factorised for this system, or for another
/// of the same size, which then serves as an approximate inverse): Richardson's iteration, and
/// GMRES where it crawls. Returns whether GMRES ran.
bool refine(const KktSystem& system, const KktPreconditioner& preconditioner, KktSolution& best,
            const Progress& progress);

} // namespace quintess::g1
