// quintess — C2 rational interpolating BB spline curves and surfaces (Fang & Zhu, "C2 rational
// interpolating spline curves and surfaces"; docs/PAPERS.md).
//
// Vocabulary:
//   grid point     a given point Q (with weight w): rows x cols of them, row-major; curves have
//                  rows = 1. u runs along a row (increasing column index), v along a column
//                  (increasing row index).
//   control point  a homogeneous point (w*x, w*y, w*z, w) of the PatchTable. Control point i for
//                  i < rows*cols is grid point i; natural ends append phantom control points
//                  (the point outside each end that makes the second derivative vanish there),
//                  in this order: row -1 and row R (C each, natural v), column -1 and column C
//                  (R each, natural u), then the corners (-1,-1), (-1,C), (R,-1), (R,C) when both
//                  directions are natural. Phantom weights equal the adjacent end point's.
//   patch          BBSurface: 4x4 control points; BBCurve: 4. Numbering (the CLI contract):
//                  surface patch index = r * patchesU + c; per direction with n points:
//                    natural  n-1 patches, patch p maps parameter 0 to point p
//                    closed   n   patches, patch p maps 0 to point p, the last wraps to point 0
//                    given    n-3 patches, patch p maps 0 to point p+1 (outer points not
//                             interpolated: the paper's own mode)
//
// Denominator: every patch is the quotient of two polynomials of degree 5 in each variable; the
// basis is not positive (BB0, BB3 <= 0), so weights > 0 do not by themselves keep the
// denominator positive. The builder proves positivity of each patch by Bernstein subdivision
// (bbDenominatorBounds) and rejects patches it cannot prove safely positive.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "quintess/patch_table.h"
#include "quintess/status.h"

namespace quintess {

/// Fewest points a direction needs with the given end condition: natural 2, closed 3, given 4.
uint32_t bbMinPoints(EndCondition end);

/// Number of patches along a direction of `n` points (n >= bbMinPoints(end)): n-1, n or n-3.
uint32_t bbPatchCount(uint32_t n, EndCondition end);

/// Grid index (0..n-1) that parameter 0 of patch `p` maps to; parameter 1 maps to the next one
/// (cyclically for closed directions).
uint32_t bbPatchStartPoint(uint32_t p, uint32_t n, EndCondition end);

/// Name of an end condition as used in the JSON input ("natural", "closed", "given").
const char* endConditionName(EndCondition end);

/// Options of the BB spline builders.
struct BBSplineOptions {
    /// Build even if a patch denominator cannot be proven safely positive (its minimum is then
    /// still reported). Off by default: such a patch has poles or sign changes.
    bool allowNonPositiveDenominator = false;
    /// Relative tolerance (to the patch's largest weight) to which the minimum denominator of each
    /// patch is located. Positivity is proven regardless of this tolerance.
    double denominatorTolerance = 1e-6;

    /// Sets allowNonPositiveDenominator; returns *this for chaining.
    BBSplineOptions& setAllowNonPositiveDenominator(bool v) { allowNonPositiveDenominator = v; return *this; }
    /// Sets denominatorTolerance; returns *this for chaining.
    BBSplineOptions& setDenominatorTolerance(double v) { denominatorTolerance = v; return *this; }
};

/// A built spline: the patch table (with PatchSource filled, so `quintess check` works from the
/// file alone) and what the builder proved about its denominators.
struct BBSpline {
    /// The patches (BBSurface or BBCurve), with PatchSource filled.
    PatchTable table;
    double minDenominator = 0.0;      ///< smallest denominator value over all patches
    uint32_t minDenominatorPatch = 0; ///< the patch where it occurs
    uint32_t unprovenPatches = 0;     ///< patches not proven safely positive (only with allow...)
};

/// Builds a curve through `points` (weights: one per point, or empty for all 1).
/// Errors (as values): too few points for `end`, non-finite points, weights not finite or <= 0,
/// weight count != point count, a denominator that is not safely positive (names the segment
/// and its four weights).
Result<BBSpline> buildBBSplineCurve(std::span<const glm::dvec3> points, std::span<const double> weights,
                                    EndCondition end, const BBSplineOptions& options = {});

/// Builds a tensor-product surface over a rows x cols grid (points row-major). endU applies
/// along a row (across columns), endV along a column (across rows).
Result<BBSpline> buildBBSplineSurface(uint32_t rows, uint32_t cols, std::span<const glm::dvec3> points,
                                      std::span<const double> weights, EndCondition endU,
                                      EndCondition endV, const BBSplineOptions& options = {});

/// An attribute given per grid point ("uv", "color"), interpolated over the patches with their
/// own rational basis: the control value of a grid point is its value, a natural end's phantom
/// control value follows the phantom point rule (bbNaturalPhantomPoint) applied to the values, so
/// the attribute reproduces the given values at the interpolated grid points.
struct BBPointAttribute {
    std::string name;           ///< unique, 1 to 255 bytes
    uint32_t components = 0;    ///< values per point (1 to 4)
    std::vector<double> values; ///< components per grid point, in grid point order; finite
};

/// Fills spline.table.attributes from `attributes` (the table was built by buildBBSplineCurve or
/// buildBBSplineSurface: its PatchSource describes the grid). Errors name the attribute: a value
/// count that is not components per grid point, non-finite values, bad names or components.
Status addBBSplineAttributes(BBSpline& spline, std::span<const BBPointAttribute> attributes);

/// A parsed and checked BB JSON document (the input of `quintess bb`), not yet built.
struct BBSplineInput {
    bool curve = false;                    ///< "kind": "curve" (else "surface")
    uint32_t rows = 1;                     ///< surface grid rows (1 for curves)
    uint32_t cols = 0;                     ///< surface grid columns; curves: the point count
    std::vector<glm::dvec3> points;        ///< row-major, rows * cols of them (not yet checked)
    std::vector<double> weights;           ///< one per point, or empty for all 1
    EndCondition endU = EndCondition::Natural; ///< "u" (surfaces) or "end" (curves)
    EndCondition endV = EndCondition::Natural; ///< "v" (surfaces)
    /// "uv" ([u, v] per point: 2 components) and "color" ([r, g, b] or [r, g, b, a] per point:
    /// 4 components, alpha 1 where absent), in that order when both are given.
    std::vector<BBPointAttribute> attributes;
};

/// Parses the JSON document; errors name `name` and what is wrong (malformed JSON with its byte
/// offset, a missing or unknown key, a non-finite number, a bad end condition). Counts are
/// checked against each other by buildBBSpline.
Result<BBSplineInput> parseBBSplineJson(std::string_view text, const std::string& name);

/// Reads and parses a BB JSON file; errors name the path.
Result<BBSplineInput> readBBSplineJson(const std::string& path);

/// Builds the curve or surface the document describes (buildBBSplineCurve / ...Surface) with its
/// attributes (addBBSplineAttributes).
Result<BBSpline> buildBBSpline(const BBSplineInput& input, const BBSplineOptions& options = {});

/// The phantom point and weight beyond the end point Q0 (with neighbour Q1) that make the rational
/// curve's second derivative vanish at Q0: w_-1 = w0, P_-1 = Q0 + c (Q0 - Q1),
/// c = w1 (3 w0 - w1) / (w0 (w0 + w1)) (docs/PAPERS.md, "End conditions").
glm::dvec3 bbNaturalPhantomPoint(const glm::dvec3& q0, double w0, const glm::dvec3& q1, double w1);

/// Where and how far the denominator of one patch was bounded.
struct DenominatorBounds {
    double lower = 0.0; ///< certified: the denominator is >= lower on the whole patch
    double upper = 0.0; ///< attained: the denominator equals `upper` at (u, v)
    /// Patch parameters where `upper` is attained.
    ///@{
    double u = 0.0, v = 0.0;
    ///@}
    bool provenPositive = false; ///< lower > 0 (and the patch is safely positive, see below)
};

/// Bounds the denominator sum_ij w_ij BB_i(v) BB_j(u) of one patch from its weights
/// (BBSurface: 16, row-major like the control points; BBCurve: 4) by converting it to Bernstein
/// form and subdividing. `upper - lower <= tolerance * max weight` unless the patch is proven
/// non-positive earlier, or unless the lower bound reached `cutoff` first: a caller looking for
/// the minimum over many patches passes the smallest value found so far, and boxes that cannot
/// go below it are not refined (their positivity is still proven). provenPositive additionally
/// requires lower >= 1e-9 * max weight: a denominator that small is a numerical pole.
DenominatorBounds bbDenominatorBounds(PatchType type, const double* weights, double tolerance = 1e-6,
                                      double cutoff = std::numeric_limits<double>::infinity());

/// What `quintess check` measures on a BB patch table. Jumps are the largest differences of
/// value, first partials (u, v) and second partials (uu, uv, vv) between the two patches meeting
/// at an interior join (closed seams included), sampled along every join, divided by the
/// bounding-box diagonal of the grid points. interpMaxError: largest distance between a grid
/// point that should be interpolated and the patch corner that maps to it, also relative.
struct BBCheckReport {
    /// Largest interpolation error, relative (see above).
    double interpMaxError = 0.0;
    /// Largest C0 / C1 / C2 jumps across joins, relative (see above).
    ///@{
    double c0MaxJump = 0.0, c1MaxJump = 0.0, c2MaxJump = 0.0;
    ///@}
    /// Smallest denominator value over all patches.
    double minDenominator = 0.0;
    /// Largest |second derivative across a natural end| at the end grid points, relative (0 when
    /// no direction is natural); natural ends should make it round-off.
    double naturalEndMaxSecondDerivative = 0.0;
    uint32_t joins = 0;            ///< interior joins measured
    /// Grid points checked for interpolation.
    uint32_t interpolatedPoints = 0;
    /// Patches in the table.
    uint32_t patches = 0;
};

/// Options of checkBBSpline.
struct BBCheckOptions {
    uint32_t samplesPerJoin = 33; ///< points along each surface join (curves: 1 per join)
};

/// Measures a BB patch table (type BBSurface or BBCurve) using its PatchSource; the error names
/// what is inconsistent (patch count vs rows/cols/end conditions, missing source points).
Result<BBCheckReport> checkBBSpline(const PatchTable& table, const BBCheckOptions& options = {});

} // namespace quintess
