// The G1 solve: one sparse equality-constrained least-squares problem for the inner points.
//
// Unknowns: the two middle points of every interior non-crease boundary curve and the six
// interior points of every patch, as displacements delta from their defaults (g1_defaults.cpp).
// Objective, summed over patches: thinPlateWeight * area * E_tp(delta) + pullWeight * |delta|^2,
// with E_tp the exact thin-plate energy of the patch's change (g1_energy.cpp). Constraints: every
// equation alpha = 1..3+d of every G1 edge (Jiang, section 3, equation (3-2); g1_equations.cpp),
// one scalar row shared by x, y and z. Where the paper solves the equations edge by edge in
// closed form, (3-3) to (3-6), all of them are solved at once here (docs/CONCEPTS.md, "The G1
// solve"; the KKT solve itself is g1_kkt.cpp). Big meshes are solved in parts (g1_parts.cpp),
// each part by solvePart below.
#include <algorithm>
#include <cmath>

#ifdef QUINTESS_HAVE_CHOLMOD
#include <dlfcn.h>
#endif

#include "g1_internal.h"
#include "g1_kkt.h"

namespace quintess::g1 {

namespace {

// The objective of a part over its unknowns (column[point] >= 0): per patch, the thin-plate
// energy of its change over its fairing triangle and the pull of its unknowns. Points that are
// not unknowns but differ from their defaults (fixed by a part solved before) give the linear
// term; in a whole-mesh solve there is none.
Objective assembleObjective(const SolveInput& in, const SolvePart& part,
                            const std::vector<glm::dvec3>& defaults, const std::vector<glm::dvec3>& points,
                            const std::vector<int32_t>& column, const G1Options& options) {
    const TriangleMesh& mesh = *in.mesh;
    const Layout& layout = *in.layout;
    const int n = int(part.unknowns.size());
    std::vector<Eigen::Triplet<double>> hTriplets;
    hTriplets.reserve(part.faces.size() * 36 + size_t(n));
    const auto& bary = patchBary();
    Objective objective;
    objective.linear = Eigen::MatrixXd::Zero(n, 3);
    Eigen::MatrixXd& linear = objective.linear;
    for (const uint32_t t : part.faces) {
        const auto& tri = mesh.triangles[t];
        const std::array<glm::dvec3, 3> q =
            fairingTriangle(mesh.positions[tri[0]], mesh.positions[tri[1]], mesh.positions[tri[2]]);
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
                objective.hasLinearTerm = true;
            }
            for (int b = 0; b < count; ++b)
                hTriplets.emplace_back(col[a], col[b],
                                       options.thinPlateWeight * area * K[local[a] * 21 + local[b]]);
            // boundary-curve points are numbered before the faces' interior points
            const bool onCurve = part.unknowns[size_t(col[a])] < layout.faceBase(0);
            hTriplets.emplace_back(col[a], col[a],
                                   options.pullWeight * (onCurve ? options.curvePullFactor : 1.0));
        }
    }
    objective.H.resize(n, n);
    objective.H.setFromTriplets(hTriplets.begin(), hTriplets.end());
    return objective;
}

// The part's equations over its unknowns, A delta = r, each row scaled to unit norm (the fixed
// points' terms go to r); residuals are measured relative to the length of the row's edge.
Constraints assembleConstraints(const SolveInput& in, const SolvePart& part,
                                const std::vector<glm::dvec3>& points, const std::vector<int32_t>& column) {
    const int m = int(part.equations.size());
    std::vector<Eigen::Triplet<double>> aTriplets;
    Constraints constraints;
    constraints.r.resize(m, 3);
    constraints.rowScale.resize(size_t(m));
    for (int row = 0; row < m; ++row) {
        const uint32_t global = part.equations[size_t(row)];
        const Equation& eq = (*in.equations)[global];
        double norm2 = 0.0;
        for (const auto& term : eq.terms) norm2 += term.second * term.second;
        const double inv = 1.0 / std::sqrt(norm2);
        glm::dvec3 rhs(0.0);
        for (const auto& [idx, w] : eq.terms) {
            rhs -= (w * inv) * points[idx];
            if (column[idx] >= 0) aTriplets.emplace_back(row, column[idx], w * inv);
        }
        constraints.r(row, 0) = rhs.x, constraints.r(row, 1) = rhs.y, constraints.r(row, 2) = rhs.z;
        constraints.rowScale[size_t(row)] = in.rowScale[global];
    }
    constraints.A.resize(m, int(part.unknowns.size()));
    constraints.A.setFromTriplets(aTriplets.begin(), aTriplets.end());
    return constraints;
}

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
    const int n = int(part.unknowns.size()), m = int(part.equations.size());
    for (int c = 0; c < n; ++c) column[part.unknowns[size_t(c)]] = c;
    Objective objective = assembleObjective(in, part, defaults, points, column, options);
    Constraints constraints = assembleConstraints(in, part, points, column);
    if (options.progress) options.progress("factorising", 0.0);
    const KktSystem system(std::move(objective), std::move(constraints));

    // the defaults' residual stands where no solution is found
    PartOutput out;
    KktSolution best;
    best.x = Eigen::MatrixXd::Zero(n + m, 3);
    const double initialResidual = m ? system.rowResidual(system.constraints.r, best.worstRow) : 0.0;
    if (m > 0) {
        solveKkt(system, best, options.progress);
    } else if (system.objective.hasLinearTerm && n > 0) {
        // no equations: the energy's minimum, H delta = -linear
        Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> llt(system.objective.H);
        if (llt.info() == Eigen::Success) best.x.topRows(n) = llt.solve(-system.objective.linear);
    }
    out.residual = best.residual < HUGE_VAL ? best.residual : initialResidual;
    out.worstEquation = m ? part.equations[best.worstRow] : 0u;
    out.iterations = best.iterations;

    const Eigen::MatrixXd delta = best.x.topRows(n);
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

struct PoseSolver::State {
    bool reuse = false;
    // the system the preconditioner was last factorised for (it reads that system's A)
    std::unique_ptr<KktSystem> factorised;
    KktPreconditioner preconditioner;
    bool analysed = false;
    double relativeEps = 0.0;  ///< the regularisation that solved the first pose
};

PoseSolver::PoseSolver(bool reuse) : state_(std::make_unique<State>()) { state_->reuse = reuse; }
PoseSolver::~PoseSolver() = default;

SolveOutput PoseSolver::solve(const SolveInput& in, std::vector<glm::dvec3> points, const G1Options& options,
                              bool& refactorised) {
    // a pose is done when its residual is well inside the builder's 1e-9
    constexpr double kPoseTarget = 1e-10;
    State& st = *state_;
    refactorised = false;
    const SolvePart whole = wholeMesh(in);
    const int n = int(whole.unknowns.size()), m = int(whole.equations.size());
    std::vector<int32_t> column(points.size(), -1);
    for (int c = 0; c < n; ++c) column[whole.unknowns[size_t(c)]] = c;
    const std::vector<glm::dvec3> defaults = points;
    auto system = std::make_unique<KktSystem>(assembleObjective(in, whole, defaults, points, column, options),
                                              assembleConstraints(in, whole, points, column));
    const ScopedBlasThreads blasThreads(options.solverThreads);
    KktSolution best;
    best.x = Eigen::MatrixXd::Zero(n + m, 3);
    SolveOutput out;
    const double initialResidual = m ? system->rowResidual(system->constraints.r, best.worstRow) : 0.0;
    if (m > 0) {
        bool solved = false;
        if (st.reuse && st.factorised && st.factorised->n == n && st.factorised->m == m) {
            refine(*system, st.preconditioner, best, options.progress);
            solved = best.residual <= kPoseTarget;
        }
        if (!solved) {
            if (!st.analysed) {
                st.preconditioner.analyse(*system);  // false: LU only, which factorise() handles
                st.analysed = true;
            }
            refactorised = true;
            if (st.relativeEps > 0.0 && st.preconditioner.factorise(*system, st.relativeEps / system->meanDiagonal())) {
                refine(*system, st.preconditioner, best, options.progress);
                solved = best.residual <= kPoseTarget;
            }
            if (!solved) {
                const double used = solveKktWith(*system, st.preconditioner, best, options.progress);
                if (st.relativeEps == 0.0) st.relativeEps = used;
            }
            st.factorised = std::move(system);
        }
    }
    out.residual = best.residual < HUGE_VAL ? best.residual : initialResidual;
    out.worstEquation = m ? whole.equations[best.worstRow] : 0u;
    out.iterations = best.iterations;
    for (int c = 0; c < n; ++c) {
        const uint32_t i = whole.unknowns[size_t(c)];
        points[i] += glm::dvec3(best.x(c, 0), best.x(c, 1), best.x(c, 2));
    }
    out.points = std::move(points);
    return out;
}

} // namespace quintess::g1
