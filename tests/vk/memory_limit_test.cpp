// Device memory exhausted, and device limits exceeded, by large inputs: every allocation path
// gives a clear Error (what, how many bytes, which heap or limit), nothing crashes, the
// validation layer stays silent, nothing stays allocated, and the context keeps working (a small
// evaluation afterwards matches the CPU).
//
// Exhaustion is simulated with VulkanContextOptions::deviceMemoryLimit / env
// QUINTESS_DEVICE_MEMORY_LIMIT (honoured by allocateDeviceMemory, which every quintess allocation
// goes through); smaller devices are simulated by lowering the limits and heap sizes the context
// reports (ctx->info.limits, ctx->memoryProperties), which quintess checks against up front. The
// real device's limits are larger, so the validation layer still sees valid usage.
#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "quintess/vk_evaluator.h"
#include "quintess/vk_tessellation.h"
#include "vk_test_util.h"

namespace quintess::test {
namespace {

constexpr VkDeviceSize kLimit = 1u << 20; // 1 MiB

struct ScopedEnv {
    ScopedEnv(const char* n, const char* value) : name(n) {
        const char* o = std::getenv(n);
        had = o != nullptr;
        if (o) old = o;
        if (value) setenv(n, value, 1);
        else unsetenv(n);
    }
    ~ScopedEnv() {
        if (had) setenv(name.c_str(), old.c_str(), 1);
        else unsetenv(name.c_str());
    }
    std::string name, old;
    bool had = false;
};

#define EXPECT_CONTAINS(text, part) \
    EXPECT_NE(std::string(text).find(part), std::string::npos) << "expected \"" << (part) << "\" in: " << (text)

/// Evaluates positions and normals of random coordinates on the GPU and compares with the CPU
/// evaluator; returns the number of coordinates checked.
size_t checkSmallEvaluationMatchesCpu(VulkanContext& ctx, GpuEvaluator& e, uint32_t seed) {
    const PatchTable t = test::randomQuinticTable(3, seed);
    Result<GpuPatchTable> g = uploadPatchTable(ctx, t);
    EXPECT_TRUE(g.ok()) << (g.ok() ? "" : g.error().message);
    if (!g) return 0;
    const std::vector<PatchCoord> coords = test::randomCoords(t, 20, seed);
    std::vector<double> pos(coords.size() * 3), nrm(coords.size() * 3);
    EvalOutputs out;
    out.position = pos.data();
    out.normal = nrm.data();
    const Status s = evaluatePatchesGpu(ctx, e, *g, coords.data(), coords.size(), out);
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
    destroyGpuPatchTable(ctx, *g);
    if (!s) return 0;
    const double diag = boundingBox(t).diagonal();
    for (size_t i = 0; i < coords.size(); ++i) {
        const PatchSample c = evaluatePatch(t, coords[i], 1);
        const glm::dvec3 p(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]), n(nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]);
        EXPECT_LE(glm::length(p - c.position) / diag, 1e-6) << "coordinate " << i;
        EXPECT_LE(test::angleBetween(n, c.normal), 1e-4) << "coordinate " << i;
    }
    return coords.size();
}

TEST(DeviceMemoryLimit, ParsesByteCounts) {
    const std::pair<const char*, VkDeviceSize> good[] = {
        {"1048576", 1048576}, {"64K", 65536}, {"64k", 65536}, {"256M", 256ull << 20},
        {"2G", 2ull << 30},   {"3KiB", 3072}, {"1", 1}};
    for (const auto& [text, value] : good) {
        Result<VkDeviceSize> r = parseByteCount(text);
        ASSERT_TRUE(r.ok()) << text << ": " << r.error().message;
        EXPECT_EQ(*r, value) << text;
    }
    for (const char* bad : {"", "abc", "12X", "K", "-5", "1.5M", "0", "99999999999G", "1 M"}) {
        Result<VkDeviceSize> r = parseByteCount(bad);
        EXPECT_FALSE(r.ok()) << "'" << bad << "' was accepted";
        if (!r) {
            EXPECT_CONTAINS(r.error().message, "'" + std::string(bad) + "'");
        }
    }
}

TEST(DeviceMemoryLimit, EnvironmentVariableSetsTheBudgetAndTheOptionWins) {
    {
        ScopedEnv env("QUINTESS_DEVICE_MEMORY_LIMIT", "64K");
        Result<std::unique_ptr<VulkanContext>> ctx = createVulkanContext();
        ASSERT_TRUE(ctx.ok()) << ctx.error().message;
        EXPECT_EQ((*ctx)->deviceMemoryLimit, 65536u);
        EXPECT_EQ((*ctx)->deviceMemoryLimitSource, "QUINTESS_DEVICE_MEMORY_LIMIT=64K");
        VulkanContextOptions o;
        o.deviceMemoryLimit = 12345;
        Result<std::unique_ptr<VulkanContext>> withOption = createVulkanContext(o);
        ASSERT_TRUE(withOption.ok()) << withOption.error().message;
        EXPECT_EQ((*withOption)->deviceMemoryLimit, 12345u);
        EXPECT_EQ((*withOption)->deviceMemoryLimitSource, "VulkanContextOptions::deviceMemoryLimit");
    }
    {
        ScopedEnv env("QUINTESS_DEVICE_MEMORY_LIMIT", "lots");
        Result<std::unique_ptr<VulkanContext>> ctx = createVulkanContext();
        ASSERT_FALSE(ctx.ok());
        EXPECT_CONTAINS(ctx.error().message, "QUINTESS_DEVICE_MEMORY_LIMIT");
        EXPECT_CONTAINS(ctx.error().message, "'lots'");
    }
    {
        ScopedEnv env("QUINTESS_DEVICE_MEMORY_LIMIT", nullptr);
        Result<std::unique_ptr<VulkanContext>> ctx = createVulkanContext();
        ASSERT_TRUE(ctx.ok()) << ctx.error().message;
        EXPECT_EQ((*ctx)->deviceMemoryLimit, 0u);
    }
}

/// A validated context with a 1 MiB device-memory budget and an evaluator.
class LimitedMemoryTest : public ::testing::Test {
protected:
    void SetUp() override {
        VulkanContextOptions o;
        o.validation = true;
        o.synchronizationValidation = true;
        o.deviceMemoryLimit = kLimit;
        Result<std::unique_ptr<VulkanContext>> c = createVulkanContext(o);
        ASSERT_TRUE(c.ok()) << c.error().message;
        ctx = std::move(c).value();
        ASSERT_EQ(ctx->deviceMemoryLimit, kLimit);
        Result<GpuEvaluator> e = createGpuEvaluator(*ctx);
        ASSERT_TRUE(e.ok()) << e.error().message;
        evaluator = std::move(*e);
        baseline = deviceMemoryInUse(*ctx);
        EXPECT_GT(baseline, 0u); // the evaluator's placeholder buffer is counted
        EXPECT_LT(baseline, 4096u);
    }
    void TearDown() override {
        if (!ctx) return;
        destroyGpuEvaluator(*ctx, evaluator);
        EXPECT_EQ(deviceMemoryInUse(*ctx), 0u);
        vkDeviceWaitIdle(ctx->device);
        EXPECT_EQ(validationIssueCount(*ctx), 0u) << validationReport(*ctx);
    }
    std::unique_ptr<VulkanContext> ctx;
    GpuEvaluator evaluator;
    VkDeviceSize baseline = 0;
};

TEST_F(LimitedMemoryTest, PatchTableOverTheBudgetIsAClearErrorAndTheContextStaysUsable) {
    // 4000 patches: 84000 points = 1344000 bytes as vec4, more than the 1 MiB budget by itself.
    const PatchTable big = test::randomQuinticTable(4000, 1);
    Result<GpuPatchTable> g = uploadPatchTable(*ctx, big);
    ASSERT_FALSE(g.ok());
    const std::string& m = g.error().message;
    EXPECT_CONTAINS(m, "out of device memory for patch table control points (84000 points of 4000 patches)");
    EXPECT_CONTAINS(m, "1344000 bytes");
    EXPECT_CONTAINS(m, "device memory limit of 1048576 bytes (1.00 MiB)");
    EXPECT_CONTAINS(m, "VulkanContextOptions::deviceMemoryLimit");
    EXPECT_CONTAINS(m, "heap 0 (");
    EXPECT_CONTAINS(m, ctx->info.name);
    EXPECT_EQ(deviceMemoryInUse(*ctx), baseline);
    EXPECT_EQ(checkSmallEvaluationMatchesCpu(*ctx, evaluator, 5), 3u * 23u);
    EXPECT_EQ(deviceMemoryInUse(*ctx), baseline);
}

TEST_F(LimitedMemoryTest, StagingBufferOverTheBudgetNamesTheUpload) {
    // 2000 patches: the points (672000 bytes) and indices (168000 bytes) fit, the staging buffer
    // for the points does not.
    const PatchTable big = test::randomQuinticTable(2000, 2);
    Result<GpuPatchTable> g = uploadPatchTable(*ctx, big);
    ASSERT_FALSE(g.ok());
    const std::string& m = g.error().message;
    EXPECT_CONTAINS(m, "uploading patch table control points (42000 points of 2000 patches)");
    EXPECT_CONTAINS(m, "out of device memory for staging buffer of an upload of 672000 bytes");
    EXPECT_CONTAINS(m, "device memory limit of 1048576 bytes");
    EXPECT_EQ(deviceMemoryInUse(*ctx), baseline);
    EXPECT_EQ(checkSmallEvaluationMatchesCpu(*ctx, evaluator, 6), 3u * 23u);
}

TEST_F(LimitedMemoryTest, CoordinatesOverTheBudgetAreAClearError) {
    const PatchTable t = test::randomQuinticTable(3, 3);
    Result<GpuPatchTable> g = uploadPatchTable(*ctx, t);
    ASSERT_TRUE(g.ok()) << g.error().message;
    const VkDeviceSize withTable = deviceMemoryInUse(*ctx);
    // 100000 coordinates: 1600000 bytes of GpuPatchCoord.
    const std::vector<PatchCoord> coords(100000, PatchCoord{1, 0.25, 0.25});
    std::vector<double> pos(coords.size() * 3, -7.0);
    EvalOutputs out;
    out.position = pos.data();
    const Status s = evaluatePatchesGpu(*ctx, evaluator, *g, coords.data(), coords.size(), out);
    ASSERT_FALSE(s.ok());
    EXPECT_CONTAINS(s.error().message, "out of device memory for evaluatePatchesGpu: patch coordinates (100000)");
    EXPECT_CONTAINS(s.error().message, "1600000 bytes");
    EXPECT_CONTAINS(s.error().message, "limit of 1048576 bytes");
    EXPECT_EQ(pos[0], -7.0); // nothing written
    EXPECT_EQ(deviceMemoryInUse(*ctx), withTable);
    // uploadPatchCoords on its own says the same.
    Result<GpuBuffer> b = uploadPatchCoords(*ctx, *g, coords.data(), coords.size());
    ASSERT_FALSE(b.ok());
    EXPECT_CONTAINS(b.error().message, "out of device memory for patch coordinates (100000)");
    EXPECT_EQ(deviceMemoryInUse(*ctx), withTable);
    destroyGpuPatchTable(*ctx, *g);
    EXPECT_EQ(checkSmallEvaluationMatchesCpu(*ctx, evaluator, 7), 3u * 23u);
}

TEST_F(LimitedMemoryTest, OutputBufferOverTheBudgetIsAClearError) {
    const PatchTable t = test::randomQuinticTable(3, 4);
    Result<GpuPatchTable> g = uploadPatchTable(*ctx, t);
    ASSERT_TRUE(g.ok()) << g.error().message;
    // 20000 coordinates: 320000 bytes of coordinates fit; every output (7 x 3 floats) is
    // 20000 * 84 = 1680000 bytes, which does not.
    const std::vector<PatchCoord> coords(20000, PatchCoord{2, 0.5, 0.25});
    std::vector<double> all(coords.size() * 21);
    EvalOutputs out;
    double** slots[] = {&out.position, &out.du, &out.dv, &out.normal, &out.duu, &out.duv, &out.dvv};
    for (size_t i = 0; i < 7; ++i) *slots[i] = all.data() + i * coords.size() * 3;
    const Status s = evaluatePatchesGpu(*ctx, evaluator, *g, coords.data(), coords.size(), out);
    ASSERT_FALSE(s.ok());
    EXPECT_CONTAINS(s.error().message,
                    "out of device memory for evaluatePatchesGpu: outputs (7 per coordinate, 20000 coordinates)");
    EXPECT_CONTAINS(s.error().message, "1680000 bytes");
    destroyGpuPatchTable(*ctx, *g);
    EXPECT_EQ(deviceMemoryInUse(*ctx), baseline);
    EXPECT_EQ(checkSmallEvaluationMatchesCpu(*ctx, evaluator, 8), 3u * 23u);
}

TEST_F(LimitedMemoryTest, OffscreenTargetOverTheBudgetIsAClearError) {
    // 1024 x 1024 RGBA8: 4 MiB for the colour image alone.
    Result<OffscreenTarget> t = createOffscreenTarget(*ctx, 1024, 1024);
    ASSERT_FALSE(t.ok());
    EXPECT_CONTAINS(t.error().message, "out of device memory for offscreen colour image (1024x1024)");
    EXPECT_CONTAINS(t.error().message, "limit of 1048576 bytes");
    EXPECT_EQ(deviceMemoryInUse(*ctx), baseline);
    Result<OffscreenTarget> small = createOffscreenTarget(*ctx, 64, 64);
    ASSERT_TRUE(small.ok()) << small.error().message;
    EXPECT_GT(deviceMemoryInUse(*ctx), baseline + 2 * 64 * 64 * 4 - 1);
    destroyOffscreenTarget(*ctx, *small);
    EXPECT_EQ(deviceMemoryInUse(*ctx), baseline);
}

/// A validated context whose reported limits a test lowers to those of a smaller device.
class SmallDeviceTest : public test::EvaluatorTest {
protected:
    void SetUp() override {
        test::EvaluatorTest::SetUp();
        ASSERT_NE(ctx, nullptr);
        real = ctx->info;
        realMemory = ctx->memoryProperties;
        baseline = deviceMemoryInUse(*ctx);
    }
    void TearDown() override {
        if (ctx) {
            ctx->info = real;
            ctx->memoryProperties = realMemory;
        }
        test::EvaluatorTest::TearDown();  // destroys the evaluator
        if (ctx) {
            EXPECT_EQ(deviceMemoryInUse(*ctx), 0u);
        }
    }
    VulkanDeviceInfo real;
    VkPhysicalDeviceMemoryProperties realMemory{};
    VkDeviceSize baseline = 0;
};

TEST_F(SmallDeviceTest, PatchTableOverMaxStorageBufferRangeFailsBeforeAllocating) {
    ctx->info.limits.maxStorageBufferRange = 65536;
    const PatchTable big = test::randomQuinticTable(400, 9); // 8400 points: 134400 bytes
    Result<GpuPatchTable> g = uploadPatchTable(*ctx, big);
    ASSERT_FALSE(g.ok());
    EXPECT_CONTAINS(g.error().message, "patch table control points (8400 points of 400 patches): 134400 bytes");
    EXPECT_CONTAINS(g.error().message, "exceed maxStorageBufferRange (65536 bytes (64.00 KiB))");
    EXPECT_EQ(deviceMemoryInUse(*ctx), baseline);
    EXPECT_EQ(checkSmallEvaluationMatchesCpu(*ctx, evaluator, 10), 3u * 23u);
}

TEST_F(SmallDeviceTest, HeapSmallerThanTheTableIsAClearError) {
    const VkDeviceSize heapSize = 100000;
    for (uint32_t h = 0; h < ctx->memoryProperties.memoryHeapCount; ++h) ctx->memoryProperties.memoryHeaps[h].size = heapSize;
    const PatchTable big = test::randomQuinticTable(400, 11); // 134400 bytes of points
    Result<GpuPatchTable> g = uploadPatchTable(*ctx, big);
    ASSERT_FALSE(g.ok());
    EXPECT_CONTAINS(g.error().message, "out of device memory for patch table control points (8400 points of 400 patches)");
    EXPECT_CONTAINS(g.error().message, "exceed the size of heap ");
    EXPECT_CONTAINS(g.error().message, "(100000 bytes (97.66 KiB), ");
    EXPECT_EQ(deviceMemoryInUse(*ctx), baseline);
    ctx->memoryProperties = realMemory;
    EXPECT_EQ(checkSmallEvaluationMatchesCpu(*ctx, evaluator, 12), 3u * 23u);
}

TEST_F(SmallDeviceTest, MaxAllocationAndMaxBufferSizeAreCheckedUpFront) {
    ctx->info.maxMemoryAllocationSize = 4096;
    Result<GpuBuffer> b = createBuffer(*ctx, 8192, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal, "a test buffer");
    ASSERT_FALSE(b.ok());
    EXPECT_CONTAINS(b.error().message, "out of device memory for a test buffer: 8192 bytes (8.00 KiB) in one allocation "
                                       "exceed maxMemoryAllocationSize (4096 bytes (4.00 KiB))");
    ctx->info = real;
    ctx->info.maxBufferSize = 1000;
    b = createBuffer(*ctx, 1001, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::HostVisible, "another test buffer");
    ASSERT_FALSE(b.ok());
    EXPECT_CONTAINS(b.error().message, "cannot create a buffer for another test buffer: 1001 bytes exceed "
                                       "maxBufferSize (1000 bytes)");
    b = createBuffer(*ctx, 0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::HostVisible, "an empty buffer");
    ASSERT_FALSE(b.ok());
    EXPECT_CONTAINS(b.error().message, "0 bytes for an empty buffer");
    EXPECT_EQ(deviceMemoryInUse(*ctx), baseline);
    ctx->info = real;
    Result<OffscreenTarget> t = createOffscreenTarget(*ctx, real.limits.maxImageDimension2D + 1, 4);
    ASSERT_FALSE(t.ok());
    EXPECT_CONTAINS(t.error().message, "maxImageDimension2D");
    EXPECT_EQ(deviceMemoryInUse(*ctx), baseline);
}

TEST_F(SmallDeviceTest, LargeEvaluationsGoInBatchesThatFitTheDeviceLimits) {
    // 10 workgroups of 64 per dispatch, and 12 KiB per storage binding: at most 640 coordinates
    // per dispatch, 512 (12 KiB / 24 bytes of position + normal) per output binding.
    ctx->info.limits.maxComputeWorkGroupCount[0] = 10;
    ctx->info.limits.maxStorageBufferRange = 12288;
    const PatchTable t = test::randomQuinticTable(3, 13);
    Result<GpuPatchTable> g = uploadPatchTable(*ctx, t);
    ASSERT_TRUE(g.ok()) << g.error().message;
    std::vector<PatchCoord> coords;
    for (int rep = 0; rep < 40; ++rep)
        for (const PatchCoord& c : test::randomCoords(t, 30, 100 + rep)) coords.push_back(c);
    ASSERT_EQ(coords.size(), 40u * 3u * 33u); // 3960: 8 batches
    std::vector<double> pos(coords.size() * 3, 0.0), nrm(coords.size() * 3, 0.0);
    EvalOutputs out;
    out.position = pos.data();
    out.normal = nrm.data();
    const Status s = evaluatePatchesGpu(*ctx, evaluator, *g, coords.data(), coords.size(), out);
    ASSERT_TRUE(s.ok()) << s.error().message;
    const double diag = boundingBox(t).diagonal();
    double worst = 0;
    for (size_t i = 0; i < coords.size(); ++i) {
        const PatchSample c = evaluatePatch(t, coords[i], 1);
        worst = std::max(worst, glm::length(glm::dvec3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]) - c.position) / diag);
        EXPECT_LE(test::angleBetween(glm::dvec3(nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]), c.normal), 1e-4) << i;
    }
    EXPECT_LE(worst, 1e-6);
    // One recorded dispatch may not exceed the workgroup count: a clear error, nothing recorded.
    Result<GpuBuffer> cb = uploadPatchCoords(*ctx, *g, coords.data(), 641);
    ASSERT_TRUE(cb.ok()) << cb.error().message;
    Status recorded;
    GpuEvalOutputs gout;
    Result<GpuBuffer> ob = createBuffer(*ctx, 641 * 12, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::HostVisible);
    ASSERT_TRUE(ob.ok()) << ob.error().message;
    gout.position = {ob->buffer, 0, 3, 3};
    ASSERT_TRUE(submitOneShot(*ctx, [&](VkCommandBuffer cmd) {
                    recorded = recordEvaluatePatches(*ctx, evaluator, cmd, *g, cb->buffer, 641, gout);
                }).ok());
    ASSERT_FALSE(recorded.ok());
    EXPECT_CONTAINS(recorded.error().message, "641 coordinates need 11 workgroups of 64, more than "
                                              "maxComputeWorkGroupCount[0] (10)");
    destroyBuffer(*ctx, *ob);
    destroyBuffer(*ctx, *cb);
    destroyGpuPatchTable(*ctx, *g);
}

// The capture buffer is bound whole: with room for 200 vertices per binding, the 450 vertices of
// six patches at level 9 come in several submissions, and they are the vertices of one.
TEST_F(SmallDeviceTest, CaptureBeyondMaxStorageBufferRangeGoesInBatches) {
    const PatchTable t = test::randomQuinticTable(6, 17);
    Result<OffscreenTarget> target = createOffscreenTarget(*ctx, 64, 64);
    ASSERT_TRUE(target.ok()) << target.error().message;
    TessellationPipelineOptions o;
    o.type = t.type;
    o.polygonMode = VK_POLYGON_MODE_LINE;
    Result<GpuTessellator> tess = createGpuTessellator(*ctx, o);
    ASSERT_TRUE(tess.ok()) << tess.error().message;
    Result<GpuPatchTable> g = uploadPatchTable(*ctx, t);
    ASSERT_TRUE(g.ok()) << g.error().message;
    TessellationParams p;
    p.viewport = {64, 64};
    p.uniformLevel = 9; // 75 vertices per patch, 450 in all
    Result<std::vector<gpu::GpuTessVertex>> one = tessellateAndCapture(*ctx, *tess, *g, *target, p);
    ASSERT_TRUE(one.ok()) << one.error().message;
    ASSERT_EQ(one->size(), 450u);
    // The test hook: a smaller maxStorageBufferRange, as a device with less would have.
    ctx->info.limits.maxStorageBufferRange = uint32_t(16 + 200 * sizeof(gpu::GpuTessVertex));
    Result<std::vector<gpu::GpuTessVertex>> batched = tessellateAndCapture(*ctx, *tess, *g, *target, p);
    ctx->info = real;
    ASSERT_TRUE(batched.ok()) << batched.error().message;
    ASSERT_EQ(batched->size(), one->size());
    // The same records, in any order (the order within one submission is the atomics').
    auto sorted = [](std::vector<gpu::GpuTessVertex> v) {
        std::vector<std::vector<uint8_t>> bytes;
        for (const gpu::GpuTessVertex& r : v) {
            const auto* b = reinterpret_cast<const uint8_t*>(&r);
            bytes.emplace_back(b, b + sizeof(r));
        }
        std::sort(bytes.begin(), bytes.end());
        return bytes;
    };
    EXPECT_TRUE(sorted(*one) == sorted(*batched)) << "batched capture differs from one submission";
    // A single patch that does not fit is an error naming the patch and the sizes.
    ctx->info.limits.maxStorageBufferRange = uint32_t(16 + 50 * sizeof(gpu::GpuTessVertex));
    p.captureCapacity = 0;
    Result<std::vector<gpu::GpuTessVertex>> tooSmall = tessellateAndCapture(*ctx, *tess, *g, *target, p);
    ctx->info = real;
    ASSERT_FALSE(tooSmall.ok());
    EXPECT_CONTAINS(tooSmall.error().message, "tessellateAndCapture: patch 0 alone produced 75 vertices, more than "
                                              "the 50 the capture buffer holds");
    destroyGpuPatchTable(*ctx, *g);
    destroyGpuTessellator(*ctx, *tess);
    destroyOffscreenTarget(*ctx, *target);
}

// Host memory: tessellateAndCapture and tessellateToMesh compare what their results need with
// what the machine has (QUINTESS_HOST_MEMORY_LIMIT pretends a small machine) before any GPU work.
TEST(HostMemoryLimit, EstimatesFollowTheOddLevelAndThePatchType) {
    TessellationParams p;
    p.uniformLevel = 8; // fractional odd: 9 segments per edge
    // A triangle: rings of 9, 7, 5, 3 and 1 segments per side, 75 vertices and 121 triangles;
    // a quad: a 10 x 10 grid of vertices, 162 triangles; a curve: 10 vertices, 9 segments.
    EXPECT_EQ(tessellationHostBytes(PatchType::QuinticTriangle, 10, p, false), 10u * 75u * sizeof(gpu::GpuTessVertex));
    EXPECT_EQ(tessellationHostBytes(PatchType::BBSurface, 10, p, false), 10u * 100u * sizeof(gpu::GpuTessVertex));
    EXPECT_EQ(tessellationHostBytes(PatchType::BBCurve, 10, p, false), 10u * 10u * sizeof(gpu::GpuTessVertex));
    const uint64_t triangles = tessellationHostBytes(PatchType::QuinticTriangle, 10, p, true);
    EXPECT_GT(triangles, 10u * 121u * sizeof(gpu::GpuTessPrimitive)); // at least the captured primitives
    EXPECT_EQ(tessellationHostBytes(PatchType::BBSurface, 10, p, true) * 121, triangles * 162);
    EXPECT_EQ(tessellationHostBytes(PatchType::BBCurve, 10, p, true) * 121, triangles * 9);
    p.uniformLevel = 9;
    EXPECT_EQ(tessellationHostBytes(PatchType::QuinticTriangle, 10, p, true), triangles);
    p.uniformLevel = 66; // split two ways: 4 sub-patches of level 33 (the lattice points counted per sub-patch)
    EXPECT_EQ(tessellationHostBytes(PatchType::BBSurface, 10, p, false), 10u * 4u * 34u * 34u * sizeof(gpu::GpuTessVertex));
    EXPECT_EQ(tessellationHostBytes(PatchType::BBCurve, 10, p, false), 10u * 2u * 34u * sizeof(gpu::GpuTessVertex));
    p.adaptivePixels = 8; // known only once drawn
    EXPECT_EQ(tessellationHostBytes(PatchType::QuinticTriangle, 10, p, true), 0u);
}

TEST(HostMemoryLimit, EnvironmentVariablePretendsASmallMachine) {
    {
        ScopedEnv env("QUINTESS_HOST_MEMORY_LIMIT", "16K");
        Result<uint64_t> have = availableHostMemory();
        ASSERT_TRUE(have.ok()) << have.error().message;
        EXPECT_EQ(*have, 16384u);
        EXPECT_TRUE(checkHostMemory("who", "what", 16384).ok());
        const Status s = checkHostMemory("who", "what", 16385);
        ASSERT_FALSE(s.ok());
        EXPECT_EQ(s.error().message, "who: what needs about 16385 bytes (16.00 KiB) of host memory, 16384 bytes "
                                     "(16.00 KiB) are available (QUINTESS_HOST_MEMORY_LIMIT=16K)");
    }
    {
        ScopedEnv env("QUINTESS_HOST_MEMORY_LIMIT", "lots");
        const Status s = checkHostMemory("who", "what", 1);
        ASSERT_FALSE(s.ok());
        EXPECT_CONTAINS(s.error().message, "who: QUINTESS_HOST_MEMORY_LIMIT: ");
    }
    ScopedEnv env("QUINTESS_HOST_MEMORY_LIMIT", nullptr);
    Result<uint64_t> real = availableHostMemory();
    ASSERT_TRUE(real.ok()) << real.error().message;
    EXPECT_GT(*real, 1u << 20); // this machine's MemAvailable
}

TEST_F(SmallDeviceTest, TessellationOverTheHostMemoryIsAnErrorBeforeAnyGpuWork) {
    const PatchTable t = test::randomQuinticTable(6, 17);
    Result<OffscreenTarget> target = createOffscreenTarget(*ctx, 64, 64);
    ASSERT_TRUE(target.ok()) << target.error().message;
    TessellationPipelineOptions o;
    o.type = t.type;
    o.polygonMode = VK_POLYGON_MODE_LINE;
    Result<GpuTessellator> tess = createGpuTessellator(*ctx, o);
    ASSERT_TRUE(tess.ok()) << tess.error().message;
    o.capturePrimitives = true;
    Result<GpuTessellator> meshTess = createGpuTessellator(*ctx, o);
    ASSERT_TRUE(meshTess.ok()) << meshTess.error().message;
    Result<GpuPatchTable> g = uploadPatchTable(*ctx, t);
    ASSERT_TRUE(g.ok()) << g.error().message;
    TessellationParams p;
    p.viewport = {64, 64};
    p.uniformLevel = 9; // 75 vertices and 121 triangles per patch
    {
        ScopedEnv env("QUINTESS_HOST_MEMORY_LIMIT", "16K");
        const VkDeviceSize before = deviceMemoryInUse(*ctx);
        Result<std::vector<gpu::GpuTessVertex>> v = tessellateAndCapture(*ctx, *tess, *g, *target, p);
        ASSERT_FALSE(v.ok());
        EXPECT_EQ(v.error().message, "tessellateAndCapture: level 9 on 6 patches (the captured vertices) needs about "
                                     "64800 bytes (63.28 KiB) of host memory, 16384 bytes (16.00 KiB) are available "
                                     "(QUINTESS_HOST_MEMORY_LIMIT=16K)");
        Result<TessellatedMesh> m = tessellateToMesh(*ctx, *meshTess, t, p, nullptr);
        ASSERT_FALSE(m.ok());
        EXPECT_CONTAINS(m.error().message, "tessellateToMesh: level 9 on 6 patches (the captured primitives and the "
                                           "mesh built from them) needs about ");
        EXPECT_CONTAINS(m.error().message, "16384 bytes (16.00 KiB) are available (QUINTESS_HOST_MEMORY_LIMIT=16K)");
        EXPECT_EQ(deviceMemoryInUse(*ctx), before); // nothing was allocated: no GPU work
    }
    {
        // Enough: the same calls work.
        ScopedEnv env("QUINTESS_HOST_MEMORY_LIMIT", "1G");
        Result<std::vector<gpu::GpuTessVertex>> v = tessellateAndCapture(*ctx, *tess, *g, *target, p);
        ASSERT_TRUE(v.ok()) << v.error().message;
        EXPECT_EQ(v->size(), 6u * 75u);
        Result<TessellatedMesh> m = tessellateToMesh(*ctx, *meshTess, t, p, nullptr);
        ASSERT_TRUE(m.ok()) << m.error().message;
        EXPECT_EQ(m->indices.size(), 6u * 121u * 3u);
    }
    destroyGpuPatchTable(*ctx, *g);
    destroyGpuTessellator(*ctx, *tess);
    destroyGpuTessellator(*ctx, *meshTess);
    destroyOffscreenTarget(*ctx, *target);
}

// Adaptive levels: tessellateToMesh bounds what it will produce from the table's control points
// (every patch at its edges' highest level in that view) and checks it before any GPU work. The
// bound must hold, and be close enough to matter.
TEST_F(SmallDeviceTest, AdaptiveTessellationIsBoundedBeforeAnyGpuWork) {
    Result<PatchTable> icosahedron = test::icosahedronPatches(G1Construction::Global);
    ASSERT_TRUE(icosahedron.ok()) << icosahedron.error().message;
    TessellationParams one;
    one.uniformLevel = 1; // one triangle: the bytes per primitive of the estimate
    const double perPrimitive = double(tessellationHostBytes(PatchType::QuinticTriangle, 1, one, true));
    for (const PatchTable& t : {*icosahedron, test::closedBBTorus(8, 12)}) {
        TessellationPipelineOptions o;
        o.type = t.type;
        o.capturePrimitives = true;
        Result<GpuTessellator> tess = createGpuTessellator(*ctx, o);
        ASSERT_TRUE(tess.ok()) << tess.error().message;
        const BoundingBox box = boundingBox(t);
        const glm::dvec3 centre = 0.5 * (box.min + box.max);
        const double r = 0.5 * box.diagonal();
        glm::dmat4 proj = glm::perspectiveRH_ZO(glm::radians(50.0), 1.0, 0.01 * r, 6.0 * r);
        proj[1][1] *= -1.0;
        // Outside: the eye 2.5 r from the centre, every point in front of it, the near side much
        // finer. maxLevel 126: the draw is split two ways, and its far patches' sub-patches are
        // at level 1 or 3 however coarse their edges are. Inside: the eye at the centre, edges
        // reaching behind it drawn at the highest level.
        struct View { bool inside; float maxLevel; };
        for (const View& view : {View{false, 64.0f}, View{false, 126.0f}, View{true, 64.0f}}) {
            const float maxLevel = view.maxLevel;
            const glm::dvec3 eye = view.inside ? centre : centre + glm::dvec3(0.3, -2.5, 0.4) * r;
            TessellationParams p;
            p.viewProjection = glm::mat4(proj * glm::lookAtRH(eye, centre + glm::dvec3(0, 1, 0) * r, glm::dvec3(0, 0, 1)));
            p.viewport = {256, 256};
            p.adaptivePixels = 3.0f;
            p.maxLevel = maxLevel;
            const uint64_t bound = tessellationHostBytes(t, p, true);
            EXPECT_EQ(tessellationHostBytes(t.type, t.patchCount(), p, true), 0u); // the table is needed
            {
                ScopedEnv env("QUINTESS_HOST_MEMORY_LIMIT", std::to_string(bound - 1).c_str());
                const VkDeviceSize before = deviceMemoryInUse(*ctx);
                Result<TessellatedMesh> m = tessellateToMesh(*ctx, *tess, t, p, nullptr);
                ASSERT_FALSE(m.ok());
                EXPECT_CONTAINS(m.error().message, "tessellateToMesh: adaptive levels of 3 px (up to level ");
                EXPECT_CONTAINS(m.error().message, ") on " + std::to_string(t.patchCount()) +
                                                       " patches (the captured primitives and the mesh built from "
                                                       "them) needs about " + std::to_string(bound) + " bytes");
                EXPECT_EQ(deviceMemoryInUse(*ctx), before); // refused before any GPU work
            }
            ScopedEnv env("QUINTESS_HOST_MEMORY_LIMIT", std::to_string(bound).c_str());
            Result<TessellatedMesh> m = tessellateToMesh(*ctx, *tess, t, p, nullptr);
            ASSERT_TRUE(m.ok()) << m.error().message;
            const double triangles = double(m->indices.size() / 3), bounded = double(bound) / perPrimitive;
            std::printf("[ figures  ] %s, adaptive 3 px, eye %s, max level %.0f (split %u): %.0f triangles, bound "
                        "%.0f (%.2f x)\n", isTrianglePatch(t.type) ? "quintic icosahedron" : "BB torus",
                        view.inside ? "inside" : "outside", maxLevel, tessellationSplit(p), triangles, bounded,
                        bounded / triangles);
            EXPECT_GE(bounded, triangles);
            // Quads: both inner levels taken at the highest edge. Edges wholly behind the eye are
            // drawn at level 1 but bounded at the highest.
            if (!view.inside) {
                EXPECT_LT(bounded, 2.0 * triangles);
            }
        }
        destroyGpuTessellator(*ctx, *tess);
    }
}

// An edge reaching behind the eye: the control stage's screen length is meaningless there (its
// points behind project to 1e9), so the stage may draw it at the highest level, and the bound
// must take it so. A curve from behind the eye to far ahead, its points ahead within a pixel.
TEST_F(SmallDeviceTest, AdaptiveBoundTakesEdgesBehindTheEyeAtTheHighestLevel) {
    PatchTable t;
    t.type = PatchType::BBCurve;
    for (double y : {-1.0, 50.0, 50.5, 51.0}) t.controlPoints.push_back({glm::dvec3(0.001 * y, y, 0.0), 1.0});
    t.controlIndices = {0, 1, 2, 3};
    glm::dmat4 proj = glm::perspectiveRH_ZO(glm::radians(50.0), 1.0, 0.01, 100.0);
    proj[1][1] *= -1.0;
    TessellationParams p;
    p.viewProjection = glm::mat4(proj * glm::lookAtRH(glm::dvec3(0.0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)));
    p.viewport = {256, 256};
    p.adaptivePixels = 3.0f;
    TessellationPipelineOptions o;
    o.type = t.type;
    o.capturePrimitives = true;
    Result<GpuTessellator> tess = createGpuTessellator(*ctx, o);
    ASSERT_TRUE(tess.ok()) << tess.error().message;
    Result<TessellatedMesh> m = tessellateToMesh(*ctx, *tess, t, p, nullptr);
    ASSERT_TRUE(m.ok()) << m.error().message;
    TessellationParams one;
    one.uniformLevel = 1;
    const uint64_t perSegment = tessellationHostBytes(PatchType::BBCurve, 1, one, true);
    const size_t segments = m->indices.size() / 2;
    std::printf("[ figures  ] a curve from behind the eye: %zu segments drawn, bound %llu\n", segments,
                (unsigned long long)(tessellationHostBytes(t, p, true) / perSegment));
    EXPECT_GT(segments, 32u); // the stage's highest level, 63 or 64 segments
    EXPECT_GE(tessellationHostBytes(t, p, true), segments * perSegment);
    destroyGpuTessellator(*ctx, *tess);
}

} // namespace
} // namespace quintess::test
