// Tessellation pipelines for every patch type (gpu_tessellation.h); shaders: tess.vert,
// tess.tesc, tess_{triangle,quad,isoline}.tese, tess.frag.
#include "quintess/gpu_tessellation.h"
#include "vk_check.h"

namespace quintess {
namespace {

constexpr VkShaderStageFlags kStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT |
                                       VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr VkDeviceSize kCaptureHeader = 16;

const char* evaluationShader(PatchType type) {
    switch (type) {
    case PatchType::QuinticTriangle: return "tess_triangle.tese";
    case PatchType::BBSurface: return "tess_quad.tese";
    case PatchType::BBCurve: return "tess_isoline.tese";
    }
    return "";
}

} // namespace

Result<GpuTessellator> createGpuTessellator(VulkanContext& ctx, const TessellationPipelineOptions& o) {
    GpuTessellator t;
    t.type = o.type;
    Result<StorageLayout> layout = createStorageLayout(ctx, 3, kStages, sizeof(gpu::GpuTessParams));
    if (!layout) return layout.error();
    t.layout = *layout;
    TessellationPipelineDesc d;
    d.layout = t.layout.layout;
    d.vertexShader = "tess.vert";
    d.controlShader = "tess.tesc";
    d.evaluationShader = evaluationShader(o.type);
    d.fragmentShader = "tess.frag";
    d.fragmentModule = o.fragmentShader;
    d.polygonMode = o.polygonMode;
    d.colorFormat = o.colorFormat;
    d.depthFormat = o.depthFormat;
    d.renderPass = o.renderPass;
    d.subpass = o.subpass;
    Result<VkPipeline> pipeline = createTessellationPipeline(ctx, d);
    if (!pipeline) {
        destroyGpuTessellator(ctx, t);
        return pipeline.error();
    }
    t.pipeline = *pipeline;
    Result<GpuBuffer> dummy = createBuffer(ctx, kCaptureHeader + sizeof(gpu::GpuTessVertex),
                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal);
    if (!dummy) {
        destroyGpuTessellator(ctx, t);
        return dummy.error();
    }
    t.dummyCapture = *dummy;
    return t;
}

void destroyGpuTessellator(VulkanContext& ctx, GpuTessellator& t) {
    if (t.pipeline) vkDestroyPipeline(ctx.device, t.pipeline, nullptr);
    destroyStorageLayout(ctx, t.layout);
    destroyBuffer(ctx, t.dummyCapture);
    t = GpuTessellator{};
}

Result<StorageSet> createTessellationSet(VulkanContext& ctx, const GpuTessellator& t, const GpuPatchTable& table,
                                         VkBuffer capture) {
    if (table.type != t.type) return Error{"createTessellationSet: the patch table's type differs from the pipeline's"};
    const VkBuffer buffers[3] = {table.controlPoints.buffer, table.controlIndices.buffer,
                                 capture ? capture : t.dummyCapture.buffer};
    return createStorageSet(ctx, t.layout, buffers);
}

gpu::GpuTessParams tessellationPushConstants(const TessellationParams& p, PatchType type) {
    gpu::GpuTessParams g{};
    // glm is column-major: row i of M is (M[0][i], M[1][i], M[2][i], M[3][i]).
    const glm::mat4 rows = glm::transpose(p.viewProjection);
    g.viewProjRow0 = rows[0];
    g.viewProjRow1 = rows[1];
    g.viewProjRow2 = rows[2];
    g.viewProjRow3 = rows[3];
    g.viewport = {p.viewport.x, p.viewport.y, 0.0f, 0.0f};
    g.uniformLevel = p.uniformLevel;
    g.adaptivePixels = p.adaptivePixels;
    g.patchType = uint32_t(type);
    g.captureCapacity = p.captureCapacity;
    return g;
}

void recordTessellatedDraw(VkCommandBuffer cmd, const GpuTessellator& t, VkDescriptorSet set,
                           const GpuPatchTable& table, const TessellationParams& params) {
    const gpu::GpuTessParams push = tessellationPushConstants(params, t.type);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, t.pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, t.layout.layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, t.layout.layout, kStages, 0, sizeof(push), &push);
    vkCmdDraw(cmd, table.patchCount, 1, 0, 0); // one vertex = one patch: gl_PrimitiveID = patch index
}

Result<std::vector<gpu::GpuTessVertex>> tessellateAndCapture(VulkanContext& ctx, const GpuTessellator& t,
                                                            const GpuPatchTable& table,
                                                            const OffscreenTarget& target,
                                                            TessellationParams params) {
    if (params.captureCapacity == 0) {
        // Level 64 everywhere: a triangle has at most ~3.2k distinct vertices, a quad ~4.3k.
        const float level = params.adaptivePixels > 0 ? 64.0f : std::min(64.0f, params.uniformLevel);
        const uint32_t perPatch = uint32_t((level + 3) * (level + 3));
        params.captureCapacity = std::max(1024u, std::min(table.patchCount * perPatch, 1u << 24));
    }
    for (int attempt = 0; attempt < 2; ++attempt) {
        const VkDeviceSize bytes = kCaptureHeader + VkDeviceSize(params.captureCapacity) * sizeof(gpu::GpuTessVertex);
        Result<GpuBuffer> capture = createBuffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::HostVisible);
        if (!capture) return capture.error();
        Result<StorageSet> set = createTessellationSet(ctx, t, table, capture->buffer);
        if (!set) {
            destroyBuffer(ctx, *capture);
            return set.error();
        }
        auto cleanup = [&] {
            destroyStorageSet(ctx, *set);
            destroyBuffer(ctx, *capture);
        };
        const float clear[4] = {0, 0, 0, 1};
        Status s = submitOneShot(ctx, [&](VkCommandBuffer cmd) {
            vkCmdFillBuffer(cmd, capture->buffer, 0, kCaptureHeader, 0);
            VkMemoryBarrier b = detail::vkStruct<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
            b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
            b.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
            vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TESSELLATION_EVALUATION_SHADER_BIT,
                                 0, 1, &b, 0, nullptr, 0, nullptr);
            recordBeginRendering(cmd, target, clear);
            recordTessellatedDraw(cmd, t, set->set, table, params);
            vkCmdEndRendering(cmd);
            recordHostReadBarrier(cmd);
        });
        uint32_t count = 0;
        if (s) s = readbackBuffer(ctx, *capture, &count, sizeof(count));
        if (!s) {
            cleanup();
            return s.error();
        }
        if (count > params.captureCapacity) {
            cleanup();
            params.captureCapacity = count;
            continue;
        }
        std::vector<gpu::GpuTessVertex> vertices(count);
        s = readbackBuffer(ctx, *capture, vertices.data(), count * sizeof(gpu::GpuTessVertex), kCaptureHeader);
        cleanup();
        if (!s) return s.error();
        return vertices;
    }
    return Error{"tessellateAndCapture: the capture buffer overflowed twice"};
}

} // namespace quintess
