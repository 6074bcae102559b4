// Internal: what the files of host/src/vk share beyond the public headers.
#pragma once

#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "quintess/vk_check.h"
#include "quintess/vk_context.h"
#include "quintess/vk_tessellation.h"

namespace quintess {

struct VulkanContextState {
    /// Guards validationMessages: the messenger callback runs on any thread.
    std::mutex validationMutex;
    std::vector<ValidationMessage> validationMessages;
    std::function<void(const ValidationMessage&)> onValidationMessage;

    /// Guards the allocation records below (allocateDeviceMemory / freeDeviceMemory).
    std::mutex memoryMutex;
    /// Live allocations of allocateDeviceMemory: size in bytes and memory heap index.
    std::unordered_map<VkDeviceMemory, std::pair<VkDeviceSize, uint32_t>> memoryAllocations;
    /// Sum of memoryAllocations per memory heap, in bytes.
    VkDeviceSize heapBytesInUse[VK_MAX_MEMORY_HEAPS] = {};
};

} // namespace quintess

namespace quintess::vk {

// vk_context.cpp
/// Properties, limits, features and memory facts of `pd`, enumerated as device `index`.
VulkanDeviceInfo queryDevice(VkPhysicalDevice pd, uint32_t index);
/// The context's own pool for one-shot submissions, on ctx.queueFamily.
Status createCommandPool(VulkanContext& ctx);
/// The simulated device-memory budget: `optionLimit` if nonzero, else env
/// QUINTESS_DEVICE_MEMORY_LIMIT (an error if it does not parse), else none.
Status setDeviceMemoryLimit(VulkanContext& ctx, VkDeviceSize optionLimit);

// vk_context_validation.cpp
/// Create-info whose callback records validation-layer warnings and errors into `ctx`.
VkDebugUtilsMessengerCreateInfoEXT debugMessengerCreateInfo(VulkanContext* ctx);
Status createDebugMessenger(VulkanContext& ctx);
void destroyDebugMessenger(VulkanContext& ctx);

// vk_buffers.cpp
/// "6720000 bytes (6.41 MiB)"; plain "N bytes" below 1 KiB.
std::string byteCount(VkDeviceSize bytes);
/// Error unless `bytes` fit in one storage-buffer binding (maxStorageBufferRange): quintess binds
/// its storage buffers whole, and a larger range is invalid usage. The error names `what`.
Status checkStorageBufferRange(const VulkanContext& ctx, VkDeviceSize bytes, std::string_view what);
/// checkHostMemory for tessellationHostBytes(type, patchCount, params, mesh), naming the level
/// and patch count: what tessellateAndCapture calls before any GPU work (nothing is checked for
/// adaptive levels, whose vertices depend on control points it does not have).
Status checkTessellationHostMemory(const char* who, PatchType type, uint32_t patchCount, const TessellationParams& params,
                                   bool mesh);
/// The same for tessellationHostBytes(table, params, mesh), adaptive levels included: what
/// tessellateToMesh calls before any GPU work.
Status checkTessellationHostMemory(const char* who, const PatchTable& table, const TessellationParams& params, bool mesh);

// vk_tessellation_levels.cpp
/// For each patch of `table`, a level no edge of it exceeds when drawn at `params` (adaptive:
/// every edge, in view or not, an edge reaching behind the eye at the highest level the draw's
/// split allows; uniform: uniformLevel).
std::vector<float> adaptivePatchLevelBounds(const PatchTable& table, const TessellationParams& params);
/// "uploading <what>: <message>": an upload's error, naming the buffer.
Error uploadError(std::string_view what, const Error& error);

// vk_pipelines.cpp
/// Writes buffers[i], whole, as the storage buffer of binding i of `set`, for i < count.
void writeStorageBuffers(VkDevice device, VkDescriptorSet set, const VkBuffer* buffers, uint32_t count);
/// Every stage that may read a patch table's control points on this context: vertex, fragment,
/// compute and transfer, plus tessellation and geometry where enabled.
VkPipelineStageFlags controlPointReaderStages(const VulkanContext& ctx);

// vk_targets.cpp
/// A 2D image (one mip level, one layer, optimal tiling) in device-local memory, and a view of
/// `aspect`. The allocation error names `what`. On failure the caller destroys what was made.
Status createImage(VulkanContext& ctx, VkFormat format, VkExtent2D extent, VkSampleCountFlagBits samples,
                   VkImageUsageFlags usage, VkImageAspectFlags aspect, VkImage& image,
                   VkDeviceMemory& memory, VkImageView& view, const std::string& what);

/// tessellateToMesh's primitives as an indexed mesh whose patches share their corner and edge
/// vertices by topology (vk_tessellation_mesh.cpp); repeated and degenerate primitives dropped.
TessellatedMesh shareTessellatedVertices(const std::vector<gpu::GpuTessPrimitive>& primitives, const PatchTable& table);

/// The edge table the tessellation evaluation stages read to compute shared edges and corners
/// bit-identically from both sides (vk_edge_table.cpp; layout in quintess_shared.h): 4 entries
/// per patch, from PatchTable::edges for triangles (QUINTESS_EDGE_NONE everywhere when it is empty), by
/// matching boundary rows of shared control points for BB surfaces, none for curves.
std::vector<uint32_t> patchEdgeTable(const PatchTable& table);

} // namespace quintess::vk
