// The Vulkan compute evaluator (vk_evaluator.h); shaders: shaders/evaluate_texel.comp (control
// points through texel views) and evaluate.comp (through the storage buffers), one pipeline of
// either specialized per patch type and output mask; quintess_compute_main.glsl is their body,
// quintess_eval.glsl (shared with the tessellation stages) their evaluation code.
#include <algorithm>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "quintess/vk_evaluator.h"
#include "quintess/vk_commands.h"
#include "quintess_shared.h"
#include "vk_internal.h"

namespace quintess {

struct GpuEvalPipeline {
    PatchType type = PatchType::QuinticTriangle;
    uint32_t outputMask = 0; ///< bit i = output i of quintess_shared.h (QUINTESS_SPEC_OUTPUT_MASK)
    bool texel = false;      ///< evaluate_texel.comp (texelLayout) rather than evaluate.comp
    VkPipeline pipeline = VK_NULL_HANDLE;
};

struct GpuEvaluatorPipelines {
    std::vector<GpuEvalPipeline> specialized;
    VkPipeline attribute = VK_NULL_HANDLE; ///< evaluate_attributes.comp
};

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

// Descriptor types of evaluate_texel.comp's set 0.
VkDescriptorType texelBindingType(uint32_t binding) {
    return binding == QUINTESS_BINDING_CONTROL_POINTS || binding == QUINTESS_BINDING_CONTROL_INDICES
               ? VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER
               : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
}

Result<StorageLayout> createTexelLayout(VulkanContext& ctx) {
    VkDescriptorSetLayoutBinding bindings[QUINTESS_BINDING_COUNT_COMPUTE];
    for (uint32_t i = 0; i < QUINTESS_BINDING_COUNT_COMPUTE; ++i)
        bindings[i] = {i, texelBindingType(i), 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    StorageLayout l;
    VkDescriptorSetLayoutCreateInfo setInfo = vkStruct<VkDescriptorSetLayoutCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO);
    setInfo.bindingCount = QUINTESS_BINDING_COUNT_COMPUTE;
    setInfo.pBindings = bindings;
    QUINTESS_VK_CHECK(vkCreateDescriptorSetLayout(ctx.device, &setInfo, nullptr, &l.setLayout));
    const VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(gpu::GpuEvalParams)};
    VkPipelineLayoutCreateInfo info = vkStruct<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
    info.setLayoutCount = 1;
    info.pSetLayouts = &l.setLayout;
    info.pushConstantRangeCount = 1;
    info.pPushConstantRanges = &range;
    const VkResult r = vkCreatePipelineLayout(ctx.device, &info, nullptr, &l.layout);
    if (r != VK_SUCCESS) destroyStorageLayout(ctx, l);
    QUINTESS_VK_CHECK(r);
    return l;
}

// evaluate.comp or evaluate_texel.comp with QUINTESS_SPEC_PATCH_TYPE and QUINTESS_SPEC_OUTPUT_MASK set.
Result<VkPipeline> createSpecializedPipeline(VulkanContext& ctx, VkPipelineLayout layout, std::string_view shader,
                                             uint32_t patchType, uint32_t outputMask) {
    const uint32_t values[2] = {patchType, outputMask};
    const VkSpecializationMapEntry entries[2] = {{QUINTESS_SPEC_PATCH_TYPE, 0, sizeof(uint32_t)},
                                                 {QUINTESS_SPEC_OUTPUT_MASK, sizeof(uint32_t), sizeof(uint32_t)}};
    const VkSpecializationInfo spec{2, entries, sizeof(values), values};
    return createComputePipeline(ctx, layout, shader, &spec);
}

// The evaluator's pipeline for (type, outputMask, texel), created on first use.
Result<VkPipeline> specializedPipeline(VulkanContext& ctx, GpuEvaluator& e, PatchType type, uint32_t outputMask,
                                       bool texel) {
    for (const GpuEvalPipeline& p : e.pipelines->specialized)
        if (p.type == type && p.outputMask == outputMask && p.texel == texel) return p.pipeline;
    Result<VkPipeline> made = createSpecializedPipeline(ctx, texel ? e.texelLayout.layout : e.layout.layout,
                                                        texel ? "evaluate_texel.comp" : "evaluate.comp",
                                                        uint32_t(type), outputMask);
    if (!made) return made.error();
    e.pipelines->specialized.push_back({type, outputMask, texel, *made});
    return *made;
}

// Checks the attribute outputs against the table (index, length, how many).
Status checkAttributeOutputs(const GpuPatchTable& table, const GpuEvalOutputs& out) {
    if (out.attributeCount > kMaxGpuAttributeOutputs)
        return Error{"recordEvaluatePatches: " + std::to_string(out.attributeCount) + " attribute outputs, at most " +
                     std::to_string(kMaxGpuAttributeOutputs) + " per call"};
    for (uint32_t i = 0; i < out.attributeCount; ++i) {
        const GpuAttributeOutput& a = out.attributes[i];
        if (!a.desc.buffer) continue;
        if (a.attribute >= table.attributes.size())
            return Error{"recordEvaluatePatches: attribute output " + std::to_string(i) + ": attribute " +
                         std::to_string(a.attribute) + " out of range (the table has " +
                         std::to_string(table.attributes.size()) + ")"};
        if (a.desc.length != table.attributes[a.attribute].components)
            return Error{"recordEvaluatePatches: attribute output " + std::to_string(i) + ": length " +
                         std::to_string(a.desc.length) + ", expected the attribute's " +
                         std::to_string(table.attributes[a.attribute].components) + " components"};
    }
    return {};
}

// One dispatch of evaluate_attributes.comp per attribute output (checkAttributeOutputs passed).
Status recordAttributeOutputs(VulkanContext& ctx, GpuEvaluator& e, VkCommandBuffer cmd, const GpuPatchTable& table,
                              VkBuffer coords, uint32_t count, const GpuEvalOutputs& out) {
    for (uint32_t i = 0; i < out.attributeCount; ++i) {
        const GpuAttributeOutput& a = out.attributes[i];
        if (!a.desc.buffer) continue;
        if (!e.pipelines->attribute) {
            Result<VkPipeline> made = createComputePipeline(ctx, e.attributeLayout.layout, "evaluate_attributes.comp");
            if (!made) return made.error();
            e.pipelines->attribute = *made;
        }
        VkDescriptorSetAllocateInfo alloc = vkStruct<VkDescriptorSetAllocateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO);
        alloc.descriptorPool = e.attributePool;
        alloc.descriptorSetCount = 1;
        alloc.pSetLayouts = &e.attributeLayout.setLayout;
        VkDescriptorSet set = VK_NULL_HANDLE;
        const VkResult r = vkAllocateDescriptorSets(ctx.device, &alloc, &set);
        if (r == VK_ERROR_OUT_OF_POOL_MEMORY || r == VK_ERROR_FRAGMENTED_POOL)
            return Error{"recordEvaluatePatches: all attribute descriptor sets of the evaluator are in use; call "
                         "resetGpuEvaluator after the work completed"};
        QUINTESS_VK_CHECK(r);
        const VkBuffer buffers[QUINTESS_ATTRIBUTE_BINDING_COUNT] = {table.controlPoints.buffer, table.controlIndices.buffer,
                                                              coords, table.attributeValues.buffer, a.desc.buffer};
        vk::writeStorageBuffers(ctx.device, set, buffers, QUINTESS_ATTRIBUTE_BINDING_COUNT);
        const GpuPatchTable::Attribute& layout = table.attributes[a.attribute];
        const gpu::GpuAttributeParams params{count, uint32_t(table.type), layout.components, layout.offset,
                                             a.desc.offset, a.desc.stride, 0, 0};
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, e.pipelines->attribute);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, e.attributeLayout.layout, 0, 1, &set, 0, nullptr);
        vkCmdPushConstants(cmd, e.attributeLayout.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
        vkCmdDispatch(cmd, (count + QUINTESS_EVAL_WORKGROUP_SIZE - 1) / QUINTESS_EVAL_WORKGROUP_SIZE, 1, 1);
    }
    return {};
}

} // namespace

Result<GpuBuffer> uploadPatchCoords(VulkanContext& ctx, const GpuPatchTable& table,
                                    const PatchCoord* coords, size_t count) {
    std::vector<gpu::GpuPatchCoord> g;
    QUINTESS_TRY(toGpuCoords(table, coords, 0, count, g));
    return createStorageBuffer(ctx, g.data(), g.size() * sizeof(gpu::GpuPatchCoord),
                               "patch coordinates (" + std::to_string(count) + ")");
}

Result<GpuEvaluator> createGpuEvaluator(VulkanContext& ctx, uint32_t maxBatches) {
    GpuEvaluator e;
    e.context = &ctx;
    auto fail = [&](const Error& err) -> Result<GpuEvaluator> {
        destroyGpuEvaluator(ctx, e);
        return err;
    };
    Result<StorageLayout> layout = createStorageLayout(ctx, QUINTESS_BINDING_COUNT_COMPUTE, VK_SHADER_STAGE_COMPUTE_BIT,
                                                       sizeof(gpu::GpuEvalParams));
    if (!layout) return fail(layout.error());
    e.layout = std::move(*layout);
    e.pipelines = std::make_shared<GpuEvaluatorPipelines>();
    Result<StorageLayout> texelLayout = createTexelLayout(ctx);
    if (!texelLayout) return fail(texelLayout.error());
    e.texelLayout = std::move(*texelLayout);
    // Each set is either layout's (all storage buffers) or texelLayout's (two texel buffers).
    const VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, maxBatches * QUINTESS_BINDING_COUNT_COMPUTE},
                                           {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, maxBatches * 2}};
    VkDescriptorPoolCreateInfo poolInfo = vkStruct<VkDescriptorPoolCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO);
    poolInfo.maxSets = maxBatches;
    poolInfo.poolSizeCount = 2;
    poolInfo.pPoolSizes = sizes;
    const VkResult r = vkCreateDescriptorPool(ctx.device, &poolInfo, nullptr, &e.pool);
    if (r != VK_SUCCESS) return fail(vkError(r, "vkCreateDescriptorPool", __FILE__, __LINE__));
    Result<GpuBuffer> dummy = createBuffer(ctx, 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal,
                                           "the evaluator's placeholder output buffer");
    if (!dummy) return fail(dummy.error());
    e.dummy = std::move(*dummy);
    Result<StorageLayout> attributeLayout = createStorageLayout(ctx, QUINTESS_ATTRIBUTE_BINDING_COUNT, VK_SHADER_STAGE_COMPUTE_BIT,
                                                                sizeof(gpu::GpuAttributeParams));
    if (!attributeLayout) return fail(attributeLayout.error());
    e.attributeLayout = std::move(*attributeLayout);
    const VkDescriptorPoolSize attributeSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                             maxBatches * kMaxGpuAttributeOutputs * QUINTESS_ATTRIBUTE_BINDING_COUNT};
    poolInfo.maxSets = maxBatches * kMaxGpuAttributeOutputs;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &attributeSize;
    const VkResult ra = vkCreateDescriptorPool(ctx.device, &poolInfo, nullptr, &e.attributePool);
    if (ra != VK_SUCCESS) return fail(vkError(ra, "vkCreateDescriptorPool", __FILE__, __LINE__));
    return e;
}

void destroyGpuEvaluator(VulkanContext& ctx, GpuEvaluator& e) {
    if (e.pipelines) {
        for (const GpuEvalPipeline& p : e.pipelines->specialized) vkDestroyPipeline(ctx.device, p.pipeline, nullptr);
        if (e.pipelines->attribute) vkDestroyPipeline(ctx.device, e.pipelines->attribute, nullptr);
        *e.pipelines = {};
    }
    if (e.pool) vkDestroyDescriptorPool(ctx.device, e.pool, nullptr);
    if (e.attributePool) vkDestroyDescriptorPool(ctx.device, e.attributePool, nullptr);
    destroyStorageLayout(ctx, e.attributeLayout);
    destroyStorageLayout(ctx, e.layout);
    destroyStorageLayout(ctx, e.texelLayout);
    destroyBuffer(ctx, e.dummy);
    e.context = nullptr; // the emptied state below then releases nothing
    e = GpuEvaluator{};
}

void GpuEvaluator::swap(GpuEvaluator& o) noexcept {
    layout.swap(o.layout);
    texelLayout.swap(o.texelLayout);
    pipelines.swap(o.pipelines);
    std::swap(pool, o.pool);
    std::swap(setsInUse, o.setsInUse);
    dummy.swap(o.dummy);
    attributeLayout.swap(o.attributeLayout);
    std::swap(attributePool, o.attributePool);
    std::swap(context, o.context);
}

GpuEvaluator& GpuEvaluator::operator=(GpuEvaluator&& o) noexcept {
    GpuEvaluator old(std::move(o));
    swap(old); // old releases what this held
    return *this;
}

GpuEvaluator::~GpuEvaluator() {
    if (context) destroyGpuEvaluator(*context, *this);
}

size_t gpuEvaluatorPipelineCount(const GpuEvaluator& e, PatchType type, bool texel) {
    if (!e.pipelines) return 0;
    return size_t(std::count_if(e.pipelines->specialized.begin(), e.pipelines->specialized.end(),
                                [&](const GpuEvalPipeline& p) { return p.type == type && p.texel == texel; }));
}

Status resetGpuEvaluator(VulkanContext& ctx, GpuEvaluator& e) {
    QUINTESS_VK_CHECK(vkResetDescriptorPool(ctx.device, e.pool, 0));
    QUINTESS_VK_CHECK(vkResetDescriptorPool(ctx.device, e.attributePool, 0));
    e.setsInUse = 0;
    return {};
}

Status recordEvaluatePatches(VulkanContext& ctx, GpuEvaluator& e, VkCommandBuffer cmd,
                             const GpuPatchTable& table, VkBuffer coords, uint32_t count,
                             const GpuEvalOutputs& out) {
    if (!e.pipelines) return Error{"recordEvaluatePatches: the evaluator was not made by createGpuEvaluator (or was destroyed)"};
    const GpuBufferDescriptor* descs[QUINTESS_OUTPUT_COUNT] = {};
    descs[QUINTESS_OUTPUT_POSITION] = &out.position;
    descs[QUINTESS_OUTPUT_DU] = &out.du;
    descs[QUINTESS_OUTPUT_DV] = &out.dv;
    descs[QUINTESS_OUTPUT_NORMAL] = &out.normal;
    descs[QUINTESS_OUTPUT_DUU] = &out.duu;
    descs[QUINTESS_OUTPUT_DUV] = &out.duv;
    descs[QUINTESS_OUTPUT_DVV] = &out.dvv;
    gpu::GpuEvalParams params{};
    params.coordCount = count;
    params.patchType = uint32_t(table.type);
    VkBuffer buffers[QUINTESS_BINDING_COUNT_COMPUTE] = {table.controlPoints.buffer, table.controlIndices.buffer, coords};
    for (uint32_t i = 0; i < QUINTESS_OUTPUT_COUNT; ++i) {
        const GpuBufferDescriptor& d = *descs[i];
        buffers[QUINTESS_BINDING_OUTPUT0 + i] = d.buffer ? d.buffer : e.dummy.buffer;
        if (!d.buffer) continue;
        if (d.length != 3) return Error{"recordEvaluatePatches: output length must be 3, got " + std::to_string(d.length)};
        params.outputMask |= 1u << i;
        params.outputOffset[i] = d.offset;
        params.outputStride[i] = d.stride;
    }
    QUINTESS_TRY(checkAttributeOutputs(table, out));
    bool attributes = false;
    for (uint32_t i = 0; i < out.attributeCount; ++i) attributes = attributes || out.attributes[i].desc.buffer;
    if (count == 0 || (params.outputMask == 0 && !attributes)) return {};
    const uint64_t groups = (uint64_t(count) + QUINTESS_EVAL_WORKGROUP_SIZE - 1) / QUINTESS_EVAL_WORKGROUP_SIZE;
    const uint32_t maxGroups = ctx.info.limits.maxComputeWorkGroupCount[0];
    if (groups > maxGroups)
        return Error{"recordEvaluatePatches: " + std::to_string(count) + " coordinates need " + std::to_string(groups) +
                     " workgroups of " + std::to_string(QUINTESS_EVAL_WORKGROUP_SIZE) +
                     ", more than maxComputeWorkGroupCount[0] (" + std::to_string(maxGroups) + ") of device '" +
                     ctx.info.name + "'; evaluate at most " + std::to_string(uint64_t(maxGroups) * QUINTESS_EVAL_WORKGROUP_SIZE) +
                     " per call (evaluatePatchesGpu splits by itself)"};
    if (attributes) QUINTESS_TRY(recordAttributeOutputs(ctx, e, cmd, table, coords, count, out));
    if (params.outputMask == 0) return {};

    const bool texel = table.controlPointTexels && table.controlIndexTexels;
    Result<VkPipeline> pipeline = specializedPipeline(ctx, e, table.type, params.outputMask, texel);
    if (!pipeline) return pipeline.error();
    const StorageLayout& layout = texel ? e.texelLayout : e.layout;

    VkDescriptorSetAllocateInfo alloc = vkStruct<VkDescriptorSetAllocateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO);
    alloc.descriptorPool = e.pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &layout.setLayout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    const VkResult r = vkAllocateDescriptorSets(ctx.device, &alloc, &set);
    if (r == VK_ERROR_OUT_OF_POOL_MEMORY || r == VK_ERROR_FRAGMENTED_POOL)
        return Error{"recordEvaluatePatches: all descriptor sets of the evaluator are in use (" +
                     std::to_string(e.setsInUse) + "); call resetGpuEvaluator after the work completed"};
    QUINTESS_VK_CHECK(r);
    ++e.setsInUse;
    const VkBufferView views[QUINTESS_BINDING_COUNT_COMPUTE] = {table.controlPointTexels, table.controlIndexTexels};
    VkDescriptorBufferInfo infos[QUINTESS_BINDING_COUNT_COMPUTE];
    VkWriteDescriptorSet writes[QUINTESS_BINDING_COUNT_COMPUTE];
    for (uint32_t i = 0; i < QUINTESS_BINDING_COUNT_COMPUTE; ++i) {
        infos[i] = {buffers[i], 0, VK_WHOLE_SIZE};
        writes[i] = vkStruct<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
        writes[i].dstSet = set;
        writes[i].dstBinding = i;
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = texel ? texelBindingType(i) : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        if (writes[i].descriptorType == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER)
            writes[i].pTexelBufferView = &views[i];
        else
            writes[i].pBufferInfo = &infos[i];
    }
    vkUpdateDescriptorSets(ctx.device, QUINTESS_BINDING_COUNT_COMPUTE, writes, 0, nullptr);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, *pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout.layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, layout.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
    vkCmdDispatch(cmd, (count + QUINTESS_EVAL_WORKGROUP_SIZE - 1) / QUINTESS_EVAL_WORKGROUP_SIZE, 1, 1);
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
    double* const cpu[QUINTESS_OUTPUT_COUNT] = {out.position, out.du, out.dv, out.normal, out.duu, out.duv, out.dvv};
    const BufferDescriptor* const cpuDesc[QUINTESS_OUTPUT_COUNT] = {&out.positionDesc, &out.duDesc, &out.dvDesc,
                                                              &out.normalDesc, &out.duuDesc, &out.duvDesc, &out.dvvDesc};
    uint32_t used = 0;
    for (double* p : cpu) used += p ? 1 : 0;
    if (out.attributeCount > kMaxGpuAttributeOutputs)
        return Error{"evaluatePatchesGpu: " + std::to_string(out.attributeCount) + " attribute outputs, at most " +
                     std::to_string(kMaxGpuAttributeOutputs)};
    // Attribute outputs after the others in the same buffer, `components` floats each.
    uint32_t attributeFloats = 0;
    for (size_t i = 0; i < out.attributeCount; ++i) {
        const AttributeOutput& a = out.attributes[i];
        if (!a.buffer) continue;
        if (a.attribute >= table.attributes.size())
            return Error{"evaluatePatchesGpu: attribute " + std::to_string(a.attribute) + " out of range (the table has " +
                         std::to_string(table.attributes.size()) + ")"};
        attributeFloats += table.attributes[a.attribute].components;
    }
    if (used == 0 && attributeFloats == 0) return {};
    const uint32_t stride = 3 * used + attributeFloats;
    // Batches that fit one dispatch and one storage-buffer binding of the coordinates and of the
    // outputs; the buffers are allocated once, for the largest batch.
    const VkPhysicalDeviceLimits& limits = ctx.info.limits;
    const size_t batch = std::max<size_t>(1, std::min<uint64_t>(
        {uint64_t(count), uint64_t(limits.maxComputeWorkGroupCount[0]) * QUINTESS_EVAL_WORKGROUP_SIZE,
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
    GpuBufferDescriptor* const gd[QUINTESS_OUTPUT_COUNT] = {&g.position, &g.du, &g.dv, &g.normal, &g.duu, &g.duv, &g.dvv};
    uint32_t offset = 0;
    for (uint32_t i = 0; i < QUINTESS_OUTPUT_COUNT; ++i)
        if (cpu[i]) {
            *gd[i] = {result->buffer, offset, 3, stride};
            offset += 3;
        }
    GpuAttributeOutput ga[kMaxGpuAttributeOutputs];
    for (size_t i = 0; i < out.attributeCount; ++i) {
        const AttributeOutput& a = out.attributes[i];
        const uint32_t components = a.buffer ? table.attributes[a.attribute].components : 0;
        ga[i] = {a.attribute, {a.buffer ? result->buffer : VK_NULL_HANDLE, offset, components, stride}};
        offset += components;
    }
    g.attributes = ga;
    g.attributeCount = uint32_t(out.attributeCount);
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
                for (uint32_t i = 0; i < QUINTESS_OUTPUT_COUNT; ++i) {
                    if (!cpu[i]) continue;
                    const float* src = &values[k * stride + gd[i]->offset];
                    double* dst = cpu[i] + cpuDesc[i]->offset + (first + k) * cpuDesc[i]->stride;
                    dst[0] = src[0];
                    dst[1] = src[1];
                    dst[2] = src[2];
                }
            for (size_t k = 0; k < n; ++k)
                for (size_t i = 0; i < out.attributeCount; ++i) {
                    const AttributeOutput& a = out.attributes[i];
                    if (!a.buffer) continue;
                    const float* src = &values[k * stride + ga[i].desc.offset];
                    double* dst = a.buffer + a.desc.offset + (first + k) * a.desc.stride;
                    for (uint32_t c = 0; c < ga[i].desc.length; ++c) dst[c] = src[c];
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
