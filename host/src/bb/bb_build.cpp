// Builder of rational BB spline curves and surfaces: grid + weights + end conditions -> patch
// table of homogeneous control points.
//
// Paper: Fang & Zhu, "C2 rational interpolating spline curves and surfaces", sections 2 and 3
// (docs/PAPERS.md): the rational patch RP_kl = BB(u)^T (w P)_kl BB(v) / BB(u)^T W_kl BB(v) is the
// polynomial BB spline of the homogeneous points (w P, w), so patches share homogeneous control
// points and C2 across joins is inherited from the polynomial basis (BB, BB', BB'' agree at the
// ends).
// Deviations:
//  - Patch (k, l) of the paper uses rows k..k+3, columns l..l+3 (the `given` mode). `natural`
//    adds phantom control points outside the grid (bb_end_conditions.cpp) so that every grid
//    point is interpolated; `closed` wraps indices cyclically.
//  - Surface corners with both directions natural need a phantom point diagonally outside the
//    corner. Applying the curve rule along the phantom row or along the phantom column gives
//    different points once weights differ; we take their mean, so transposing the grid
//    transposes the result. It only affects the twist at the corner and the interior of the two
//    boundary patches' outer edges, not interpolation or the zero second derivatives at grid
//    points.
//  - The paper's ratio bound is replaced by a per-patch positivity proof (bb_denominator.cpp).
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "quintess/bb_spline.h"

namespace quintess {
namespace {

std::string fmt(double x) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.6g", x);
    return buf;
}

bool finite3(const glm::dvec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// Control point indices of the extended grid: rows -1..R, columns -1..C (phantoms where an end
// is natural), with cyclic wrap in closed directions.
class ExtendedGrid {
public:
    ExtendedGrid(uint32_t rows, uint32_t cols, EndCondition endU, EndCondition endV)
        : rows_(rows), cols_(cols), endU_(endU), endV_(endV),
          index_(size_t(rows + 2) * (cols + 2), UINT32_MAX) {
        for (uint32_t r = 0; r < rows; ++r)
            for (uint32_t c = 0; c < cols; ++c) at(int(r), int(c)) = r * cols + c;
    }
    uint32_t& at(int r, int c) { return index_[size_t(r + 1) * (cols_ + 2) + size_t(c + 1)]; }
    /// Extended (row, column) after wrapping closed directions.
    uint32_t lookup(int r, int c) {
        if (endV_ == EndCondition::Closed) r = (r % int(rows_) + int(rows_)) % int(rows_);
        if (endU_ == EndCondition::Closed) c = (c % int(cols_) + int(cols_)) % int(cols_);
        return at(r, c);
    }

private:
    uint32_t rows_, cols_;
    EndCondition endU_, endV_;
    std::vector<uint32_t> index_;
};

// Bad data is reported, never asserted: counts for the end conditions, index range, finite
// points, weights finite and > 0.
Status checkInput(bool curve, uint32_t rows, uint32_t cols, std::span<const glm::dvec3> points,
                  std::span<const double> weights, EndCondition endU, EndCondition endV) {
    const char* what = curve ? "curve" : "surface";
    if (!curve) {
        if (cols < bbMinPoints(endU))
            return Error{std::string("surface: ") + std::to_string(cols) + " columns are too few for u = " +
                         endConditionName(endU) + " (needs at least " + std::to_string(bbMinPoints(endU)) + ")"};
        if (rows < bbMinPoints(endV))
            return Error{std::string("surface: ") + std::to_string(rows) + " rows are too few for v = " +
                         endConditionName(endV) + " (needs at least " + std::to_string(bbMinPoints(endV)) + ")"};
    } else if (cols < bbMinPoints(endU)) {
        return Error{std::string("curve: ") + std::to_string(cols) + " points are too few for end = " +
                     endConditionName(endU) + " (needs at least " + std::to_string(bbMinPoints(endU)) + ")"};
    }
    const uint64_t count = uint64_t(rows) * cols;
    // Phantoms add at most 2 (rows + cols) + 4 control points; keep every index in 32 bits.
    if (count + 2ull * (uint64_t(rows) + cols) + 4 >= uint64_t(UINT32_MAX))
        return Error{std::string(what) + ": " + std::to_string(count) + " points are too many"};
    if (points.size() != count)
        return Error{std::string(what) + ": " + std::to_string(points.size()) + " points given, " +
                     (curve ? std::string("expected ") + std::to_string(count)
                            : "rows x cols = " + std::to_string(rows) + " x " + std::to_string(cols) +
                                  " = " + std::to_string(count))};
    if (!weights.empty() && weights.size() != points.size())
        return Error{std::string(what) + ": " + std::to_string(weights.size()) + " weights for " +
                     std::to_string(points.size()) + " points (give one weight per point, or none)"};
    auto where = [&](size_t i) {
        return curve ? "point " + std::to_string(i)
                     : "point " + std::to_string(i) + " (row " + std::to_string(i / cols) + ", column " +
                           std::to_string(i % cols) + ")";
    };
    for (size_t i = 0; i < points.size(); ++i)
        if (!finite3(points[i])) return Error{std::string(what) + ": " + where(i) + " is not finite"};
    for (size_t i = 0; i < weights.size(); ++i)
        if (!std::isfinite(weights[i]) || !(weights[i] > 0.0))
            return Error{std::string(what) + ": weight of " + where(i) + " is " + fmt(weights[i]) +
                         "; weights must be finite and > 0"};
    return {};
}

// The phantom values of natural ends, in control point order (rows -1 and R, columns -1 and C,
// then the corners): `emit(r, c, value, weight)` for each. Shared by the positions and the
// attributes so that both get the same phantoms in the same order. Q(r, c) is a grid value,
// `phantom(q0, w0, q1, w1)` the phantom rule for that value type.
template <class Value, class GridValue, class Phantom, class Emit>
void naturalPhantoms(const PatchSource& s, bool curve, GridValue Q, Phantom phantom, Emit emit) {
    const uint32_t rows = s.rows, cols = s.cols;
    auto W = [&](uint32_t r, uint32_t c) { return s.weights[size_t(r) * cols + c]; };
    // Phantom value (row-wise or column-wise), kept for the corners.
    std::vector<Value> rowPhantom[2], colPhantom[2];
    const bool naturalV = !curve && s.endV == EndCondition::Natural;
    const bool naturalU = s.endU == EndCondition::Natural;
    if (naturalV)
        for (int side = 0; side < 2; ++side) {
            const uint32_t r0 = side ? rows - 1 : 0, r1 = side ? rows - 2 : 1;
            for (uint32_t c = 0; c < cols; ++c) {
                const Value p = phantom(Q(r0, c), W(r0, c), Q(r1, c), W(r1, c));
                rowPhantom[side].push_back(p);
                emit(side ? int(rows) : -1, int(c), p, W(r0, c));
            }
        }
    if (naturalU)
        for (int side = 0; side < 2; ++side) {
            const uint32_t c0 = side ? cols - 1 : 0, c1 = side ? cols - 2 : 1;
            for (uint32_t r = 0; r < rows; ++r) {
                const Value p = phantom(Q(r, c0), W(r, c0), Q(r, c1), W(r, c1));
                colPhantom[side].push_back(p);
                emit(int(r), side ? int(cols) : -1, p, W(r, c0));
            }
        }
    if (naturalU && naturalV)
        for (int sr = 0; sr < 2; ++sr)
            for (int sc = 0; sc < 2; ++sc) {
                const uint32_t r0 = sr ? rows - 1 : 0, r1 = sr ? rows - 2 : 1;
                const uint32_t c0 = sc ? cols - 1 : 0, c1 = sc ? cols - 2 : 1;
                // Phantom row extended along u, and phantom column extended along v.
                const Value alongRow = phantom(rowPhantom[sr][c0], W(r0, c0), rowPhantom[sr][c1], W(r0, c1));
                const Value alongCol = phantom(colPhantom[sc][r0], W(r0, c0), colPhantom[sc][r1], W(r1, c0));
                emit(sr ? int(rows) : -1, sc ? int(cols) : -1, 0.5 * (alongRow + alongCol), W(r0, c0));
            }
}

// The phantom control points of natural ends (after the grid points in t.controlPoints), entered
// into `grid`.
void addNaturalPhantoms(PatchTable& t, ExtendedGrid& grid, bool curve) {
    const std::vector<glm::dvec3>& points = t.source.points;
    const uint32_t cols = t.source.cols;
    naturalPhantoms<glm::dvec3>(
        t.source, curve, [&](uint32_t r, uint32_t c) { return points[size_t(r) * cols + c]; },
        bbNaturalPhantomPoint, [&](int r, int c, const glm::dvec3& p, double weight) {
            grid.at(r, c) = uint32_t(t.controlPoints.size());
            t.controlPoints.push_back(glm::dvec4(weight * p, weight));
        });
}

// The control indices of every patch, row of patches after row.
void addPatchIndices(PatchTable& t, ExtendedGrid& grid, bool curve, uint32_t patchesU, uint32_t patchesV) {
    const EndCondition endU = t.source.endU, endV = t.source.endV;
    // Extended index of the first control point of patch p: the patch maps 0 to its start point.
    auto first = [](uint32_t p, EndCondition end) { return int(bbPatchStartPoint(p, 0, end)) - 1; };
    t.controlIndices.reserve(size_t(patchesU) * patchesV * pointsPerPatch(t.type));
    for (uint32_t pv = 0; pv < patchesV; ++pv)
        for (uint32_t pu = 0; pu < patchesU; ++pu) {
            const int c0 = first(pu, endU);
            if (curve) {
                for (int j = 0; j < 4; ++j) t.controlIndices.push_back(grid.lookup(0, c0 + j));
                continue;
            }
            const int r0 = first(pv, endV);
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) t.controlIndices.push_back(grid.lookup(r0 + i, c0 + j));
        }
}

// The error of a patch whose denominator is not safely positive: where its minimum is, and its
// weights.
Error denominatorError(bool curve, uint32_t p, uint32_t patchesU, const DenominatorBounds& b, const double* pw) {
    std::ostringstream msg;
    msg << (curve ? "curve" : "surface") << ": " << (curve ? "segment " : "patch ") << p;
    if (!curve) msg << " (patch row " << p / patchesU << ", column " << p % patchesU << ")";
    msg << ": the denominator is " << (b.upper <= 0.0 ? "not positive" : "not safely positive")
        << ": its minimum is " << fmt(b.upper) << " at " << (curve ? "t = " : "(u, v) = (") << fmt(b.u);
    if (!curve) msg << ", " << fmt(b.v) << ")";
    msg << "; the patch weights are ";
    if (curve) {
        msg << "[" << fmt(pw[0]) << ", " << fmt(pw[1]) << ", " << fmt(pw[2]) << ", " << fmt(pw[3]) << "]";
    } else {
        msg << "[";
        for (int i = 0; i < 4; ++i)
            msg << (i ? ", " : "") << "[" << fmt(pw[4 * i]) << ", " << fmt(pw[4 * i + 1]) << ", "
                << fmt(pw[4 * i + 2]) << ", " << fmt(pw[4 * i + 3]) << "]";
        msg << "] (rows along v, columns along u)";
    }
    msg << ". Neighbouring weights within a ratio of 2*sqrt(2) are always safe; "
           "BBSplineOptions::allowNonPositiveDenominator (quintess bb "
           "--allow-nonpositive-denominator) builds it anyway";
    return Error{msg.str()};
}

// Denominator positivity, patch by patch; records the minimum in `out`.
Status checkDenominators(BBSpline& out, uint32_t patchesU, const BBSplineOptions& options) {
    const PatchTable& t = out.table;
    const bool curve = t.type == PatchType::BBCurve;
    out.minDenominator = std::numeric_limits<double>::infinity();
    for (uint32_t p = 0; p < t.patchCount(); ++p) {
        double pw[16];
        for (uint32_t i = 0; i < pointsPerPatch(t.type); ++i) pw[i] = t.point(p, i).w;
        // Patches that cannot beat the minimum found so far are only proven positive, not refined.
        const DenominatorBounds b = bbDenominatorBounds(t.type, pw, options.denominatorTolerance, out.minDenominator);
        if (b.upper < out.minDenominator) {
            out.minDenominator = b.upper;
            out.minDenominatorPatch = p;
        }
        if (b.provenPositive) continue;
        ++out.unprovenPatches;
        if (options.allowNonPositiveDenominator) continue;
        return denominatorError(curve, p, patchesU, b, pw);
    }
    return {};
}

Result<BBSpline> build(PatchType type, uint32_t rows, uint32_t cols, std::span<const glm::dvec3> points,
                       std::span<const double> weights, EndCondition endU, EndCondition endV,
                       const BBSplineOptions& options) {
    const bool curve = type == PatchType::BBCurve;
    const char* what = curve ? "curve" : "surface";
    if (Status st = checkInput(curve, rows, cols, points, weights, endU, endV); !st) return st.error();

    BBSpline out;
    PatchTable& t = out.table;
    t.type = type;
    t.source.points.assign(points.begin(), points.end());
    if (weights.empty()) t.source.weights.assign(points.size(), 1.0);
    else t.source.weights.assign(weights.begin(), weights.end());
    t.source.rows = rows;
    t.source.cols = cols;
    t.source.endU = endU;
    t.source.endV = curve ? EndCondition::Natural : endV;
    const std::vector<double>& w = t.source.weights;
    const size_t count = size_t(rows) * cols;
    t.controlPoints.reserve(count + 2 * (size_t(rows) + cols) + 4);
    for (size_t i = 0; i < count; ++i) t.controlPoints.push_back(glm::dvec4(w[i] * points[i], w[i]));

    ExtendedGrid grid(rows, cols, endU, curve ? EndCondition::Given : endV);
    addNaturalPhantoms(t, grid, curve);
    const uint32_t patchesU = bbPatchCount(cols, endU);
    const uint32_t patchesV = curve ? 1 : bbPatchCount(rows, endV);
    addPatchIndices(t, grid, curve, patchesU, patchesV);
    if (Status st = checkDenominators(out, patchesU, options); !st) return st.error();
    if (Status st = validatePatchTable(t); !st) return Error{std::string(what) + ": " + st.error().message};
    return out;
}

// The attribute's value at every control point (grid points, then the phantoms in the order
// addNaturalPhantoms adds them), up to 4 components in a dvec4.
std::vector<glm::dvec4> controlValues(const PatchSource& s, bool curve, const BBPointAttribute& a) {
    const size_t count = size_t(s.rows) * s.cols;
    std::vector<glm::dvec4> out(count, glm::dvec4(0.0));
    for (size_t i = 0; i < count; ++i)
        for (uint32_t k = 0; k < a.components; ++k) out[i][int(k)] = a.values[i * a.components + k];
    auto phantom = [](const glm::dvec4& q0, double w0, const glm::dvec4& q1, double w1) {
        const glm::dvec3 xyz = bbNaturalPhantomPoint(glm::dvec3(q0), w0, glm::dvec3(q1), w1);
        const double w = bbNaturalPhantomPoint(glm::dvec3(q0.w, 0, 0), w0, glm::dvec3(q1.w, 0, 0), w1).x;
        return glm::dvec4(xyz, w);
    };
    naturalPhantoms<glm::dvec4>(
        s, curve, [&](uint32_t r, uint32_t c) { return out[size_t(r) * s.cols + c]; }, phantom,
        [&](int, int, const glm::dvec4& p, double) { out.push_back(p); });
    return out;
}

} // namespace

Status addBBSplineAttributes(BBSpline& spline, std::span<const BBPointAttribute> attributes) {
    PatchTable& t = spline.table;
    const bool curve = t.type == PatchType::BBCurve;
    const char* what = curve ? "curve" : "surface";
    const size_t count = size_t(t.source.rows) * t.source.cols;
    for (const BBPointAttribute& a : attributes) {
        const std::string name = std::string(what) + ": attribute \"" + a.name + "\"";
        if (a.components < 1 || a.components > 4)
            return Error{name + ": " + std::to_string(a.components) + " components; expected 1 to 4"};
        if (a.values.size() != count * a.components)
            return Error{name + ": " + std::to_string(a.values.size()) + " values given, expected " +
                         std::to_string(count * a.components) + " (" + std::to_string(a.components) +
                         " per point, " + std::to_string(count) + " points)"};
        for (size_t i = 0; i < a.values.size(); ++i)
            if (!std::isfinite(a.values[i]))
                return Error{name + ": the value of point " + std::to_string(i / a.components) + " is not finite"};
        const std::vector<glm::dvec4> values = controlValues(t.source, curve, a);
        PatchAttribute out{a.name, a.components, {}};
        out.values.reserve(t.controlIndices.size() * a.components);
        for (uint32_t index : t.controlIndices)
            for (uint32_t k = 0; k < a.components; ++k) out.values.push_back(values[index][int(k)]);
        t.attributes.push_back(std::move(out));
    }
    if (Status st = validatePatchTable(t); !st) {
        t.attributes.clear();
        return Error{std::string(what) + ": " + st.error().message};
    }
    return {};
}

Result<BBSpline> buildBBSplineCurve(std::span<const glm::dvec3> points, std::span<const double> weights,
                                    EndCondition end, const BBSplineOptions& options) {
    if (points.size() >= size_t(UINT32_MAX)) return Error{"curve: too many points"};
    return build(PatchType::BBCurve, 1, uint32_t(points.size()), points, weights, end,
                 EndCondition::Natural, options);
}

Result<BBSpline> buildBBSplineSurface(uint32_t rows, uint32_t cols, std::span<const glm::dvec3> points,
                                      std::span<const double> weights, EndCondition endU,
                                      EndCondition endV, const BBSplineOptions& options) {
    return build(PatchType::BBSurface, rows, cols, points, weights, endU, endV, options);
}

} // namespace quintess
