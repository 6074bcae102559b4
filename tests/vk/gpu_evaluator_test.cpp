// The compute evaluator against the CPU reference: every patch type, random data, every output
// (positions relative to the bounding-box diagonal, first and second derivatives relative to the
// patch's largest of that order, normals as angles).
#include <algorithm>
#include <chrono>
#include <utility>

#include "quintess/vk_buffers.h"
#include "quintess/vk_commands.h"
#include "quintess/vk_evaluator.h"
#include "vk_test_util.h"

namespace quintess::test {
namespace {

class GpuEvaluatorTest : public test::EvaluatorTest {
protected:

    /// Evaluates every output on both sides; returns the largest differences, normalised per
    /// patch (vk_test_util.h, PerPatchDifferences).
    PerPatchDifferences compare(const PatchTable& table, const std::vector<PatchCoord>& coords, const char* what) {
        PerPatchDifferences f;
        Result<GpuPatchTable> g = uploadPatchTable(*ctx, table);
        EXPECT_TRUE(g.ok()) << (g.ok() ? "" : g.error().message);
        if (!g) return f;
        const size_t n = coords.size();
        std::vector<double> gpuOut(n * kOutputStride), cpuOut(n * kOutputStride);
        const auto t0 = std::chrono::steady_clock::now();
        Status s = evaluatePatchesGpu(*ctx, evaluator, *g, coords.data(), n, wireAllOutputs(gpuOut));
        const auto t1 = std::chrono::steady_clock::now();
        EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
        evaluatePatches(table, coords.data(), n, wireAllOutputs(cpuOut));
        const auto t2 = std::chrono::steady_clock::now();
        destroyGpuPatchTable(*ctx, *g);
        if (!s.ok()) return f;
        f = perPatchDifferences(table, coords, gpuOut, cpuOut);
        std::printf("[ figures  ] %s: %zu points, position %.3g of bbox diag, d1 %.3g, d2 %.3g (rel. to the "
                    "patch's max |d| of that order), normal angle %.3g rad; GPU %.1f ms incl. upload/readback, "
                    "CPU %.1f ms\n",
                    what, n, f.position, f.first, f.second, f.normalAngle,
                    1e3 * std::chrono::duration<double>(t1 - t0).count(),
                    1e3 * std::chrono::duration<double>(t2 - t1).count());
        return f;
    }
};

// Tolerances at about 3 times the largest figures measured on lavapipe (in the comments).
struct Tolerances {
    double first, second, normal = 1e-4;
};

void expectWithin(const PerPatchDifferences& f, const Tolerances& tol) {
    EXPECT_EQ(f.nonFinite, 0u);
    EXPECT_LE(f.position, 1e-5);
    EXPECT_LE(f.normalAngle, tol.normal);
    EXPECT_LE(f.first, tol.first);
    EXPECT_LE(f.second, tol.second);
}

TEST_F(GpuEvaluatorTest, RandomQuinticNetsMatchCpu) {
    const PatchTable t = test::randomQuinticTable(64, 21);
    expectWithin(compare(t, test::randomCoords(t, 200, 5), "quintic triangles"), {1.5e-6, 1.5e-6});  // d1 3.4e-7, d2 3.8e-7
}

TEST_F(GpuEvaluatorTest, RandomGregoryNetsMatchCpu) {
    const PatchTable t = test::randomGregoryTable(64, 22);
    expectWithin(compare(t, test::randomCoords(t, 200, 4), "Gregory triangles"), {1.5e-6, 6e-6});  // d1 3.8e-7, d2 2.0e-6
}

TEST_F(GpuEvaluatorTest, RandomRationalBBGridsMatchCpu) {
    const PatchTable t = test::randomBBSurfaceTable(9, 12, 8);
    expectWithin(compare(t, test::randomCoords(t, 200, 6), "rational BB surfaces"), {1e-5, 2e-5});  // d1 3.0e-6, d2 6.5e-6
}

TEST_F(GpuEvaluatorTest, RandomRationalBBCurvesMatchCpu) {
    const PatchTable t = test::randomBBCurveTable(30, 4);
    expectWithin(compare(t, test::randomCoords(t, 200, 7), "rational BB curves"), {3e-5, 3e-5, 0.0});  // d1 8.4e-6, d2 7.6e-6
}

// A collapsed corner (all of b_500's neighbours at b_500 itself is too much: collapse only the
// first row's direction) must give a finite unit normal close to the CPU fallback.
TEST_F(GpuEvaluatorTest, DegenerateCornerNormalMatchesCpuFallback) {
    PatchTable t = test::randomQuinticTable(1, 99);
    // du = 5 (b_410 - b_500) = 0 at corner (0,0): the corner is degenerate.
    t.controlPoints[quinticIndex(1, 0)] = t.controlPoints[quinticIndex(0, 0)];
    std::vector<PatchCoord> coords = {{0, 0.0, 0.0}};
    Result<GpuPatchTable> g = uploadPatchTable(*ctx, t);
    ASSERT_TRUE(g.ok());
    std::vector<double> normal(3);
    EvalOutputs o;
    o.normal = normal.data();
    ASSERT_TRUE(evaluatePatchesGpu(*ctx, evaluator, *g, coords.data(), 1, o).ok());
    const PatchSample cpu = evaluatePatch(t, coords[0], 1);
    ASSERT_NEAR(glm::length(cpu.normal), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(glm::dvec3(normal[0], normal[1], normal[2])), 1.0, 1e-6);
    const double angle = test::angleBetween(cpu.normal, glm::dvec3(normal[0], normal[1], normal[2]));
    std::printf("[ figures  ] degenerate corner normal angle GPU vs CPU %.3g rad\n", angle);
    EXPECT_LE(angle, 1e-4);
    destroyGpuPatchTable(*ctx, *g);
}

// uploadPatchTable gives the table texel views, so the tests above run evaluate_texel.comp.
// Without them the evaluator reads the storage buffers (evaluate.comp): the same values.
TEST_F(GpuEvaluatorTest, StorageBufferPathMatchesTexelPath) {
    const PatchTable tables[] = {test::randomQuinticTable(13, 4), test::randomBBSurfaceTable(6, 7, 5),
                                 test::randomBBCurveTable(11, 6), test::randomGregoryTable(13, 4)};
    for (const PatchTable& t : tables) {
        Result<GpuPatchTable> g = uploadPatchTable(*ctx, t);
        ASSERT_TRUE(g.ok()) << g.error().message;
        ASSERT_NE(g->controlPointTexels, VK_NULL_HANDLE) << "lavapipe and every desktop GPU have texel buffers";
        ASSERT_NE(g->controlIndexTexels, VK_NULL_HANDLE);
        const std::vector<PatchCoord> coords = test::randomCoords(t, 37, 8);
        const size_t n = coords.size();
        // All seven outputs, interleaved (21 doubles per coordinate).
        auto run = [&](const GpuPatchTable& table, std::vector<double>& buf) {
            buf.assign(n * 21, -1.0);
            Status s = evaluatePatchesGpu(*ctx, evaluator, table, coords.data(), n, test::wireAllOutputs(buf));
            EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
        };
        std::vector<double> texel, storage, cpu(n * 21);
        run(*g, texel);
        // The same table without its views (put back afterwards: the table releases them).
        const VkBufferView pointTexels = std::exchange(g->controlPointTexels, VK_NULL_HANDLE);
        const VkBufferView indexTexels = std::exchange(g->controlIndexTexels, VK_NULL_HANDLE);
        run(*g, storage);
        g->controlPointTexels = pointTexels;
        g->controlIndexTexels = indexTexels;
        EXPECT_EQ(gpuEvaluatorPipelineCount(evaluator, t.type, true), 1u);
        EXPECT_EQ(gpuEvaluatorPipelineCount(evaluator, t.type, false), 1u);
        evaluatePatches(t, coords.data(), n, test::wireAllOutputs(cpu));
        // Per output (3 values each): the largest |CPU| value and the largest difference of the paths.
        double scale[7] = {}, diff[7] = {};
        for (size_t i = 0; i < n * 21; ++i) {
            const size_t out = (i % 21) / 3;
            scale[out] = std::max(scale[out], std::abs(cpu[i]));
            diff[out] = std::max(diff[out], std::abs(texel[i] - storage[i]));
        }
        std::printf("[ figures  ] %s: texel vs storage path, largest difference per output relative to the "
                    "largest |value|:", t.type == PatchType::QuinticTriangle ? "quintic triangles"
                                        : t.type == PatchType::GregoryTriangle ? "Gregory triangles"
                                        : t.type == PatchType::BBSurface   ? "BB surfaces"
                                                                           : "BB curves");
        for (int out = 0; out < 7; ++out) {
            const double s = std::max(scale[out], 1e-300);
            std::printf(" %.3g", diff[out] / s);
            // Same arithmetic, same control points: equal up to rounding at most.
            EXPECT_LE(diff[out], 1e-6 * s) << "output " << out;
        }
        std::printf("\n");
        destroyGpuPatchTable(*ctx, *g);
    }
}

TEST_F(GpuEvaluatorTest, OutOfRangePatchIsAnError) {
    const PatchTable t = test::randomQuinticTable(2, 1);
    Result<GpuPatchTable> g = uploadPatchTable(*ctx, t);
    ASSERT_TRUE(g.ok());
    const PatchCoord bad{5, 0.1, 0.1};
    std::vector<double> pos(3);
    EvalOutputs o;
    o.position = pos.data();
    Status s = evaluatePatchesGpu(*ctx, evaluator, *g, &bad, 1, o);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("patch 5 out of range"), std::string::npos) << s.error().message;
    destroyGpuPatchTable(*ctx, *g);
}

TEST_F(GpuEvaluatorTest, ThroughputAgainstCpu) {
    const PatchTable t = test::randomQuinticTable(256, 3);
    const std::vector<PatchCoord> coords = test::randomCoords(t, 1000, 9);
    Result<GpuPatchTable> g = uploadPatchTable(*ctx, t);
    ASSERT_TRUE(g.ok());
    Result<GpuBuffer> c = uploadPatchCoords(*ctx, *g, coords.data(), coords.size());
    ASSERT_TRUE(c.ok());
    const uint32_t n = uint32_t(coords.size());
    Result<GpuBuffer> out = createBuffer(*ctx, VkDeviceSize(n) * 6 * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                         MemoryUsage::DeviceLocal);
    ASSERT_TRUE(out.ok());
    GpuEvalOutputs o;
    o.position = {out->buffer, 0, 3, 6};
    o.normal = {out->buffer, 3, 3, 6};
    double best = 1e30;
    for (int rep = 0; rep < 3; ++rep) {
        const auto t0 = std::chrono::steady_clock::now();
        Status recorded;
        ASSERT_TRUE(submitOneShot(*ctx, [&](VkCommandBuffer cmd) {
            recorded = recordEvaluatePatches(*ctx, evaluator, cmd, *g, c->buffer, n, o);
        }).ok());
        ASSERT_TRUE(recorded.ok()) << recorded.error().message;
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        ASSERT_TRUE(resetGpuEvaluator(*ctx, evaluator).ok());
    }
    std::vector<double> pos(size_t(n) * 3), nrm(size_t(n) * 3);
    EvalOutputs co;
    co.position = pos.data();
    co.normal = nrm.data();
    const auto t0 = std::chrono::steady_clock::now();
    evaluatePatches(t, coords.data(), n, co);
    const double cpu = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ figures  ] %u quintic points (position+normal): GPU dispatch %.2f Mpts/s, CPU double "
                "%.2f Mpts/s (1 thread), ratio %.2f on '%s'\n", n, n / best * 1e-6, n / cpu * 1e-6,
                cpu / best, ctx->info.name.c_str());
    // The timing is a figure, not a test (machines differ); what the timed dispatches wrote is:
    // the recorded path (float outputs, 6 per point) gives the CPU's positions and normals.
    std::vector<float> gpu(size_t(n) * 6);
    ASSERT_TRUE(submitOneShot(*ctx, [&](VkCommandBuffer cmd) { recordHostReadBarrier(cmd); }).ok());
    ASSERT_TRUE(readbackBuffer(*ctx, *out, gpu.data(), VkDeviceSize(gpu.size() * sizeof(float))).ok());
    const double diag = boundingBox(t).diagonal();
    double position = 0, normal = 0;
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec3 p(gpu[6 * i], gpu[6 * i + 1], gpu[6 * i + 2]), m(gpu[6 * i + 3], gpu[6 * i + 4], gpu[6 * i + 5]);
        position = std::max(position, glm::length(p - glm::dvec3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2])) / diag);
        normal = std::max(normal, test::angleBetween(m, glm::dvec3(nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2])));
    }
    EXPECT_LE(position, 1e-5);
    EXPECT_LE(normal, 1e-4);
    destroyBuffer(*ctx, *out);
    destroyBuffer(*ctx, *c);
    destroyGpuPatchTable(*ctx, *g);
}

} // namespace
} // namespace quintess::test
