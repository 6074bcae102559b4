// The Vulkan compute evaluator (gpu_evaluator.h); shaders: shaders/evaluate_texel.comp (control
// points through texel views) and evaluate.comp (through the storage buffers), one pipeline of
// either specialized per patch type and output mask; quintess_compute_main.glsl is their body,
// quintess_eval.glsl (shared with the tessellation stages) their evaluation code.
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "quintess/gpu_evaluator.h"
#include "quintess_shared.h"
#include "vk_check.h"
#include "vk_internal.h"

namespace quintess {

namespace {

/// Checks coords[first, first + n) against the table and converts them to GpuPatchCoord.
Status toGpuCoords(const GpuPatchTable& table, const PatchCoord* coords, size_t first, size_t n,
                   std::vector<gpu::GpuPatchCoord>& out) {
    out.resize(std::max<size_t>(1, n), gpu::GpuPatchCoord{0, 0.0f, 0.0f, 0});
    for (size_t i = 0; i < n; ++i) {
        const PatchCoord& c = coords[first + i];
        if (c.patch >= table.patchCount)
            return Error{"coordinate " + std::to_string(first + i) + ": patch " + std::to_string(c.patch) +
                         " out of range (" + std::to_string(table.patchCount) + " patches)"};
        out[i] = {c.patch, float(c.u), float(c.v), 0};
    }
    return {};
}

Error uploadError(const std::string& what, const Error& e) { return Error{"uploading " + what + ": " + e.message}; }

// Formats of the texel views of GpuPatchTable (quintess_shared.h, evaluate_texel.comp).
constexpr VkFormat kPointTexelFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kIndexTexelFormat = VK_FORMAT_R32G32B32A32_UINT;

bool hasUniformTexelFormat(const VulkanContext& ctx, VkFormat format) {
    VkFormatProperties p{};
    vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice, format, &p);
    return (p.bufferFeatures & VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT) != 0;
}

Result<VkBufferView> createTexelView(VulkanContext& ctx, VkBuffer buffer, VkFormat format) {
    VkBufferViewCreateInfo info = detail::vkStruct<VkBufferViewCreateInfo>(VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO);
    info.buffer = buffer;
    info.format = format;
    info.offset = 0;
    info.range = VK_WHOLE_SIZE;
    VkBufferView view = VK_NULL_HANDLE;
    QT_VK_CHECK(vkCreateBufferView(ctx.device, &info, nullptr, &view));
    return view;
}

// Descriptor types of evaluate_texel.comp's set 0.
VkDescriptorType texelBindingType(uint32_t binding) {
    return binding == QT_BINDING_CONTROL_POINTS || binding == QT_BINDING_CONTROL_INDICES
               ? VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER
               : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
}

Result<StorageLayout> createTexelLayout(VulkanContext& ctx) {
    VkDescriptorSetLayoutBinding bindings[QT_BINDING_COUNT_COMPUTE];
    for (uint32_t i = 0; i < QT_BINDING_COUNT_COMPUTE; ++i)
        bindings[i] = {i, texelBindingType(i), 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    StorageLayout l;
    VkDescriptorSetLayoutCreateInfo setInfo = detail::vkStruct<VkDescriptorSetLayoutCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO);
    setInfo.bindingCount = QT_BINDING_COUNT_COMPUTE;
    setInfo.pBindings = bindings;
    QT_VK_CHECK(vkCreateDescriptorSetLayout(ctx.device, &setInfo, nullptr, &l.setLayout));
    const VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(gpu::GpuEvalParams)};
    VkPipelineLayoutCreateInfo info = detail::vkStruct<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
    info.setLayoutCount = 1;
    info.pSetLayouts = &l.setLayout;
    info.pushConstantRangeCount = 1;
    info.pPushConstantRanges = &range;
    const VkResult r = vkCreatePipelineLayout(ctx.device, &info, nullptr, &l.layout);
    if (r != VK_SUCCESS) destroyStorageLayout(ctx, l);
    QT_VK_CHECK(r);
    return l;
}

// evaluate.comp or evaluate_texel.comp with QT_SPEC_PATCH_TYPE and QT_SPEC_OUTPUT_MASK set.
Result<VkPipeline> createSpecializedPipeline(VulkanContext& ctx, VkPipelineLayout layout, std::string_view shader,
                                             uint32_t patchType, uint32_t outputMask) {
    const uint32_t values[2] = {patchType, outputMask};
    const VkSpecializationMapEntry entries[2] = {{QT_SPEC_PATCH_TYPE, 0, sizeof(uint32_t)},
                                                 {QT_SPEC_OUTPUT_MASK, sizeof(uint32_t), sizeof(uint32_t)}};
    const VkSpecializationInfo spec{2, entries, sizeof(values), values};
    return createComputePipeline(ctx, layout, shader, &spec);
}

// The evaluator's pipeline for (type, outputMask, texel), created on first use.
Result<VkPipeline> specializedPipeline(VulkanContext& ctx, GpuEvaluator& e, PatchType type, uint32_t outputMask,
                                       bool texel) {
    for (const GpuEvalPipeline& p : e.specialized)
        if (p.type == type && p.outputMask == outputMask && p.texel == texel) return p.pipeline;
    Result<VkPipeline> made = createSpecializedPipeline(ctx, texel ? e.texelLayout.layout : e.layout.layout,
                                                        texel ? "evaluate_texel.comp" : "evaluate.comp",
                                                        uint32_t(type), outputMask);
    if (!made) return made.error();
    e.specialized.push_back({type, outputMask, texel, *made});
    return *made;
}

} // namespace

Result<GpuPatchTable> uploadPatchTable(VulkanContext& ctx, const PatchTable& table) {
    QT_TRY(validatePatchTable(table));
    GpuPatchTable g;
    g.type = table.type;
    g.patchCount = table.patchCount();
    // Zero-sized buffers are invalid: keep at least one element.
    const VkDeviceSize pointBytes = std::max<size_t>(1, table.controlPoints.size()) * sizeof(glm::vec4);
    // Indices padded for the texel view (quintess_shared.h), whole texels of four.
    const size_t indexCount = (table.controlIndices.size() + QT_INDEX_TEXEL_PADDING + 3) / 4 * 4;
    const VkDeviceSize indexBytes = indexCount * sizeof(uint32_t);
    // The compute evaluator reads through texel views where the device allows them.
    const uint64_t maxTexels = ctx.info.limits.maxTexelBufferElements;
    const bool texel = pointBytes / sizeof(glm::vec4) <= maxTexels && indexCount / 4 <= maxTexels &&
                       hasUniformTexelFormat(ctx, kPointTexelFormat) && hasUniformTexelFormat(ctx, kIndexTexelFormat);
    const VkBufferUsageFlags usage =
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | (texel ? VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT : 0);
    const std::string pointsWhat = "patch table control points (" + std::to_string(table.controlPoints.size()) +
                                   " points of " + std::to_string(g.patchCount) + " patches)";
    const std::string indicesWhat = "patch table control indices (" + std::to_string(table.controlIndices.size()) +
                                    " indices of " + std::to_string(g.patchCount) + " patches)";
    // Up front, before any conversion or allocation: each is bound whole as one storage buffer.
    QT_TRY(detail::checkStorageBufferRange(ctx, pointBytes, pointsWhat));
    QT_TRY(detail::checkStorageBufferRange(ctx, indexBytes, indicesWhat));
    Result<GpuBuffer> cp = createBuffer(ctx, pointBytes, usage, MemoryUsage::DeviceLocal, pointsWhat);
    if (!cp) return cp.error();
    g.controlPoints = *cp;
    Result<GpuBuffer> idx = createBuffer(ctx, indexBytes, usage, MemoryUsage::DeviceLocal, indicesWhat);
    if (!idx) {
        destroyGpuPatchTable(ctx, g);
        return idx.error();
    }
    g.controlIndices = *idx;
    std::vector<glm::vec4> points(table.controlPoints.size());
    for (size_t i = 0; i < points.size(); ++i) points[i] = glm::vec4(table.controlPoints[i]);
    Status s = uploadBuffer(ctx, g.controlPoints, points.data(), points.size() * sizeof(glm::vec4));
    if (!s) s = uploadError(pointsWhat, s.error());
    if (s) {
        std::vector<uint32_t> indices(indexCount, 0u);
        std::copy(table.controlIndices.begin(), table.controlIndices.end(), indices.begin());
        s = uploadBuffer(ctx, g.controlIndices, indices.data(), indexBytes);
        if (!s) s = uploadError(indicesWhat, s.error());
    }
    if (s && texel) {
        Result<VkBufferView> pv = createTexelView(ctx, g.controlPoints.buffer, kPointTexelFormat);
        if (pv) g.controlPointTexels = *pv;
        Result<VkBufferView> iv = pv ? createTexelView(ctx, g.controlIndices.buffer, kIndexTexelFormat) : pv;
        if (iv) g.controlIndexTexels = *iv;
        if (!iv) s = iv.error();
    }
    if (!s) {
        destroyGpuPatchTable(ctx, g);
        return s.error();
    }
    return g;
}

void destroyGpuPatchTable(VulkanContext& ctx, GpuPatchTable& t) {
    if (t.controlPointTexels) vkDestroyBufferView(ctx.device, t.controlPointTexels, nullptr);
    if (t.controlIndexTexels) vkDestroyBufferView(ctx.device, t.controlIndexTexels, nullptr);
    destroyBuffer(ctx, t.controlPoints);
    destroyBuffer(ctx, t.controlIndices);
    t = GpuPatchTable{};
}

Result<GpuBuffer> uploadPatchCoords(VulkanContext& ctx, const GpuPatchTable& table,
                                    const PatchCoord* coords, size_t count) {
    const std::string what = "patch coordinates (" + std::to_string(count) + ")";
    const VkDeviceSize bytes = VkDeviceSize(std::max<size_t>(1, count)) * sizeof(gpu::GpuPatchCoord);
    QT_TRY(detail::checkStorageBufferRange(ctx, bytes, what));
    std::vector<gpu::GpuPatchCoord> g;
    QT_TRY(toGpuCoords(table, coords, 0, count, g));
    Result<GpuBuffer> b = createBuffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal, what);
    if (!b) return b.error();
    Status s = uploadBuffer(ctx, *b, g.data(), bytes);
    if (!s) {
        destroyBuffer(ctx, *b);
        return uploadError(what, s.error());
    }
    return b;
}

Result<GpuEvaluator> createGpuEvaluator(VulkanContext& ctx, uint32_t maxBatches) {
    GpuEvaluator e;
    auto fail = [&](const Error& err) -> Result<GpuEvaluator> {
        destroyGpuEvaluator(ctx, e);
        return err;
    };
    Result<StorageLayout> layout = createStorageLayout(ctx, QT_BINDING_COUNT_COMPUTE, VK_SHADER_STAGE_COMPUTE_BIT,
                                                       sizeof(gpu::GpuEvalParams));
    if (!layout) return fail(layout.error());
    e.layout = *layout;
    Result<VkPipeline> pipeline = createComputePipeline(ctx, e.layout.layout, "evaluate.comp");
    if (!pipeline) return fail(pipeline.error());
    e.pipeline = *pipeline;
    Result<StorageLayout> texelLayout = createTexelLayout(ctx);
    if (!texelLayout) return fail(texelLayout.error());
    e.texelLayout = *texelLayout;
    // Each set is either layout's (all storage buffers) or texelLayout's (two texel buffers).
    const VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, maxBatches * QT_BINDING_COUNT_COMPUTE},
                                           {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, maxBatches * 2}};
    VkDescriptorPoolCreateInfo poolInfo = detail::vkStruct<VkDescriptorPoolCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO);
    poolInfo.maxSets = maxBatches;
    poolInfo.poolSizeCount = 2;
    poolInfo.pPoolSizes = sizes;
    const VkResult r = vkCreateDescriptorPool(ctx.device, &poolInfo, nullptr, &e.pool);
    if (r != VK_SUCCESS) return fail(detail::vkError(r, "vkCreateDescriptorPool", __FILE__, __LINE__));
    Result<GpuBuffer> dummy = createBuffer(ctx, 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal,
                                           "the evaluator's placeholder output buffer");
    if (!dummy) return fail(dummy.error());
    e.dummy = *dummy;
    return e;
}

void destroyGpuEvaluator(VulkanContext& ctx, GpuEvaluator& e) {
    if (e.pipeline) vkDestroyPipeline(ctx.device, e.pipeline, nullptr);
    for (const GpuEvalPipeline& p : e.specialized) vkDestroyPipeline(ctx.device, p.pipeline, nullptr);
    if (e.pool) vkDestroyDescriptorPool(ctx.device, e.pool, nullptr);
    destroyStorageLayout(ctx, e.layout);
    destroyStorageLayout(ctx, e.texelLayout);
    destroyBuffer(ctx, e.dummy);
    e = GpuEvaluator{};
}

Status resetGpuEvaluator(VulkanContext& ctx, GpuEvaluator& e) {
    QT_VK_CHECK(vkResetDescriptorPool(ctx.device, e.pool, 0));
    e.setsInUse = 0;
    return {};
}

Status recordEvaluatePatches(VulkanContext& ctx, GpuEvaluator& e, VkCommandBuffer cmd,
                             const GpuPatchTable& table, VkBuffer coords, uint32_t count,
                             const GpuEvalOutputs& out) {
    const GpuBufferDescriptor* descs[QT_OUTPUT_COUNT] = {};
    descs[QT_OUTPUT_POSITION] = &out.position;
    descs[QT_OUTPUT_DU] = &out.du;
    descs[QT_OUTPUT_DV] = &out.dv;
    descs[QT_OUTPUT_NORMAL] = &out.normal;
    descs[QT_OUTPUT_DUU] = &out.duu;
    descs[QT_OUTPUT_DUV] = &out.duv;
    descs[QT_OUTPUT_DVV] = &out.dvv;
    gpu::GpuEvalParams params{};
    params.coordCount = count;
    params.patchType = uint32_t(table.type);
    VkBuffer buffers[QT_BINDING_COUNT_COMPUTE] = {table.controlPoints.buffer, table.controlIndices.buffer, coords};
    for (uint32_t i = 0; i < QT_OUTPUT_COUNT; ++i) {
        const GpuBufferDescriptor& d = *descs[i];
        buffers[QT_BINDING_OUTPUT0 + i] = d.buffer ? d.buffer : e.dummy.buffer;
        if (!d.buffer) continue;
        if (d.length != 3) return Error{"recordEvaluatePatches: output length must be 3, got " + std::to_string(d.length)};
        params.outputMask |= 1u << i;
        params.outputOffset[i] = d.offset;
        params.outputStride[i] = d.stride;
    }
    if (count == 0 || params.outputMask == 0) return {};
    const uint64_t groups = (uint64_t(count) + QT_EVAL_WORKGROUP_SIZE - 1) / QT_EVAL_WORKGROUP_SIZE;
    const uint32_t maxGroups = ctx.info.limits.maxComputeWorkGroupCount[0];
    if (groups > maxGroups)
        return Error{"recordEvaluatePatches: " + std::to_string(count) + " coordinates need " + std::to_string(groups) +
                     " workgroups of " + std::to_string(QT_EVAL_WORKGROUP_SIZE) +
                     ", more than maxComputeWorkGroupCount[0] (" + std::to_string(maxGroups) + ") of device '" +
                     ctx.info.name + "'; evaluate at most " + std::to_string(uint64_t(maxGroups) * QT_EVAL_WORKGROUP_SIZE) +
                     " per call (evaluatePatchesGpu splits by itself)"};

    const bool texel = table.controlPointTexels && table.controlIndexTexels;
    Result<VkPipeline> pipeline = specializedPipeline(ctx, e, table.type, params.outputMask, texel);
    if (!pipeline) return pipeline.error();
    const StorageLayout& layout = texel ? e.texelLayout : e.layout;

    VkDescriptorSetAllocateInfo alloc = detail::vkStruct<VkDescriptorSetAllocateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO);
    alloc.descriptorPool = e.pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &layout.setLayout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    const VkResult r = vkAllocateDescriptorSets(ctx.device, &alloc, &set);
    if (r == VK_ERROR_OUT_OF_POOL_MEMORY || r == VK_ERROR_FRAGMENTED_POOL)
        return Error{"recordEvaluatePatches: all descriptor sets of the evaluator are in use (" +
                     std::to_string(e.setsInUse) + "); call resetGpuEvaluator after the work completed"};
    QT_VK_CHECK(r);
    ++e.setsInUse;
    const VkBufferView views[QT_BINDING_COUNT_COMPUTE] = {table.controlPointTexels, table.controlIndexTexels};
    VkDescriptorBufferInfo infos[QT_BINDING_COUNT_COMPUTE];
    VkWriteDescriptorSet writes[QT_BINDING_COUNT_COMPUTE];
    for (uint32_t i = 0; i < QT_BINDING_COUNT_COMPUTE; ++i) {
        infos[i] = {buffers[i], 0, VK_WHOLE_SIZE};
        writes[i] = detail::vkStruct<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
        writes[i].dstSet = set;
        writes[i].dstBinding = i;
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = texel ? texelBindingType(i) : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        if (writes[i].descriptorType == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER)
            writes[i].pTexelBufferView = &views[i];
        else
            writes[i].pBufferInfo = &infos[i];
    }
    vkUpdateDescriptorSets(ctx.device, QT_BINDING_COUNT_COMPUTE, writes, 0, nullptr);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, *pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout.layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, layout.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
    vkCmdDispatch(cmd, (count + QT_EVAL_WORKGROUP_SIZE - 1) / QT_EVAL_WORKGROUP_SIZE, 1, 1);
    return {};
}

Status evaluatePatchesGpu(VulkanContext& ctx, GpuEvaluator& e, const GpuPatchTable& table,
                          const PatchCoord* coords, size_t count, const EvalOutputs& out) {
    if (count == 0) return {};
    for (size_t i = 0; i < count; ++i)
        if (coords[i].patch >= table.patchCount)
            return Error{"coordinate " + std::to_string(i) + ": patch " + std::to_string(coords[i].patch) +
                         " out of range (" + std::to_string(table.patchCount) + " patches)"};
    // One host-visible buffer, the requested outputs side by side (3 floats each per coordinate).
    double* const cpu[QT_OUTPUT_COUNT] = {out.position, out.du, out.dv, out.normal, out.duu, out.duv, out.dvv};
    const BufferDescriptor* const cpuDesc[QT_OUTPUT_COUNT] = {&out.positionDesc, &out.duDesc, &out.dvDesc,
                                                              &out.normalDesc, &out.duuDesc, &out.duvDesc, &out.dvvDesc};
    uint32_t used = 0;
    for (double* p : cpu) used += p ? 1 : 0;
    if (used == 0) return {};
    const uint32_t stride = 3 * used;
    // Batches that fit one dispatch and one storage-buffer binding of the coordinates and of the
    // outputs; the buffers are allocated once, for the largest batch.
    const VkPhysicalDeviceLimits& limits = ctx.info.limits;
    const size_t batch = std::max<size_t>(1, std::min<uint64_t>(
        {uint64_t(count), uint64_t(limits.maxComputeWorkGroupCount[0]) * QT_EVAL_WORKGROUP_SIZE,
         limits.maxStorageBufferRange / sizeof(gpu::GpuPatchCoord), limits.maxStorageBufferRange / (stride * sizeof(float))}));
    const std::string batchNote = batch < count ? ", in batches of " + std::to_string(batch) : "";
    Result<GpuBuffer> coordBuffer =
        createBuffer(ctx, VkDeviceSize(batch) * sizeof(gpu::GpuPatchCoord), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                     MemoryUsage::DeviceLocal,
                     "evaluatePatchesGpu: patch coordinates (" + std::to_string(count) + batchNote + ")");
    if (!coordBuffer) return coordBuffer.error();
    Result<GpuBuffer> result =
        createBuffer(ctx, VkDeviceSize(batch) * stride * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                     MemoryUsage::HostVisible,
                     "evaluatePatchesGpu: outputs (" + std::to_string(used) + " per coordinate, " +
                         std::to_string(count) + " coordinates" + batchNote + ")");
    if (!result) {
        destroyBuffer(ctx, *coordBuffer);
        return result.error();
    }
    GpuEvalOutputs g;
    GpuBufferDescriptor* const gd[QT_OUTPUT_COUNT] = {&g.position, &g.du, &g.dv, &g.normal, &g.duu, &g.duv, &g.dvv};
    uint32_t offset = 0;
    for (uint32_t i = 0; i < QT_OUTPUT_COUNT; ++i)
        if (cpu[i]) {
            *gd[i] = {result->buffer, offset, 3, stride};
            offset += 3;
        }
    std::vector<gpu::GpuPatchCoord> gpuCoords;
    std::vector<float> values;
    Status s;
    for (size_t first = 0; first < count && s; first += batch) {
        const size_t n = std::min(batch, count - first);
        s = toGpuCoords(table, coords, first, n, gpuCoords);
        if (s) s = uploadBuffer(ctx, *coordBuffer, gpuCoords.data(), n * sizeof(gpu::GpuPatchCoord));
        Status recorded;
        if (s) s = submitOneShot(ctx, [&](VkCommandBuffer cmd) {
            recorded = recordEvaluatePatches(ctx, e, cmd, table, coordBuffer->buffer, uint32_t(n), g);
            recordHostReadBarrier(cmd);
        });
        if (s && !recorded) s = recorded;
        if (s) {
            values.resize(n * stride);
            s = readbackBuffer(ctx, *result, values.data(), values.size() * sizeof(float));
        }
        if (s) {
            for (size_t k = 0; k < n; ++k)
                for (uint32_t i = 0; i < QT_OUTPUT_COUNT; ++i) {
                    if (!cpu[i]) continue;
                    const float* src = &values[k * stride + gd[i]->offset];
                    double* dst = cpu[i] + cpuDesc[i]->offset + (first + k) * cpuDesc[i]->stride;
                    dst[0] = src[0];
                    dst[1] = src[1];
                    dst[2] = src[2];
                }
        }
        Status reset = resetGpuEvaluator(ctx, e);
        if (s && !reset) s = reset;
    }
    destroyBuffer(ctx, *result);
    destroyBuffer(ctx, *coordBuffer);
    return s;
}

} // namespace quintess
