// Attribute interpolation over the patches (PatchAttribute): linear barycentric on triangles, as
// OpenSubdiv's linear face-varying interpolation and PN triangles do; the rational basis of the
// patch on BB surfaces and curves.
#include "quintess/evaluate.h"

#include "bernstein.h"

namespace quintess {
namespace {

// The weights of the attribute points at (u, v); returns how many there are.
uint32_t attributeWeights(const PatchTable& table, const PatchCoord& c, double* weights) {
    if (isTrianglePatch(table.type)) {
        weights[0] = 1.0 - c.u - c.v;
        weights[1] = c.u;
        weights[2] = c.v;
        return 3;
    }
    const eval::BBBasis bu = eval::bbBasis(c.u);
    const uint32_t n = pointsPerPatch(table.type);
    if (table.type == PatchType::BBCurve) {
        for (uint32_t i = 0; i < 4; ++i) weights[i] = bu.value[i];
    } else {
        const eval::BBBasis bv = eval::bbBasis(c.v);
        for (uint32_t row = 0; row < 4; ++row)
            for (uint32_t col = 0; col < 4; ++col) weights[4 * row + col] = bv.value[row] * bu.value[col];
    }
    // Rational: the control point weights w_i, normalised, as for the positions.
    double sum = 0.0;
    for (uint32_t i = 0; i < n; ++i) sum += weights[i] *= table.point(c.patch, i).w;
    for (uint32_t i = 0; i < n; ++i) weights[i] /= sum;
    return n;
}

} // namespace

void evaluateAttribute(const PatchTable& table, uint32_t attribute, const PatchCoord& coord, double* out) {
    const PatchAttribute& a = table.attributes[attribute];
    double weights[kMaxPointsPerPatch];
    const uint32_t n = attributeWeights(table, coord, weights);
    const double* values = a.values.data() + size_t(coord.patch) * attributePointsPerPatch(table.type) * a.components;
    for (uint32_t k = 0; k < a.components; ++k) {
        double sum = 0.0;
        for (uint32_t i = 0; i < n; ++i) sum += weights[i] * values[i * a.components + k];
        out[k] = sum;
    }
}

void evaluatePatchAttributes(const PatchTable& table, const PatchCoord* coords, size_t count,
                             const AttributeOutput* outputs, size_t outputCount) {
    for (size_t o = 0; o < outputCount; ++o) {
        const AttributeOutput& out = outputs[o];
        if (!out.buffer) continue;
        for (size_t i = 0; i < count; ++i)
            evaluateAttribute(table, out.attribute, coords[i], out.buffer + out.desc.offset + i * out.desc.stride);
    }
}

} // namespace quintess
