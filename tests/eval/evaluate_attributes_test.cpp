// Attribute interpolation: linear on triangles (corners exact, both sides of a shared edge
// agree), the rational basis on BB patches, and the same values from the reference and the fast
// evaluator through EvalOutputs::attributes.
#include <gtest/gtest.h>

#include <vector>

#include "quintess/evaluate.h"

namespace quintess::test {
namespace {

// Two flat quintic triangles sharing edge 1-2 of patch 0 (corners 1, 2) and 2-0 of patch 1.
PatchTable twoTriangles() {
    PatchTable t;
    t.type = PatchType::QuinticTriangle;
    t.controlPoints.assign(21, glm::dvec4(0, 0, 0, 1));
    for (uint32_t k = 0; k <= 5; ++k)
        for (uint32_t j = 0; j + k <= 5; ++j) t.controlPoints[quinticIndex(j, k)] = glm::dvec4(j / 5.0, k / 5.0, 0, 1);
    for (int p = 0; p < 2; ++p)
        for (uint32_t i = 0; i < 21; ++i) t.controlIndices.push_back(i);
    // uv at corners: patch 0 (0,0) (1,0) (0,1); patch 1 corners 0 = patch 0's corner 2, 1 = its corner 1.
    t.attributes.push_back({"uv", 2, {0, 0, 1, 0, 0, 1,  0, 1, 1, 0, 7, 7}});
    t.attributes.push_back({"color", 4, std::vector<double>(24, 0.5)});
    return t;
}

} // namespace

TEST(EvaluateAttributes, LinearOnTrianglesCornersExactSharedEdgeAgrees) {
    const PatchTable t = twoTriangles();
    double uv[2];
    evaluateAttribute(t, 0, {0, 0.25, 0.5}, uv);
    EXPECT_DOUBLE_EQ(uv[0], 0.25);
    EXPECT_DOUBLE_EQ(uv[1], 0.5);
    for (int c = 0; c < 3; ++c) {
        const double u = c == 1, v = c == 2;
        evaluateAttribute(t, 0, {0, u, v}, uv);
        EXPECT_EQ(uv[0], t.attributes[0].values[2 * c]);
        EXPECT_EQ(uv[1], t.attributes[0].values[2 * c + 1]);
    }
    // Patch 0's edge 1 (u + v = 1, from corner 1 to 2) is patch 1's edge 0 (v = 0, corner 1 to 0).
    for (double s : {0.0, 0.125, 0.3, 0.5, 0.875, 1.0}) {
        double a[2], b[2];
        evaluateAttribute(t, 0, {0, 1.0 - s, s}, a);
        evaluateAttribute(t, 0, {1, 1.0 - s, 0.0}, b);
        // To rounding: patch 1's w = 1 - (1 - s) is s only up to one rounding.
        EXPECT_NEAR(a[0], b[0], 1e-15);
        EXPECT_NEAR(a[1], b[1], 1e-15);
    }
}

TEST(EvaluateAttributes, ReferenceAndFastWriteTheSameStridedOutputs) {
    const PatchTable t = twoTriangles();
    std::vector<PatchCoord> coords;
    for (uint32_t p = 0; p < 2; ++p)
        for (int i = 0; i <= 8; ++i)
            for (int j = 0; i + j <= 8; ++j) coords.push_back({p, i / 8.0, j / 8.0});
    const size_t n = coords.size(), stride = 9;  // interleaved: position, uv, colour
    std::vector<double> ref(n * stride, -1.0), fast(n * stride, -1.0);
    for (std::vector<double>* buffer : {&ref, &fast}) {
        const AttributeOutput attrs[2] = {{0, buffer->data(), {3, 2, stride}}, {1, buffer->data(), {5, 4, stride}}};
        EvalOutputs out;
        out.position = buffer->data();
        out.positionDesc = {0, 3, stride};
        out.attributes = attrs;
        out.attributeCount = 2;
        if (buffer == &ref) evaluatePatches(t, coords.data(), n, out);
        else evaluatePatchesFast(t, coords.data(), n, out, FastEvalOptions{.threads = 1});
    }
    EXPECT_EQ(ref, fast);
    for (size_t i = 0; i < n; ++i) {
        double uv[2];
        evaluateAttribute(t, 0, coords[i], uv);
        EXPECT_EQ(ref[i * stride + 3], uv[0]);
        EXPECT_EQ(ref[i * stride + 4], uv[1]);
        EXPECT_NEAR(ref[i * stride + 5], 0.5, 1e-15);
    }
}

TEST(EvaluateAttributes, BBPatchesUseTheirRationalBasis) {
    // A BB curve with weights 1, 2, 2, 1 and attribute values equal to the x coordinates: the
    // attribute reproduces the curve's own x everywhere (the same rational combination).
    PatchTable c;
    c.type = PatchType::BBCurve;
    const double w[4] = {1, 2, 2, 1}, x[4] = {0, 0.3, 0.9, 1.7};
    for (int i = 0; i < 4; ++i) c.controlPoints.push_back({w[i] * x[i], w[i] * x[i] * x[i], 0, w[i]});
    c.controlIndices = {0, 1, 2, 3};
    c.attributes.push_back({"x", 1, {x[0], x[1], x[2], x[3]}});
    ASSERT_TRUE(validatePatchTable(c).ok());
    for (double u : {0.0, 0.2, 0.5, 0.77, 1.0}) {
        double a;
        evaluateAttribute(c, 0, {0, u, 0}, &a);
        EXPECT_NEAR(a, evaluatePatch(c, {0, u, 0}, 0).position.x, 1e-14) << u;
    }
    PatchTable s;
    s.type = PatchType::BBSurface;
    for (int i = 0; i < 16; ++i) s.controlPoints.push_back({double(i % 4) * (1 + i % 3), double(i / 4) * (1 + i % 3), 0, 1.0 + i % 3});
    for (uint32_t i = 0; i < 16; ++i) s.controlIndices.push_back(i);
    std::vector<double> xy;
    for (int i = 0; i < 16; ++i) xy.insert(xy.end(), {double(i % 4), double(i / 4)});
    s.attributes.push_back({"xy", 2, xy});
    for (double u : {0.0, 0.4, 1.0})
        for (double v : {0.0, 0.6, 1.0}) {
            double a[2];
            evaluateAttribute(s, 0, {0, u, v}, a);
            const glm::dvec3 p = evaluatePatch(s, {0, u, v}, 0).position;
            EXPECT_NEAR(a[0], p.x, 1e-13);
            EXPECT_NEAR(a[1], p.y, 1e-13);
        }
}

} // namespace quintess::test
