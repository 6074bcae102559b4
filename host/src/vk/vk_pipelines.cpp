// Descriptor layouts, descriptor sets and pipelines (vk_pipelines.h). Every quintess shader
// binds only storage buffers in set 0 plus one push-constant block, so one layout shape fits all.
#include <utility>

#include "quintess/vk_pipelines.h"
#include "quintess/vk_check.h"
#include "quintess/vk_shaders.h"
#include "vk_internal.h"

namespace quintess {

Result<StorageLayout> createStorageLayout(VulkanContext& ctx, uint32_t count, VkShaderStageFlags stages,
                                          uint32_t pushConstantBytes) {
    std::vector<VkDescriptorSetLayoutBinding> bindings(count);
    for (uint32_t i = 0; i < count; ++i)
        bindings[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, stages, nullptr};
    StorageLayout l;
    l.context = &ctx;
    VkDescriptorSetLayoutCreateInfo setInfo = vkStruct<VkDescriptorSetLayoutCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO);
    setInfo.bindingCount = count;
    setInfo.pBindings = bindings.data();
    QUINTESS_VK_CHECK(vkCreateDescriptorSetLayout(ctx.device, &setInfo, nullptr, &l.setLayout));
    const VkPushConstantRange range{stages, 0, pushConstantBytes};
    VkPipelineLayoutCreateInfo info = vkStruct<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
    info.setLayoutCount = 1;
    info.pSetLayouts = &l.setLayout;
    info.pushConstantRangeCount = pushConstantBytes ? 1 : 0;
    info.pPushConstantRanges = &range;
    const VkResult r = vkCreatePipelineLayout(ctx.device, &info, nullptr, &l.layout);
    if (r != VK_SUCCESS) destroyStorageLayout(ctx, l);
    QUINTESS_VK_CHECK(r);
    return l;
}

void destroyStorageLayout(VulkanContext& ctx, StorageLayout& l) {
    if (l.layout) vkDestroyPipelineLayout(ctx.device, l.layout, nullptr);
    if (l.setLayout) vkDestroyDescriptorSetLayout(ctx.device, l.setLayout, nullptr);
    l.context = nullptr; // the emptied state below then releases nothing
    l = StorageLayout{};
}

void StorageLayout::swap(StorageLayout& o) noexcept {
    std::swap(setLayout, o.setLayout);
    std::swap(layout, o.layout);
    std::swap(context, o.context);
}

StorageLayout& StorageLayout::operator=(StorageLayout&& o) noexcept {
    StorageLayout old(std::move(o));
    swap(old); // old releases what this held
    return *this;
}

StorageLayout::~StorageLayout() {
    if (context) destroyStorageLayout(*context, *this);
}

Result<StorageSet> createStorageSet(VulkanContext& ctx, const StorageLayout& layout,
                                    std::span<const VkBuffer> buffers) {
    StorageSet s;
    s.context = &ctx;
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, uint32_t(buffers.size())};
    VkDescriptorPoolCreateInfo poolInfo = vkStruct<VkDescriptorPoolCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO);
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &size;
    QUINTESS_VK_CHECK(vkCreateDescriptorPool(ctx.device, &poolInfo, nullptr, &s.pool));
    VkDescriptorSetAllocateInfo alloc = vkStruct<VkDescriptorSetAllocateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO);
    alloc.descriptorPool = s.pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &layout.setLayout;
    const VkResult r = vkAllocateDescriptorSets(ctx.device, &alloc, &s.set);
    if (r != VK_SUCCESS) destroyStorageSet(ctx, s);
    QUINTESS_VK_CHECK(r);
    vk::writeStorageBuffers(ctx.device, s.set, buffers.data(), uint32_t(buffers.size()));
    return s;
}

void vk::writeStorageBuffers(VkDevice device, VkDescriptorSet set, const VkBuffer* buffers, uint32_t count) {
    std::vector<VkDescriptorBufferInfo> infos(count);
    std::vector<VkWriteDescriptorSet> writes(count);
    for (uint32_t i = 0; i < count; ++i) {
        infos[i] = {buffers[i], 0, VK_WHOLE_SIZE};
        writes[i] = vkStruct<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
        writes[i].dstSet = set;
        writes[i].dstBinding = i;
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        writes[i].pBufferInfo = &infos[i];
    }
    vkUpdateDescriptorSets(device, count, writes.data(), 0, nullptr);
}

void destroyStorageSet(VulkanContext& ctx, StorageSet& s) {
    if (s.pool) vkDestroyDescriptorPool(ctx.device, s.pool, nullptr); // frees the set
    s.context = nullptr; // the emptied state below then releases nothing
    s = StorageSet{};
}

void StorageSet::swap(StorageSet& o) noexcept {
    std::swap(pool, o.pool);
    std::swap(set, o.set);
    std::swap(context, o.context);
}

StorageSet& StorageSet::operator=(StorageSet&& o) noexcept {
    StorageSet old(std::move(o));
    swap(old); // old releases what this held
    return *this;
}

StorageSet::~StorageSet() {
    if (context) destroyStorageSet(*context, *this);
}

Result<VkPipeline> createComputePipeline(VulkanContext& ctx, VkPipelineLayout layout,
                                         std::string_view shaderName,
                                         const VkSpecializationInfo* specialization) {
    const std::span<const uint32_t> spirv = findEmbeddedSpirv(shaderName);
    if (spirv.empty()) return Error{"no embedded shader named '" + std::string(shaderName) + "'"};
    return createComputePipeline(ctx, layout, spirv, specialization);
}

Result<VkPipeline> createComputePipeline(VulkanContext& ctx, VkPipelineLayout layout,
                                         std::span<const uint32_t> spirv,
                                         const VkSpecializationInfo* specialization) {
    Result<VkShaderModule> module = createShaderModule(ctx, spirv);
    if (!module) return module.error();
    VkComputePipelineCreateInfo info = vkStruct<VkComputePipelineCreateInfo>(VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO);
    info.stage = vkStruct<VkPipelineShaderStageCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO);
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = *module;
    info.stage.pName = "main";
    info.stage.pSpecializationInfo = specialization;
    info.layout = layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    const VkResult r = vkCreateComputePipelines(ctx.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
    vkDestroyShaderModule(ctx.device, *module, nullptr);
    QUINTESS_VK_CHECK(r);
    return pipeline;
}

Result<VkPipeline> createTessellationPipeline(VulkanContext& ctx, const TessellationPipelineDesc& d) {
    struct Stage { VkShaderStageFlagBits bit; std::string_view name; VkShaderModule given; };
    const Stage stages[] = {{VK_SHADER_STAGE_VERTEX_BIT, d.vertexShader, d.vertexModule},
                            {VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT, d.controlShader, d.controlModule},
                            {VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT, d.evaluationShader, d.evaluationModule},
                            {VK_SHADER_STAGE_GEOMETRY_BIT, d.geometryShader, d.geometryModule},
                            {VK_SHADER_STAGE_FRAGMENT_BIT, d.fragmentShader, d.fragmentModule}};
    std::vector<VkPipelineShaderStageCreateInfo> infos;
    std::vector<VkShaderModule> owned;
    auto cleanup = [&] { for (VkShaderModule m : owned) vkDestroyShaderModule(ctx.device, m, nullptr); };
    const bool tessellated = d.topology == VK_PRIMITIVE_TOPOLOGY_PATCH_LIST;
    for (const Stage& s : stages) {
        const bool tessStage = s.bit == VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT ||
                               s.bit == VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT;
        if (!tessellated && tessStage) continue;  // no tessellation without a patch list
        VkShaderModule m = s.given;
        if (!m) {
            if (s.name.empty()) {
                if (s.bit == VK_SHADER_STAGE_FRAGMENT_BIT || s.bit == VK_SHADER_STAGE_GEOMETRY_BIT)
                    continue; // optional stages
                cleanup();
                return Error{tessellated
                                 ? "createTessellationPipeline: a vertex, control and evaluation shader are required"
                                 : "createTessellationPipeline: a vertex shader is required"};
            }
            Result<VkShaderModule> made = createEmbeddedShaderModule(ctx, s.name);
            if (!made) {
                cleanup();
                return made.error();
            }
            m = *made;
            owned.push_back(m);
        }
        VkPipelineShaderStageCreateInfo info = vkStruct<VkPipelineShaderStageCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO);
        info.stage = s.bit;
        info.module = m;
        info.pName = "main";
        infos.push_back(info);
    }
    // No vertex attributes: the vertex shader sees only gl_VertexIndex; control points are read
    // from a storage buffer (patch size limit 32 on lavapipe, 21 points would fit but 36 not).
    VkPipelineVertexInputStateCreateInfo vertexInput = vkStruct<VkPipelineVertexInputStateCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO);
    VkPipelineInputAssemblyStateCreateInfo assembly = vkStruct<VkPipelineInputAssemblyStateCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO);
    assembly.topology = d.topology;
    VkPipelineTessellationStateCreateInfo tess = vkStruct<VkPipelineTessellationStateCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_TESSELLATION_STATE_CREATE_INFO);
    tess.patchControlPoints = d.patchControlPoints;
    VkPipelineViewportStateCreateInfo viewport = vkStruct<VkPipelineViewportStateCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO);
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster = vkStruct<VkPipelineRasterizationStateCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO);
    raster.polygonMode = d.polygonMode;
    raster.cullMode = d.cullMode;
    raster.frontFace = d.frontFace;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample = vkStruct<VkPipelineMultisampleStateCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO);
    multisample.rasterizationSamples = d.samples;
    VkPipelineDepthStencilStateCreateInfo depth = vkStruct<VkPipelineDepthStencilStateCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO);
    depth.depthTestEnable = d.depthTest;
    depth.depthWriteEnable = d.depthTest && d.depthWrite;
    depth.depthCompareOp = d.depthCompare;
    const VkPipelineColorBlendAttachmentState blendAttachment = d.blend;
    VkPipelineColorBlendStateCreateInfo blend = vkStruct<VkPipelineColorBlendStateCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO);
    blend.attachmentCount = 1;
    blend.pAttachments = &blendAttachment;
    const VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic = vkStruct<VkPipelineDynamicStateCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO);
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamicStates;
    VkPipelineRenderingCreateInfo rendering = vkStruct<VkPipelineRenderingCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO);
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachmentFormats = &d.colorFormat;
    rendering.depthAttachmentFormat = d.depthFormat;

    VkGraphicsPipelineCreateInfo info = vkStruct<VkGraphicsPipelineCreateInfo>(VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO);
    info.pNext = d.renderPass ? nullptr : &rendering;
    info.stageCount = uint32_t(infos.size());
    info.pStages = infos.data();
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pTessellationState = tessellated ? &tess : nullptr;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = d.layout;
    info.renderPass = d.renderPass;
    info.subpass = d.subpass;
    VkPipeline pipeline = VK_NULL_HANDLE;
    const VkResult r = vkCreateGraphicsPipelines(ctx.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
    cleanup();
    QUINTESS_VK_CHECK(r);
    return pipeline;
}

} // namespace quintess
