// quintess — small Vulkan resource helpers on top of VulkanContext: buffers, one-shot command
// submission, readback, offscreen colour + depth targets, shader modules from the embedded
// SPIR-V. Plain structs with free create/destroy functions; every failure is an Error value.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "quintess/vulkan_context.h"

namespace quintess {

enum class MemoryUsage {
    DeviceLocal, ///< GPU only; uploadBuffer / readbackBuffer go through a staging buffer
    HostVisible, ///< mapped for the buffer's lifetime (upload, readback, small dynamic data)
};

/// A VkBuffer with its own memory allocation (createBuffer / destroyBuffer).
struct GpuBuffer {
    /// The buffer handle.
    VkBuffer buffer = VK_NULL_HANDLE;
    /// Its dedicated memory.
    VkDeviceMemory memory = VK_NULL_HANDLE;
    /// Size in bytes.
    VkDeviceSize size = 0;
    void* mapped = nullptr;       ///< HostVisible only
    bool hostCoherent = false;    ///< HostVisible: no flush / invalidate needed
};

/// One allocation of allocateDeviceMemory.
struct DeviceAllocation {
    /// The memory (free with freeDeviceMemory).
    VkDeviceMemory memory = VK_NULL_HANDLE;
    /// Index into VulkanContext::memoryProperties.memoryTypes.
    uint32_t memoryType = 0;
    /// Bytes allocated (the requirements' size).
    VkDeviceSize size = 0;
};

/// Allocates `requirements.size` bytes of a memory type allowed by requirements.memoryTypeBits
/// that has every `required` flag, preferring one that also has `preferred`, for `what` (named
/// in errors, e.g. "patch table control points (4024 points)"). Checked before vkAllocateMemory:
/// the size of the type's heap, maxMemoryAllocationSize and the context's deviceMemoryLimit. Any
/// failure, including one of vkAllocateMemory itself, is an Error naming `what`, the byte count
/// and the heap or limit; nothing is left allocated then. Every device allocation of quintess
/// goes through here, so deviceMemoryInUse counts it.
Result<DeviceAllocation> allocateDeviceMemory(VulkanContext& ctx, const VkMemoryRequirements& requirements,
                                              VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred,
                                              std::string_view what);
/// Frees memory of allocateDeviceMemory (VK_NULL_HANDLE: nothing).
void freeDeviceMemory(VulkanContext& ctx, VkDeviceMemory memory);

/// Creates a buffer of `size` bytes for `what` (named in errors). TRANSFER_SRC and TRANSFER_DST
/// are always added to `usage` so that upload and readback work on any buffer. Errors (size 0,
/// more than maxBufferSize, vkCreateBuffer failing, allocateDeviceMemory failing) name `what`
/// and the size; nothing is left allocated then.
Result<GpuBuffer> createBuffer(VulkanContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                               MemoryUsage memory, std::string_view what = "buffer");
void destroyBuffer(VulkanContext& ctx, GpuBuffer& buffer);

/// Copies `size` bytes to `dst` at `offset`: memcpy + flush for HostVisible, for DeviceLocal
/// through a staging buffer of at most kMaxStagingBytes (larger uploads go in several one-shot
/// copies, each waited for). Waits until the data is visible to every later submission.
Status uploadBuffer(VulkanContext& ctx, GpuBuffer& dst, const void* data, VkDeviceSize size,
                    VkDeviceSize offset = 0);

/// Largest staging buffer uploadBuffer and readbackBuffer create (bytes).
inline constexpr VkDeviceSize kMaxStagingBytes = VkDeviceSize(32) << 20;

/// Copies `size` bytes at `offset` of `src` to `data` (DeviceLocal: through staging buffers of
/// at most kMaxStagingBytes). Precondition: the GPU work that wrote
/// `src` has completed (its fence waited for) and made its writes available: with a barrier to
/// HOST_READ for HostVisible buffers (recordHostReadBarrier), to TRANSFER_READ for DeviceLocal
/// ones (recordHostReadBarrier also covers that). Invalidates non-coherent memory itself.
Status readbackBuffer(VulkanContext& ctx, const GpuBuffer& src, void* data, VkDeviceSize size,
                      VkDeviceSize offset = 0);

/// Records the barrier that makes shader and transfer writes visible to host reads and to
/// transfers (what readbackBuffer needs after a dispatch or draw).
void recordHostReadBarrier(VkCommandBuffer cmd);

/// Records `record` into a fresh primary command buffer, submits it with a fence and waits.
Status submitOneShot(VulkanContext& ctx, const std::function<void(VkCommandBuffer)>& record);

/// An offscreen render target: colour (R8G8B8A8_UNORM, sampled/copyable) + depth (D32_SFLOAT),
/// for dynamic rendering. Both images stay in the layouts below between passes.
struct OffscreenTarget {
    /// Size in pixels.
    VkExtent2D extent{};
    /// Format of the colour image.
    VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
    /// Format of the depth image.
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    /// The colour and depth images.
    ///@{
    VkImage color = VK_NULL_HANDLE, depth = VK_NULL_HANDLE;
    ///@}
    /// Their memory.
    ///@{
    VkDeviceMemory colorMemory = VK_NULL_HANDLE, depthMemory = VK_NULL_HANDLE;
    ///@}
    /// Views of the whole images (attachments of recordBeginRendering).
    ///@{
    VkImageView colorView = VK_NULL_HANDLE, depthView = VK_NULL_HANDLE;
    ///@}
};

/// Creates the images; they are transitioned to COLOR_ATTACHMENT_OPTIMAL and
/// DEPTH_STENCIL_ATTACHMENT_OPTIMAL (valid without separateDepthStencilLayouts) before the call
/// returns.
Result<OffscreenTarget> createOffscreenTarget(VulkanContext& ctx, uint32_t width, uint32_t height);
void destroyOffscreenTarget(VulkanContext& ctx, OffscreenTarget& target);

/// Records vkCmdBeginRendering on the target, clearing colour to `clear` and depth to 1, with a
/// full-target viewport and scissor set (pipelines use them as dynamic state).
void recordBeginRendering(VkCommandBuffer cmd, const OffscreenTarget& target,
                          const float clear[4]);
/// Reads the colour image back as tightly packed RGBA8 rows (width*height*4 bytes).
Result<std::vector<uint8_t>> readbackColor(VulkanContext& ctx, const OffscreenTarget& target);

/// The embedded SPIR-V of a shader of shaders/ by file name ("evaluate.comp"); empty if none.
std::span<const uint32_t> findEmbeddedSpirv(std::string_view name);
/// Names of all embedded shaders.
std::vector<std::string_view> embeddedSpirvNames();

Result<VkShaderModule> createShaderModule(VulkanContext& ctx, std::span<const uint32_t> spirv);
/// createShaderModule(findEmbeddedSpirv(name)); error if there is no such shader.
Result<VkShaderModule> createEmbeddedShaderModule(VulkanContext& ctx, std::string_view name);

/// A descriptor set layout of storage buffers at bindings 0..storageBufferCount-1 (set 0), and a
/// pipeline layout with it and one push-constant range at offset 0.
struct StorageLayout {
    /// Set 0: storage buffers at bindings 0..storageBufferCount-1.
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    /// Pipeline layout: setLayout plus the push-constant range.
    VkPipelineLayout layout = VK_NULL_HANDLE;
};
Result<StorageLayout> createStorageLayout(VulkanContext& ctx, uint32_t storageBufferCount,
                                          VkShaderStageFlags stages, uint32_t pushConstantBytes);
void destroyStorageLayout(VulkanContext& ctx, StorageLayout& layout);

/// A descriptor pool + one set of `layout` whose binding i is buffers[i] (whole range).
struct StorageSet {
    /// The pool the set was allocated from (owned).
    VkDescriptorPool pool = VK_NULL_HANDLE;
    /// The descriptor set to bind.
    VkDescriptorSet set = VK_NULL_HANDLE;
};
Result<StorageSet> createStorageSet(VulkanContext& ctx, const StorageLayout& layout,
                                    std::span<const VkBuffer> buffers);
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
    /// Depth test (LESS_OR_EQUAL) and depth write when true.
    bool depthTest = true;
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
