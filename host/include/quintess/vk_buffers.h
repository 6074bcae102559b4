// quintess — Vulkan buffers and device memory on top of VulkanContext: allocation (checked
// against the heap, maxMemoryAllocationSize and the context's simulated budget), upload and
// readback. GpuBuffer is a move-only owner (see below); every failure is an Error value.
#pragma once

#include <cstdint>
#include <string_view>

#include "quintess/vk_context.h"

namespace quintess {

enum class MemoryUsage {
    DeviceLocal, ///< GPU only; uploadBuffer / readbackBuffer go through a staging buffer
    HostVisible, ///< mapped for the buffer's lifetime (upload, readback, small dynamic data)
};

/// A VkBuffer with its own memory allocation (createBuffer). A move-only owner, like every
/// quintess object that holds Vulkan handles (GpuPatchTable, StorageLayout, StorageSet,
/// GpuTessellator, GpuEvaluator, GpuPosePlan): it remembers the context that made it and
/// releases its handles in its destructor; a moved-from owner holds nothing and destroys
/// nothing. destroyBuffer releases early (idempotent; the destructor then does nothing).
/// The context must outlive every owner it made: destroying the context first leaves the owner
/// pointing at a destroyed device (undefined behaviour; the validation layer reports the objects
/// still alive at vkDestroyDevice).
struct GpuBuffer {
    /// The buffer handle.
    VkBuffer buffer = VK_NULL_HANDLE;
    /// Its dedicated memory.
    VkDeviceMemory memory = VK_NULL_HANDLE;
    /// Size in bytes.
    VkDeviceSize size = 0;
    void* mapped = nullptr;       ///< HostVisible only
    bool hostCoherent = false;    ///< HostVisible: no flush / invalidate needed
    /// The context that releases it; null: owns nothing (default-constructed, moved from or
    /// destroyed).
    VulkanContext* context = nullptr;

    GpuBuffer() = default;
    GpuBuffer(const GpuBuffer&) = delete;
    GpuBuffer& operator=(const GpuBuffer&) = delete;
    /// Takes other's handles; other is left empty.
    GpuBuffer(GpuBuffer&& other) noexcept { swap(other); }
    /// Releases what this held, then takes other's handles.
    GpuBuffer& operator=(GpuBuffer&& other) noexcept;
    ~GpuBuffer();
    /// Exchanges the two owners' handles (and contexts).
    void swap(GpuBuffer& other) noexcept;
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
/// Releases the buffer now (also what its destructor does); an empty buffer: nothing.
void destroyBuffer(VulkanContext& ctx, GpuBuffer& buffer);

/// A device-local storage buffer of max(size, 16) bytes holding the `size` bytes of `data`
/// (size 0: nothing uploaded), for `what` (named in errors). Quintess binds storage buffers
/// whole, so a buffer larger than maxStorageBufferRange is an Error before anything is
/// allocated; other errors as createBuffer and uploadBuffer. Nothing stays allocated after an
/// error.
Result<GpuBuffer> createStorageBuffer(VulkanContext& ctx, const void* data, VkDeviceSize size,
                                      std::string_view what);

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

} // namespace quintess
