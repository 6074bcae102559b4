// quintess — descriptor layouts and sets of storage buffers, compute pipelines and tessellation
// pipelines, for the embedded shaders or a caller's modules.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "quintess/vk_context.h"

namespace quintess {

/// A descriptor set layout of storage buffers at bindings 0..storageBufferCount-1 (set 0), and a
/// pipeline layout with it and one push-constant range at offset 0.
struct StorageLayout {
    /// Set 0: storage buffers at bindings 0..storageBufferCount-1.
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    /// Pipeline layout: setLayout plus the push-constant range.
    VkPipelineLayout layout = VK_NULL_HANDLE;
    /// The context that releases it (a move-only owner like GpuBuffer); null: owns nothing.
    VulkanContext* context = nullptr;

    StorageLayout() = default;
    StorageLayout(const StorageLayout&) = delete;
    StorageLayout& operator=(const StorageLayout&) = delete;
    /// Takes other's handles; other is left empty.
    StorageLayout(StorageLayout&& other) noexcept { swap(other); }
    /// Releases what this held, then takes other's handles.
    StorageLayout& operator=(StorageLayout&& other) noexcept;
    ~StorageLayout();
    /// Exchanges the two owners' handles (and contexts).
    void swap(StorageLayout& other) noexcept;
};
Result<StorageLayout> createStorageLayout(VulkanContext& ctx, uint32_t storageBufferCount,
                                          VkShaderStageFlags stages, uint32_t pushConstantBytes);
/// Releases the layouts now (also what the destructor does); idempotent.
void destroyStorageLayout(VulkanContext& ctx, StorageLayout& layout);

/// A descriptor pool + one set of `layout` whose binding i is buffers[i] (whole range).
struct StorageSet {
    /// The pool the set was allocated from (owned).
    VkDescriptorPool pool = VK_NULL_HANDLE;
    /// The descriptor set to bind.
    VkDescriptorSet set = VK_NULL_HANDLE;
    /// The context that releases it (a move-only owner like GpuBuffer); null: owns nothing.
    VulkanContext* context = nullptr;

    StorageSet() = default;
    StorageSet(const StorageSet&) = delete;
    StorageSet& operator=(const StorageSet&) = delete;
    /// Takes other's handles; other is left empty.
    StorageSet(StorageSet&& other) noexcept { swap(other); }
    /// Releases what this held, then takes other's handles.
    StorageSet& operator=(StorageSet&& other) noexcept;
    ~StorageSet();
    /// Exchanges the two owners' handles (and contexts).
    void swap(StorageSet& other) noexcept;
};
Result<StorageSet> createStorageSet(VulkanContext& ctx, const StorageLayout& layout,
                                    std::span<const VkBuffer> buffers);
/// Releases the pool and set now (also what the destructor does); idempotent. Precondition (as
/// for the destructor): no pending command buffer uses the set.
void destroyStorageSet(VulkanContext& ctx, StorageSet& set);

/// A compute pipeline of an embedded shader (findEmbeddedSpirv), or of caller-given SPIR-V
/// (e.g. from compileGlsl) with optional specialization constants; entry point "main".
Result<VkPipeline> createComputePipeline(VulkanContext& ctx, VkPipelineLayout layout,
                                         std::string_view shaderName,
                                         const VkSpecializationInfo* specialization = nullptr);
Result<VkPipeline> createComputePipeline(VulkanContext& ctx, VkPipelineLayout layout,
                                         std::span<const uint32_t> spirv,
                                         const VkSpecializationInfo* specialization = nullptr);

/// Everything a tessellation pipeline varies in. Shader names refer to embedded SPIR-V, or give
/// modules directly (a module wins over a name). Viewport and scissor are dynamic state.
/// Rendering: dynamic rendering with the given formats, or a caller's render pass + subpass.
struct TessellationPipelineDesc {
    /// Pipeline layout (e.g. StorageLayout::layout).
    VkPipelineLayout layout = VK_NULL_HANDLE;
    /// Embedded SPIR-V names per stage (findEmbeddedSpirv); empty geometry/fragment: no such stage.
    ///@{
    std::string_view vertexShader, controlShader, evaluationShader, geometryShader, fragmentShader;
    ///@}
    /// Caller-owned modules per stage; a non-null module is used instead of the name.
    ///@{
    VkShaderModule vertexModule = VK_NULL_HANDLE, controlModule = VK_NULL_HANDLE,
                   evaluationModule = VK_NULL_HANDLE, geometryModule = VK_NULL_HANDLE,
                   fragmentModule = VK_NULL_HANDLE; ///< geometry and fragment are optional
    ///@}
    /// Control points per input patch (VkPipelineTessellationStateCreateInfo).
    uint32_t patchControlPoints = 1;
    /// PATCH_LIST (tessellation: control and evaluation shaders required) or, for helper
    /// geometry such as a control net, any other topology without tessellation stages.
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_PATCH_LIST;
    /// Fill or line (LINE needs fillModeNonSolid).
    VkPolygonMode polygonMode = VK_POLYGON_MODE_FILL;
    /// Face culling.
    VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
    /// Winding of front faces on screen.
    VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    /// Rasterization samples (must match the attachments).
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    /// Depth test with depthCompare; false: no test and no write.
    bool depthTest = true;
    /// Depth write (with depthTest).
    bool depthWrite = true;
    /// Depth comparison of the test.
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    /// The colour attachment's blend state (default: no blending, every channel written).
    VkPipelineColorBlendAttachmentState blend{VK_FALSE, VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ZERO, VK_BLEND_OP_ADD,
                                              VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ZERO, VK_BLEND_OP_ADD, 0xF};
    /// Colour attachment format for dynamic rendering.
    VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
    /// Depth attachment format for dynamic rendering.
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    VkRenderPass renderPass = VK_NULL_HANDLE; ///< if set, colorFormat/depthFormat are ignored
    /// Subpass of renderPass.
    uint32_t subpass = 0;
};
Result<VkPipeline> createTessellationPipeline(VulkanContext& ctx, const TessellationPipelineDesc& desc);

} // namespace quintess
