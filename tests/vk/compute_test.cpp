// Proof of the runtime: evaluate.comp run directly through the resource helpers evaluates
// random quintic triangles at many coordinates and matches the CPU reference evaluator.
#include <chrono>

#include "quintess_shared.h"
#include "vk_test_util.h"

namespace quintess::test {
namespace {

class ComputeRuntimeTest : public test::VulkanTest {};

TEST_F(ComputeRuntimeTest, QuinticTrianglePositionsMatchCpu) {
    const PatchTable table = test::randomQuinticTable(8, 7);
    const std::vector<PatchCoord> coords = test::randomCoords(table, 500, 11);
    const uint32_t n = uint32_t(coords.size());

    std::vector<glm::vec4> points;
    for (const glm::dvec4& p : table.controlPoints) points.push_back(glm::vec4(p));
    std::vector<gpu::GpuPatchCoord> gcoords;
    for (const PatchCoord& c : coords) gcoords.push_back({c.patch, float(c.u), float(c.v), 0});

    std::vector<GpuBuffer> buffers;
    buffers.reserve(5); // the references below stay valid
    auto make = [&](VkDeviceSize bytes, MemoryUsage m) -> GpuBuffer& {
        Result<GpuBuffer> b = createBuffer(*ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, m);
        EXPECT_TRUE(b.ok()) << (b.ok() ? "" : b.error().message);
        buffers.push_back(b.ok() ? std::move(*b) : GpuBuffer{});
        return buffers.back();
    };
    GpuBuffer& cp = make(points.size() * 16, MemoryUsage::DeviceLocal);
    GpuBuffer& idx = make(table.controlIndices.size() * 4, MemoryUsage::DeviceLocal);
    GpuBuffer& crd = make(gcoords.size() * 16, MemoryUsage::DeviceLocal);
    GpuBuffer& out = make(size_t(n) * 4 * 4, MemoryUsage::HostVisible); // position, stride 4 floats
    GpuBuffer& dummy = make(16, MemoryUsage::DeviceLocal);
    ASSERT_FALSE(HasFailure());
    ASSERT_TRUE(uploadBuffer(*ctx, cp, points.data(), points.size() * 16).ok());
    ASSERT_TRUE(uploadBuffer(*ctx, idx, table.controlIndices.data(), table.controlIndices.size() * 4).ok());
    ASSERT_TRUE(uploadBuffer(*ctx, crd, gcoords.data(), gcoords.size() * 16).ok());

    Result<StorageLayout> layout = createStorageLayout(*ctx, QUINTESS_BINDING_COUNT_COMPUTE,
                                                       VK_SHADER_STAGE_COMPUTE_BIT, sizeof(gpu::GpuEvalParams));
    ASSERT_TRUE(layout.ok()) << layout.error().message;
    std::vector<VkBuffer> bind = {cp.buffer, idx.buffer, crd.buffer, out.buffer};
    while (bind.size() < QUINTESS_BINDING_COUNT_COMPUTE) bind.push_back(dummy.buffer);
    Result<StorageSet> set = createStorageSet(*ctx, *layout, bind);
    ASSERT_TRUE(set.ok()) << set.error().message;
    const auto t0 = std::chrono::steady_clock::now();
    Result<VkPipeline> pipeline = createComputePipeline(*ctx, layout->layout, "evaluate.comp");
    ASSERT_TRUE(pipeline.ok()) << pipeline.error().message;
    const auto t1 = std::chrono::steady_clock::now();

    gpu::GpuEvalParams params{};
    params.coordCount = n;
    params.patchType = QUINTESS_PATCH_QUINTIC_TRIANGLE;
    params.outputMask = 1u << QUINTESS_OUTPUT_POSITION;
    params.outputStride[QUINTESS_OUTPUT_POSITION] = 4;
    ASSERT_TRUE(submitOneShot(*ctx, [&](VkCommandBuffer cmd) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, *pipeline);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout->layout, 0, 1, &set->set, 0, nullptr);
        vkCmdPushConstants(cmd, layout->layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
        vkCmdDispatch(cmd, (n + QUINTESS_EVAL_WORKGROUP_SIZE - 1) / QUINTESS_EVAL_WORKGROUP_SIZE, 1, 1);
        recordHostReadBarrier(cmd);
    }).ok());
    std::vector<float> result(size_t(n) * 4);
    ASSERT_TRUE(readbackBuffer(*ctx, out, result.data(), result.size() * 4).ok());

    const double diag = boundingBox(table).diagonal();
    double maxErr = 0.0;
    for (uint32_t i = 0; i < n; ++i) {
        const glm::dvec3 cpu = evaluatePatch(table, coords[i], 0).position;
        const glm::dvec3 gpuP(result[4 * i], result[4 * i + 1], result[4 * i + 2]);
        maxErr = std::max(maxErr, glm::length(cpu - gpuP));
    }
    std::printf("[ figures  ] %u quintic points, max |GPU - CPU| = %.3g (%.3g of the bbox diagonal), "
                "pipeline creation %.3f s\n", n, maxErr, maxErr / diag,
                std::chrono::duration<double>(t1 - t0).count());
    EXPECT_LE(maxErr, 1e-5 * diag);
    EXPECT_GT(maxErr, 0.0) << "float GPU results equal to double CPU ones: suspicious";

    vkDestroyPipeline(ctx->device, *pipeline, nullptr);
    destroyStorageSet(*ctx, *set);
    destroyStorageLayout(*ctx, *layout);
    for (GpuBuffer& b : buffers) destroyBuffer(*ctx, b);
}

} // namespace
} // namespace quintess::test
