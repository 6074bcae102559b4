// End conditions of the rational BB spline: patch counts, numbering, and the phantom point of a
// natural end.
//
// Paper: Fang & Zhu, "C2 rational interpolating spline curves and surfaces", section 2: segment i
// of a curve uses points i..i+3 and runs from point i+1 to point i+2, so the first and last
// points are never interpolated. That is the `given` mode here. The paper has no other end
// condition; `natural` and `closed` are ours (docs/PAPERS.md, derived below).
//
// Natural end, derivation. In homogeneous space h_i = (w_i Q_i, w_i) the segment starting at
// Q0 (phantom h_-1 = (a P, a) before it) has, from BB(0), BB'(0), BB''(0):
//   X(0) = w0 Q0,   X'(0) = (w1 Q1 - a P) / 2,   X''(0) = a P - 2 w0 Q0 + w1 Q1,
//   w(0) = w0,      w'(0) = (w1 - a) / 2,        w''(0) = a - 2 w0 + w1.
// With d = P - Q0, e = Q1 - Q0 the rational curve R = X / w has
//   R'(0)  = (w1 e - a d) / (2 w0),
//   R''(0) = (X'' - 2 R' w' - R w'') / w0 = (a d + w1 e - (w1 e - a d)(w1 - a) / (2 w0)) / w0.
// Choosing a = w0 (so the phantom adds no weight ratio to the positivity bound) and solving
// R''(0) = 0 gives d w0 (w0 + w1) = -e w1 (3 w0 - w1), i.e.
//   P = Q0 + c (Q0 - Q1),   c = w1 (3 w0 - w1) / (w0 (w0 + w1)).
// Equal weights give c = 1, the reflection 2 Q0 - Q1. (Zeroing the homogeneous X'' instead
// would need a = 2 w0 - w1, which is negative once w1 > 2 w0.)
#include <cmath>

#include "quintess/bb_spline.h"

namespace quintess {

uint32_t bbMinPoints(EndCondition end) {
    switch (end) {
    case EndCondition::Natural: return 2;
    case EndCondition::Closed: return 3;
    case EndCondition::Given: return 4;
    }
    return 4;
}

uint32_t bbPatchCount(uint32_t n, EndCondition end) {
    assert(n >= bbMinPoints(end));
    switch (end) {
    case EndCondition::Natural: return n - 1;
    case EndCondition::Closed: return n;
    case EndCondition::Given: return n - 3;
    }
    return 0;
}

uint32_t bbPatchStartPoint(uint32_t p, uint32_t /*n*/, EndCondition end) {
    return end == EndCondition::Given ? p + 1 : p;
}

const char* endConditionName(EndCondition end) {
    switch (end) {
    case EndCondition::Natural: return "natural";
    case EndCondition::Closed: return "closed";
    case EndCondition::Given: return "given";
    }
    return "unknown";
}

glm::dvec3 bbNaturalPhantomPoint(const glm::dvec3& q0, double w0, const glm::dvec3& q1, double w1) {
    const double c = w1 * (3.0 * w0 - w1) / (w0 * (w0 + w1));
    return q0 + c * (q0 - q1);
}

} // namespace quintess
