// Measurements of a built rational BB spline (Fang & Zhu; docs/PAPERS.md):
// interpolation (section 3, property (1)), C2 continuity across joins (property (2)), the
// natural end condition (bb_end_conditions.cpp) and the denominator minimum (bb_denominator.cpp).
// Everything is recomputed from the patch table and its PatchSource, so `quintess check` needs
// nothing but the patch file. Joins are sampled, not proven: the proof is the paper's, the
// measurement guards the implementation.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "quintess/bb_spline.h"
#include "quintess/evaluate.h"

namespace quintess {
namespace {

double maxAbs(const glm::dvec3& a) { return std::max({std::abs(a.x), std::abs(a.y), std::abs(a.z)}); }
double dist(const glm::dvec3& a, const glm::dvec3& b) { return glm::length(a - b); }

} // namespace

Result<BBCheckReport> checkBBSpline(const PatchTable& t, const BBCheckOptions& options) {
    if (t.type != PatchType::BBSurface && t.type != PatchType::BBCurve)
        return Error{"not a BB spline patch table"};
    const bool curve = t.type == PatchType::BBCurve;
    const PatchSource& s = t.source;
    const uint32_t rows = s.rows, cols = s.cols;
    if (curve && rows != 1) return Error{"BB curve: source rows must be 1, found " + std::to_string(rows)};
    if (cols < bbMinPoints(s.endU) || (!curve && rows < bbMinPoints(s.endV)))
        return Error{"source grid " + std::to_string(rows) + " x " + std::to_string(cols) +
                     " is too small for its end conditions"};
    if (s.points.size() != size_t(rows) * cols)
        return Error{"source holds " + std::to_string(s.points.size()) + " points, expected rows x cols = " +
                     std::to_string(size_t(rows) * cols)};
    const uint32_t patchesU = bbPatchCount(cols, s.endU);
    const uint32_t patchesV = curve ? 1 : bbPatchCount(rows, s.endV);
    if (size_t(patchesU) * patchesV != t.patchCount())
        return Error{"patch count " + std::to_string(t.patchCount()) + " does not match the grid (" +
                     std::to_string(patchesV) + " x " + std::to_string(patchesU) + " patches expected)"};

    BBCheckReport rep;
    rep.patches = t.patchCount();
    double scale = boundingBox(t).diagonal();
    if (!(scale > 0.0)) scale = 1.0; // all points equal: report absolute values
    auto patch = [&](uint32_t pv, uint32_t pu) { return pv * patchesU + pu; };
    auto eval = [&](uint32_t p, double u, double v) { return evaluatePatch(t, {p, u, v}, 2); };

    // ---- interpolation: every patch corner against the grid point it maps to ----
    std::vector<char> seen(s.points.size(), 0);
    for (uint32_t pv = 0; pv < patchesV; ++pv)
        for (uint32_t pu = 0; pu < patchesU; ++pu)
            for (int b = 0; b < (curve ? 1 : 2); ++b)
                for (int a = 0; a < 2; ++a) {
                    const uint32_t r = curve ? 0 : (bbPatchStartPoint(pv, rows, s.endV) + b) % rows;
                    const uint32_t c = (bbPatchStartPoint(pu, cols, s.endU) + a) % cols;
                    const size_t i = size_t(r) * cols + c;
                    seen[i] = 1;
                    const glm::dvec3 p = evaluatePatch(t, {patch(pv, pu), double(a), double(b)}, 0).position;
                    rep.interpMaxError = std::max(rep.interpMaxError, dist(p, s.points[i]) / scale);
                }
    rep.interpolatedPoints = uint32_t(std::count(seen.begin(), seen.end(), 1));

    // ---- joins: value and all first and second partials from both sides ----
    auto compare = [&](const PatchSample& x, const PatchSample& y) {
        rep.c0MaxJump = std::max(rep.c0MaxJump, dist(x.position, y.position) / scale);
        rep.c1MaxJump = std::max({rep.c1MaxJump, maxAbs(x.du - y.du) / scale, maxAbs(x.dv - y.dv) / scale});
        rep.c2MaxJump = std::max({rep.c2MaxJump, maxAbs(x.duu - y.duu) / scale, maxAbs(x.duv - y.duv) / scale,
                                  maxAbs(x.dvv - y.dvv) / scale});
    };
    const uint32_t n = curve ? 1 : std::max(options.samplesPerJoin, 2u);
    auto sample = [&](uint32_t k) { return n == 1 ? 0.0 : double(k) / double(n - 1); };
    const bool closedU = s.endU == EndCondition::Closed, closedV = s.endV == EndCondition::Closed;
    for (uint32_t pv = 0; pv < patchesV; ++pv) // joins across u: patch (pv, pu) at u = 1 | (pv, pu+1) at u = 0
        for (uint32_t pu = 0; pu < patchesU; ++pu) {
            if (pu + 1 == patchesU && !closedU) continue;
            const uint32_t left = patch(pv, pu), right = patch(pv, (pu + 1) % patchesU);
            for (uint32_t k = 0; k < n; ++k) compare(eval(left, 1.0, sample(k)), eval(right, 0.0, sample(k)));
            ++rep.joins;
        }
    if (!curve)
        for (uint32_t pv = 0; pv < patchesV; ++pv) // joins across v
            for (uint32_t pu = 0; pu < patchesU; ++pu) {
                if (pv + 1 == patchesV && !closedV) continue;
                const uint32_t below = patch(pv, pu), above = patch((pv + 1) % patchesV, pu);
                for (uint32_t k = 0; k < n; ++k) compare(eval(below, sample(k), 1.0), eval(above, sample(k), 0.0));
                ++rep.joins;
            }

    // ---- natural ends: the second derivative across the end at every end grid point ----
    if (s.endU == EndCondition::Natural)
        for (uint32_t pv = 0; pv < patchesV; ++pv)
            for (int b = 0; b < (curve ? 1 : 2); ++b) {
                rep.naturalEndMaxSecondDerivative = std::max(
                    {rep.naturalEndMaxSecondDerivative, maxAbs(eval(patch(pv, 0), 0.0, b).duu) / scale,
                     maxAbs(eval(patch(pv, patchesU - 1), 1.0, b).duu) / scale});
            }
    if (!curve && s.endV == EndCondition::Natural)
        for (uint32_t pu = 0; pu < patchesU; ++pu)
            for (int a = 0; a < 2; ++a) {
                rep.naturalEndMaxSecondDerivative = std::max(
                    {rep.naturalEndMaxSecondDerivative, maxAbs(eval(patch(0, pu), a, 0.0).dvv) / scale,
                     maxAbs(eval(patch(patchesV - 1, pu), a, 1.0).dvv) / scale});
            }

    // ---- denominators, from the control points' weights ----
    rep.minDenominator = std::numeric_limits<double>::infinity();
    const uint32_t ppp = pointsPerPatch(t.type);
    for (uint32_t p = 0; p < t.patchCount(); ++p) {
        double w[16];
        for (uint32_t i = 0; i < ppp; ++i) w[i] = t.point(p, i).w;
        rep.minDenominator = std::min(rep.minDenominator, bbDenominatorBounds(t.type, w, 1e-6, rep.minDenominator).upper);
    }
    return rep;
}

} // namespace quintess
