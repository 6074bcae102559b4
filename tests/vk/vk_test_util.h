// Shared helpers of the Vulkan tests: a validation-enabled context that fails the test on any
// validation message, random patch data, and the GPU-vs-CPU comparison figures.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "quintess/evaluate.h"
#include "quintess/g1_quintic.h"
#include "quintess/mesh_generators.h"
#include "quintess/vk_evaluator.h"
#include "quintess/vk_resources.h"
#include "quintess/vk_context.h"
#include "quintess/vk_tessellation.h"

namespace quintess::test {

/// Validation (and synchronization validation) on. A missing device is a failure: lavapipe is
/// always present where these tests run.
inline std::unique_ptr<VulkanContext> makeValidatedContext() {
    VulkanContextOptions o;
    o.validation = true;
    o.synchronizationValidation = true;
    Result<std::unique_ptr<VulkanContext>> ctx = createVulkanContext(o);
    EXPECT_TRUE(ctx.ok()) << (ctx.ok() ? "" : ctx.error().message);
    if (!ctx) return nullptr;
    return std::move(ctx).value();
}

/// Fixture: a validated context; TearDown fails the test if the validation layer said anything.
class VulkanTest : public ::testing::Test {
protected:
    void SetUp() override {
        ctx = makeValidatedContext();
        ASSERT_NE(ctx, nullptr);
    }
    void TearDown() override {
        if (!ctx) return;
        vkDeviceWaitIdle(ctx->device);
        EXPECT_EQ(validationIssueCount(*ctx), 0u) << validationReport(*ctx);
    }
    std::unique_ptr<VulkanContext> ctx;
};

/// Fixture: VulkanTest plus a compute evaluator, created in SetUp and destroyed in TearDown.
class EvaluatorTest : public VulkanTest {
protected:
    void SetUp() override {
        VulkanTest::SetUp();
        ASSERT_NE(ctx, nullptr);
        Result<GpuEvaluator> e = createGpuEvaluator(*ctx);
        ASSERT_TRUE(e.ok()) << e.error().message;
        evaluator = std::move(*e);
        haveEvaluator = true;
    }
    void TearDown() override {
        if (ctx && haveEvaluator) destroyGpuEvaluator(*ctx, evaluator);
        haveEvaluator = false;
        VulkanTest::TearDown();
    }
    GpuEvaluator evaluator;
    bool haveEvaluator = false;
};

/// `patches` random triangle patches of `type` (quintic or Gregory): every control point in
/// [-1,1]^3, w = 1, no sharing (a random net has no degenerate corners with probability 1; a
/// Gregory patch's twist copies differ as much as any two points).
inline PatchTable randomTrianglePatchTable(PatchType type, uint32_t patches, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    PatchTable t;
    t.type = type;
    for (uint32_t p = 0; p < patches * pointsPerPatch(type); ++p) {
        t.controlPoints.push_back({d(rng), d(rng), d(rng), 1.0});
        t.controlIndices.push_back(p);
    }
    return t;
}

inline PatchTable randomQuinticTable(uint32_t patches, uint32_t seed) {
    return randomTrianglePatchTable(PatchType::QuinticTriangle, patches, seed);
}

inline PatchTable randomGregoryTable(uint32_t patches, uint32_t seed) {
    return randomTrianglePatchTable(PatchType::GregoryTriangle, patches, seed);
}

/// A random rows x cols BB control grid with weights in [0.5, 2] (homogeneous (w x, w, y, w z, w)),
/// cut into the (rows-3) x (cols-3) patches that share points the way a BB spline surface does.
inline PatchTable randomBBSurfaceTable(uint32_t rows, uint32_t cols, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3), weight(0.5, 2.0);
    PatchTable t;
    t.type = PatchType::BBSurface;
    for (uint32_t r = 0; r < rows; ++r)
        for (uint32_t c = 0; c < cols; ++c) {
            const double w = weight(rng);
            const glm::dvec3 p(c + jitter(rng), r + jitter(rng), 2.0 * jitter(rng));
            t.controlPoints.push_back({w * p, w});
        }
    for (uint32_t r = 0; r + 3 < rows; ++r)
        for (uint32_t c = 0; c + 3 < cols; ++c)
            for (uint32_t i = 0; i < 4; ++i)
                for (uint32_t j = 0; j < 4; ++j) t.controlIndices.push_back((r + i) * cols + c + j);
    return t;
}

/// A random BB curve through `points` homogeneous points, cut into points-3 segments.
inline PatchTable randomBBCurveTable(uint32_t points, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(-0.4, 0.4), weight(0.5, 2.0);
    PatchTable t;
    t.type = PatchType::BBCurve;
    for (uint32_t i = 0; i < points; ++i) {
        const double w = weight(rng);
        const glm::dvec3 p(i + jitter(rng), jitter(rng), jitter(rng));
        t.controlPoints.push_back({w * p, w});
    }
    for (uint32_t s = 0; s + 3 < points; ++s)
        for (uint32_t i = 0; i < 4; ++i) t.controlIndices.push_back(s + i);
    return t;
}

/// A closed (periodic in u and v) rational BB torus: R x C control points, R*C patches, every
/// edge and corner shared (4 patches around each corner); points divided by `shrink`.
inline PatchTable closedBBTorus(uint32_t R, uint32_t C, double shrink = 1.0) {
    PatchTable t;
    t.type = PatchType::BBSurface;
    for (uint32_t r = 0; r < R; ++r)
        for (uint32_t c = 0; c < C; ++c) {
            const double a = 2 * M_PI * r / R, b = 2 * M_PI * c / C;
            const glm::dvec3 p((2 + std::cos(a)) * std::cos(b), (2 + std::cos(a)) * std::sin(b), std::sin(a));
            const double w = 1.0 + 0.3 * ((r + c) % 2);
            t.controlPoints.push_back({w * p / shrink, w});
        }
    for (uint32_t r = 0; r < R; ++r)
        for (uint32_t c = 0; c < C; ++c)
            for (uint32_t i = 0; i < 4; ++i)
                for (uint32_t j = 0; j < 4; ++j) t.controlIndices.push_back(((r + i) % R) * C + (c + j) % C);
    return t;
}

/// The G1 patches of the icosahedron: the global construction's quintics or the local one's
/// Gregory triangles (test_vk links the builder).
inline Result<PatchTable> icosahedronPatches(G1Construction construction) {
    G1Options o;
    o.construction = construction;
    return buildG1Patches(makeIcosahedron(), o);
}

/// World [-1,1]^2-ish -> clip: x, y scaled by `s` and moved by `shift`, z mapped into [0, 1].
inline glm::mat4 orthoScale(float s, glm::vec2 shift = glm::vec2(0.0f)) {
    glm::mat4 m(1.0f);
    m[0][0] = s;
    m[1][1] = s;
    m[2][2] = 0.05f;
    m[3] = glm::vec4(shift, 0.5f, 1.0f);
    return m;
}

/// Interior vertices are evaluated at the tessellator's coordinate; edge and corner vertices at
/// step i / n exactly (quintess_edges.glsl), within 2^-14 of it (lavapipe's tessellator is fixed
/// point). Triangle domain.
inline void expectParametersAtTessCoord(const gpu::GpuTessVertex& r) {
    const glm::vec3 c(r.tessCoord);
    if (c.x <= 0.0f || c.y <= 0.0f || c.z <= 0.0f || c.x + c.y >= 1.0f) {
        EXPECT_NEAR(r.u, c.x, 1.0 / 16384);
        EXPECT_NEAR(r.v, c.y, 1.0 / 16384);
    } else {
        EXPECT_EQ(r.u, c.x);
        EXPECT_EQ(r.v, c.y);
    }
}

/// What capturing a patch table's tessellated vertices needs: a tessellator of its type (no
/// fragment output worth reading: wireframe for surfaces) and the table on the GPU.
struct TessCapture {
    GpuTessellator tessellator;
    GpuPatchTable table;
    /// tessellateAndCapture of the table into `target` with `params` (and a displacement buffer).
    Result<std::vector<gpu::GpuTessVertex>> capture(VulkanContext& ctx, const OffscreenTarget& target,
                                                    const TessellationParams& params,
                                                    VkBuffer displacement = VK_NULL_HANDLE) const {
        return tessellateAndCapture(ctx, tessellator, table, target, params, displacement);
    }
};

inline Result<TessCapture> prepareCapture(VulkanContext& ctx, const PatchTable& table) {
    TessellationPipelineOptions o;
    o.type = table.type;
    o.polygonMode = table.type == PatchType::BBCurve ? VK_POLYGON_MODE_FILL : VK_POLYGON_MODE_LINE;
    Result<GpuTessellator> tess = createGpuTessellator(ctx, o);
    if (!tess) return tess.error();
    Result<GpuPatchTable> g = uploadPatchTable(ctx, table);
    if (!g) return g.error();
    TessCapture c;
    c.tessellator = std::move(*tess);
    c.table = std::move(*g);
    return c;
}

/// Random coordinates in each patch's domain, plus its corners.
inline std::vector<PatchCoord> randomCoords(const PatchTable& t, uint32_t perPatch, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(0.0, 1.0);
    std::vector<PatchCoord> coords;
    for (uint32_t p = 0; p < t.patchCount(); ++p) {
        coords.push_back({p, 0.0, 0.0});
        coords.push_back({p, 1.0, 0.0});
        coords.push_back({p, 0.0, t.type == PatchType::BBCurve ? 0.0 : 1.0});
        for (uint32_t i = 0; i < perPatch; ++i) {
            double u = d(rng), v = t.type == PatchType::BBCurve ? 0.0 : d(rng);
            if (isTrianglePatch(t.type) && u + v > 1.0) {
                u = 1.0 - u;
                v = 1.0 - v;
            }
            coords.push_back({p, u, v});
        }
    }
    return coords;
}

/// Every output of the evaluators interleaved in one buffer, kOutputStride doubles per point:
/// position, du, dv, normal, duu, duv, dvv at these offsets.
constexpr int kOutputStride = 21;
enum OutputSlot { kPos = 0, kDu = 3, kDv = 6, kNormal = 9, kDuu = 12, kDuv = 15, kDvv = 18 };

inline EvalOutputs wireAllOutputs(std::vector<double>& buf) {
    EvalOutputs e;
    double* b = buf.data();
    e.position = b; e.positionDesc = {kPos, 3, kOutputStride};
    e.du = b;       e.duDesc = {kDu, 3, kOutputStride};
    e.dv = b;       e.dvDesc = {kDv, 3, kOutputStride};
    e.normal = b;   e.normalDesc = {kNormal, 3, kOutputStride};
    e.duu = b;      e.duuDesc = {kDuu, 3, kOutputStride};
    e.duv = b;      e.duvDesc = {kDuv, 3, kOutputStride};
    e.dvv = b;      e.dvvDesc = {kDvv, 3, kOutputStride};
    return e;
}

/// Output `slot` of point i in a wireAllOutputs buffer.
inline glm::dvec3 outputAt(const std::vector<double>& buf, size_t i, int slot) {
    const double* p = &buf[i * kOutputStride + size_t(slot)];
    return {p[0], p[1], p[2]};
}

/// Angle between two unit vectors (robust near 0).
inline double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

/// The largest GPU-vs-CPU differences over a batch of points evaluated into wireAllOutputs
/// buffers: positions relative to the bounding-box diagonal, derivatives relative to the largest
/// CPU derivative of the same order on the same patch (one small patch cannot hide behind a large
/// one, as it would behind the batch's largest), second derivatives floored by the patch's
/// largest first derivative (a flat patch has none to compare with), normals as angles.
struct PerPatchDifferences {
    double position = 0, first = 0, second = 0, normalAngle = 0;
    size_t points = 0, nonFinite = 0;
    void merge(const PerPatchDifferences& o) {
        position = std::max(position, o.position);
        first = std::max(first, o.first);
        second = std::max(second, o.second);
        normalAngle = std::max(normalAngle, o.normalAngle);
        points += o.points;
        nonFinite += o.nonFinite;
    }
};

inline PerPatchDifferences perPatchDifferences(const PatchTable& table, const std::vector<PatchCoord>& coords,
                                               const std::vector<double>& gpu, const std::vector<double>& cpu) {
    PerPatchDifferences f;
    const size_t n = coords.size();
    std::vector<double> first(table.patchCount(), 0.0), second(table.patchCount(), 0.0);
    for (size_t i = 0; i < n; ++i) {
        double& d1 = first[coords[i].patch];
        double& d2 = second[coords[i].patch];
        for (int at : {kDu, kDv}) d1 = std::max(d1, glm::length(outputAt(cpu, i, at)));
        for (int at : {kDuu, kDuv, kDvv}) d2 = std::max(d2, glm::length(outputAt(cpu, i, at)));
    }
    const double diag = boundingBox(table).diagonal();
    const bool curve = table.type == PatchType::BBCurve;
    for (size_t i = 0; i < n; ++i) {
        for (int k = 0; k < kOutputStride; ++k) f.nonFinite += !std::isfinite(gpu[i * kOutputStride + size_t(k)]);
        const uint32_t p = coords[i].patch;
        EXPECT_GT(first[p], 0.0) << "patch " << p << " has no first derivative to compare with";
        const double d1 = first[p], d2 = std::max(second[p], first[p]);
        auto error = [&](int at) { return glm::length(outputAt(gpu, i, at) - outputAt(cpu, i, at)); };
        f.position = std::max(f.position, error(kPos) / diag);
        f.first = std::max({f.first, error(kDu) / d1, error(kDv) / d1});
        f.second = std::max({f.second, error(kDuu) / d2, error(kDuv) / d2, error(kDvv) / d2});
        if (!curve)
            f.normalAngle = std::max(f.normalAngle, angleBetween(outputAt(gpu, i, kNormal), outputAt(cpu, i, kNormal)));
    }
    f.points = n;
    return f;
}

} // namespace quintess::test
