// Proof of the runtime: a minimal tessellation pipeline. One quintic triangle patch, drawn
// into an offscreen target; the TES records what it evaluated (tess coord, position, normal)
// into a storage buffer, and every record is compared with the CPU evaluator.
#include <set>

#include "quintess_shared.h"
#include "vk_test_util.h"

namespace quintess::test {
namespace {

class TessRuntimeTest : public test::VulkanTest {};

TEST_F(TessRuntimeTest, OneQuinticPatchCapturedVerticesMatchCpu) {
    const PatchTable table = test::randomQuinticTable(1, 3);
    std::vector<glm::vec4> points;
    for (const glm::dvec4& p : table.controlPoints) points.push_back(glm::vec4(p));
    const uint32_t capacity = 4096;
    const VkDeviceSize captureBytes = 16 + VkDeviceSize(capacity) * sizeof(gpu::GpuTessVertex);

    Result<GpuBuffer> cp = createBuffer(*ctx, points.size() * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal);
    Result<GpuBuffer> idx = createBuffer(*ctx, 21 * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal);
    Result<GpuBuffer> cap = createBuffer(*ctx, captureBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::HostVisible);
    ASSERT_TRUE(cp.ok() && idx.ok() && cap.ok());
    ASSERT_TRUE(uploadBuffer(*ctx, *cp, points.data(), points.size() * 16).ok());
    ASSERT_TRUE(uploadBuffer(*ctx, *idx, table.controlIndices.data(), 21 * 4).ok());
    const uint32_t zero[4] = {0, 0, 0, 0};
    ASSERT_TRUE(uploadBuffer(*ctx, *cap, zero, sizeof(zero)).ok());

    const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT |
                                      VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    // The tessellation stages' set 0: control points, indices, capture, primitives, instances
    // (the last two unused here: no geometry stage, no QUINTESS_TESS_FLAG_INSTANCES).
    Result<StorageLayout> layout = createStorageLayout(*ctx, QUINTESS_BINDING_INSTANCES + 1, stages, sizeof(gpu::GpuTessParams));
    ASSERT_TRUE(layout.ok()) << layout.error().message;
    const VkBuffer bind[QUINTESS_BINDING_INSTANCES + 1] = {cp->buffer, idx->buffer, cap->buffer, cap->buffer, cap->buffer};
    Result<StorageSet> set = createStorageSet(*ctx, *layout, bind);
    ASSERT_TRUE(set.ok()) << set.error().message;
    TessellationPipelineDesc desc;
    desc.layout = layout->layout;
    desc.vertexShader = "tess.vert";
    desc.controlShader = "tess.tesc";
    desc.evaluationShader = "tess_triangle.tese";
    desc.fragmentShader = "tess.frag";
    Result<VkPipeline> pipeline = createTessellationPipeline(*ctx, desc);
    ASSERT_TRUE(pipeline.ok()) << pipeline.error().message;
    Result<OffscreenTarget> target = createOffscreenTarget(*ctx, 64, 64);
    ASSERT_TRUE(target.ok()) << target.error().message;

    gpu::GpuTessParams params{};
    params.viewProjRow0 = {0.5f, 0, 0, 0};
    params.viewProjRow1 = {0, 0.5f, 0, 0};
    params.viewProjRow2 = {0, 0, 0.25f, 0.5f};
    params.viewProjRow3 = {0, 0, 0, 1};
    params.viewport = {64, 64, 0, 0};
    params.uniformLevel = 5.0f; // odd: fractional_odd_spacing gives 5 equal segments
    params.patchType = QUINTESS_PATCH_QUINTIC_TRIANGLE;
    params.captureCapacity = capacity;
    const float clear[4] = {0, 0, 0, 1};
    ASSERT_TRUE(submitOneShot(*ctx, [&](VkCommandBuffer cmd) {
        recordBeginRendering(cmd, *target, clear);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, *pipeline);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout->layout, 0, 1, &set->set, 0, nullptr);
        vkCmdPushConstants(cmd, layout->layout, stages, 0, sizeof(params), &params);
        vkCmdDraw(cmd, 1, 1, 0, 0);
        vkCmdEndRendering(cmd);
        recordHostReadBarrier(cmd);
    }).ok());

    uint32_t count = 0;
    ASSERT_TRUE(readbackBuffer(*ctx, *cap, &count, 4).ok());
    ASSERT_LE(count, capacity);
    std::vector<gpu::GpuTessVertex> records(count);
    ASSERT_TRUE(readbackBuffer(*ctx, *cap, records.data(), count * sizeof(gpu::GpuTessVertex), 16).ok());
    // Level 5 (inner and outer) on a triangle: concentric rings of 15, 9 and 3 vertices (the
    // tessellator's rings, not a barycentric grid) = 27 distinct tessellation coordinates.
    std::set<std::pair<float, float>> distinct;
    const double diag = boundingBox(table).diagonal();
    double maxPos = 0, maxAngle = 0;
    for (const gpu::GpuTessVertex& r : records) {
        EXPECT_EQ(r.patchIndex, 0u);
        test::expectParametersAtTessCoord(r);
        distinct.insert({r.u, r.v});
        const PatchSample s = evaluatePatch(table, {0, double(r.u), double(r.v)}, 1);
        maxPos = std::max(maxPos, glm::length(s.position - glm::dvec3(glm::vec3(r.position))));
        maxAngle = std::max(maxAngle, test::angleBetween(s.normal, glm::normalize(glm::dvec3(glm::vec3(r.normal)))));
    }
    EXPECT_EQ(distinct.size(), 27u);
    std::printf("[ figures  ] %u TES records, %zu distinct coords, max position error %.3g of the "
                "bbox diagonal, max normal angle %.3g rad\n", count, distinct.size(), maxPos / diag, maxAngle);
    EXPECT_LE(maxPos, 1e-5 * diag);
    EXPECT_LE(maxAngle, 1e-4);

    Result<std::vector<uint8_t>> pixels = readbackColor(*ctx, *target);
    ASSERT_TRUE(pixels.ok()) << pixels.error().message;
    size_t covered = 0;
    for (size_t i = 0; i < pixels->size(); i += 4)
        if ((*pixels)[i] || (*pixels)[i + 1] || (*pixels)[i + 2]) ++covered;
    EXPECT_GT(covered, 50u) << "the patch was not rasterized";

    destroyOffscreenTarget(*ctx, *target);
    vkDestroyPipeline(ctx->device, *pipeline, nullptr);
    destroyStorageSet(*ctx, *set);
    destroyStorageLayout(*ctx, *layout);
    destroyBuffer(*ctx, *cp);
    destroyBuffer(*ctx, *idx);
    destroyBuffer(*ctx, *cap);
}

} // namespace
} // namespace quintess::test
