// The compute evaluator's attribute outputs against the CPU (evaluatePatchAttributes): linear on
// triangle patches, the rational basis on BB surfaces and curves, 1 to 4 components, interleaved
// with the positions in one buffer; GPU vs CPU <= 1e-6 in attribute units (values in [0, 1]).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "quintess/bb_spline.h"
#include "quintess/vk_evaluator.h"
#include "vk_test_util.h"

namespace quintess::test {
namespace {

// "s" (1 component), "uv" (2) and "color" (4), random in [0, 1], for every patch of `t`.
void addRandomAttributes(PatchTable& t, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(0.0, 1.0);
    for (const auto& [name, components] : {std::pair<const char*, uint32_t>{"s", 1}, {"uv", 2}, {"color", 4}}) {
        PatchAttribute a{name, components, {}};
        a.values.resize(size_t(t.patchCount()) * attributePointsPerPatch(t.type) * components);
        for (double& x : a.values) x = d(rng);
        t.attributes.push_back(std::move(a));
    }
}

class AttributeComputeTest : public EvaluatorTest {
protected:
    // Largest |GPU - CPU| over every attribute value at `coords`, with the positions in the same
    // interleaved buffer (position 3, then the attributes' components).
    double compare(const PatchTable& table, const std::vector<PatchCoord>& coords) {
        Result<GpuPatchTable> g = uploadPatchTable(*ctx, table);
        EXPECT_TRUE(g.ok()) << (g.ok() ? "" : g.error().message);
        if (!g.ok()) return 1e300;
        size_t stride = 3;
        for (const PatchAttribute& a : table.attributes) stride += a.components;
        std::vector<double> gpu(coords.size() * stride, -1.0), cpu(coords.size() * stride, -2.0);
        std::vector<AttributeOutput> gpuOut, cpuOut;
        size_t offset = 3;
        for (uint32_t k = 0; k < table.attributes.size(); ++k) {
            gpuOut.push_back({k, gpu.data(), {offset, table.attributes[k].components, stride}});
            cpuOut.push_back({k, cpu.data(), {offset, table.attributes[k].components, stride}});
            offset += table.attributes[k].components;
        }
        EvalOutputs out;
        out.position = gpu.data();
        out.positionDesc = {0, 3, stride};
        out.attributes = gpuOut.data();
        out.attributeCount = gpuOut.size();
        const Status s = evaluatePatchesGpu(*ctx, evaluator, *g, coords.data(), coords.size(), out);
        EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
        destroyGpuPatchTable(*ctx, *g);
        evaluatePatchAttributes(table, coords.data(), coords.size(), cpuOut.data(), cpuOut.size());
        double worst = 0.0;
        for (size_t i = 0; i < coords.size(); ++i) {
            const glm::dvec3 p = evaluatePatch(table, coords[i], 0).position;
            // The positions share the buffer: the attribute dispatches must leave them intact.
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(gpu[i * stride + c], p[c], 1e-4) << "coordinate " << i;
            for (size_t c = 3; c < stride; ++c) worst = std::max(worst, std::abs(gpu[i * stride + c] - cpu[i * stride + c]));
        }
        return worst;
    }
};

} // namespace

TEST_F(AttributeComputeTest, MatchesTheCpuOnEveryPatchType) {
    const std::pair<const char*, PatchTable> tables[] = {
        {"quintic", randomQuinticTable(40, 1)},
        {"gregory", randomGregoryTable(30, 2)},
        {"bb surface", randomBBSurfaceTable(7, 8, 3)},
        {"bb curve", randomBBCurveTable(12, 4)},
    };
    for (const auto& [what, base] : tables) {
        PatchTable t = base;
        addRandomAttributes(t, 7);
        const double worst = compare(t, randomCoords(t, 20, 11));
        std::printf("[ figures ] attributes %s: max |GPU - CPU| %.3g\n", what, worst);
        EXPECT_LE(worst, 1e-6) << what;
    }
}

TEST_F(AttributeComputeTest, BBSplineUvFromItsJsonMatchesTheCpu) {
    const std::string doc = R"({"kind": "surface", "rows": 3, "cols": 4,
        "points": [[0,0,0], [1,0,0.2], [2,0,0], [3,0,0.1], [0,1,0.3], [1,1,1], [2,1,0.5], [3,1,0],
                   [0,2,0], [1,2,0.4], [2,2,0], [3,2,0.2]],
        "weights": [1, 1.2, 0.9, 1, 1.1, 1.5, 1, 0.8, 1, 1, 1.3, 1],
        "u": "natural", "v": "closed",
        "uv": [[0,0], [0.33,0], [0.67,0], [1,0], [0,0.5], [0.33,0.5], [0.67,0.5], [1,0.5],
               [0,1], [0.33,1], [0.67,1], [1,1]]})";
    Result<BBSplineInput> in = parseBBSplineJson(doc, "doc");
    ASSERT_TRUE(in.ok()) << in.error().message;
    Result<BBSpline> s = buildBBSpline(*in);
    ASSERT_TRUE(s.ok()) << s.error().message;
    const double worst = compare(s->table, randomCoords(s->table, 30, 5));
    EXPECT_LE(worst, 1e-6);
}

TEST_F(AttributeComputeTest, BadAttributeOutputsAreErrors) {
    PatchTable t = randomQuinticTable(2, 1);
    addRandomAttributes(t, 1);
    Result<GpuPatchTable> g = uploadPatchTable(*ctx, t);
    ASSERT_TRUE(g.ok()) << g.error().message;
    Result<GpuBuffer> coords = uploadPatchCoords(*ctx, *g, std::vector<PatchCoord>{{0, 0.2, 0.2}}.data(), 1);
    ASSERT_TRUE(coords.ok());
    GpuAttributeOutput bad{1, {g->controlPoints.buffer, 0, 3, 3}};  // "uv" has 2 components
    GpuEvalOutputs out;
    out.attributes = &bad;
    out.attributeCount = 1;
    Status recorded;
    ASSERT_TRUE(submitOneShot(*ctx, [&](VkCommandBuffer cmd) {
        recorded = recordEvaluatePatches(*ctx, evaluator, cmd, *g, coords->buffer, 1, out);
    }).ok());
    ASSERT_FALSE(recorded.ok());
    EXPECT_NE(recorded.error().message.find("length 3, expected the attribute's 2 components"), std::string::npos)
        << recorded.error().message;
    bad = {5, {g->controlPoints.buffer, 0, 2, 2}};
    ASSERT_TRUE(submitOneShot(*ctx, [&](VkCommandBuffer cmd) {
        recorded = recordEvaluatePatches(*ctx, evaluator, cmd, *g, coords->buffer, 1, out);
    }).ok());
    ASSERT_FALSE(recorded.ok());
    EXPECT_NE(recorded.error().message.find("attribute 5 out of range"), std::string::npos) << recorded.error().message;
    destroyBuffer(*ctx, *coords);
    destroyGpuPatchTable(*ctx, *g);
}

} // namespace quintess::test
