// Buffers and their memory; upload and readback (vk_buffers.h).
//
// Readback follows the order Sascha Willems' computeheadless uses: barrier (writes -> host
// read) recorded by the producer, fence wait, then vkInvalidateMappedMemoryRanges on memory
// that is not HOST_COHERENT, then memcpy.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

#include "quintess/vk_buffers.h"
#include "quintess/vk_commands.h"
#include "vk_internal.h"

namespace quintess {
namespace {

const char* heapKind(VkMemoryHeapFlags flags) {
    return (flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT) ? "device-local" : "host";
}

/// "heap 0 (2147483648 bytes (2.00 GiB), device-local) of device 'llvmpipe ...'"
std::string heapName(const VulkanContext& ctx, uint32_t heap) {
    const VkMemoryHeap& h = ctx.memoryProperties.memoryHeaps[heap];
    return "heap " + std::to_string(heap) + " (" + vk::byteCount(h.size) + ", " + heapKind(h.flags) +
           ") of device '" + ctx.info.name + "'";
}

Result<uint32_t> findMemoryType(const VulkanContext& ctx, uint32_t typeBits, VkMemoryPropertyFlags want,
                                VkMemoryPropertyFlags prefer, std::string_view what) {
    const VkPhysicalDeviceMemoryProperties& m = ctx.memoryProperties;
    for (int pass = 0; pass < 2; ++pass) {
        const VkMemoryPropertyFlags need = pass == 0 ? want | prefer : want;
        for (uint32_t i = 0; i < m.memoryTypeCount; ++i)
            if ((typeBits & (1u << i)) && (m.memoryTypes[i].propertyFlags & need) == need) return i;
    }
    return Error{"no Vulkan memory type with flags " + std::to_string(want) + " for " + std::string(what) +
                 " on device '" + ctx.info.name + "'"};
}

VkMappedMemoryRange wholeRange(const GpuBuffer& b) {
    VkMappedMemoryRange r = vkStruct<VkMappedMemoryRange>(VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE);
    r.memory = b.memory;
    r.offset = 0;
    r.size = VK_WHOLE_SIZE;
    return r;
}

} // namespace

namespace vk {

std::string byteCount(VkDeviceSize bytes) {
    std::string s = std::to_string(bytes) + " bytes";
    if (bytes < 1024) return s;
    const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    double v = double(bytes);
    int u = -1;
    while (v >= 1024.0 && u < 5) {
        v /= 1024.0;
        ++u;
    }
    char buf[32];
    std::snprintf(buf, sizeof(buf), " (%.2f %s)", v, units[u]);
    return s + buf;
}

Status checkStorageBufferRange(const VulkanContext& ctx, VkDeviceSize bytes, std::string_view what) {
    const VkDeviceSize range = ctx.info.limits.maxStorageBufferRange;
    if (bytes <= range) return {};
    return Error{std::string(what) + ": " + byteCount(bytes) + " exceed maxStorageBufferRange (" +
                 byteCount(range) + ") of device '" + ctx.info.name +
                 "', the most one storage-buffer binding can address"};
}

Error uploadError(std::string_view what, const Error& error) {
    return Error{"uploading " + std::string(what) + ": " + error.message};
}

} // namespace vk

Result<DeviceAllocation> allocateDeviceMemory(VulkanContext& ctx, const VkMemoryRequirements& req,
                                              VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred,
                                              std::string_view what) {
    Result<uint32_t> type = findMemoryType(ctx, req.memoryTypeBits, required, preferred, what);
    if (!type) return type.error();
    const uint32_t heap = ctx.memoryProperties.memoryTypes[*type].heapIndex;
    const VkDeviceSize heapSize = ctx.memoryProperties.memoryHeaps[heap].size;
    const std::string prefix = "out of device memory for " + std::string(what) + ": ";
    using vk::byteCount;
    if (req.size > heapSize)
        return Error{prefix + byteCount(req.size) + " exceed the size of " + heapName(ctx, heap)};
    const VkDeviceSize maxAlloc = ctx.info.maxMemoryAllocationSize;
    if (maxAlloc && req.size > maxAlloc)
        return Error{prefix + byteCount(req.size) + " in one allocation exceed maxMemoryAllocationSize (" +
                     byteCount(maxAlloc) + ") of device '" + ctx.info.name + "'"};
    std::lock_guard<std::mutex> lock(ctx.state->memoryMutex);
    VkDeviceSize inUse = 0;
    for (VkDeviceSize h : ctx.state->heapBytesInUse) inUse += h;
    if (ctx.deviceMemoryLimit && req.size > ctx.deviceMemoryLimit - std::min(inUse, ctx.deviceMemoryLimit))
        return Error{prefix + byteCount(req.size) + " would exceed the device memory limit of " +
                     byteCount(ctx.deviceMemoryLimit) + " (" + ctx.deviceMemoryLimitSource + "), " +
                     byteCount(inUse) + " of it in use; " + heapName(ctx, heap)};
    VkMemoryAllocateInfo alloc = vkStruct<VkMemoryAllocateInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO);
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = *type;
    DeviceAllocation a;
    const VkResult r = vkAllocateMemory(ctx.device, &alloc, nullptr, &a.memory);
    if (r != VK_SUCCESS)
        return Error{prefix + std::string(vkResultName(r)) + " from vkAllocateMemory of " + byteCount(req.size) +
                     " from " + heapName(ctx, heap) + ", " + byteCount(ctx.state->heapBytesInUse[heap]) +
                     " of that heap allocated by quintess"};
    a.memoryType = *type;
    a.size = req.size;
    ctx.state->memoryAllocations[a.memory] = {req.size, heap};
    ctx.state->heapBytesInUse[heap] += req.size;
    return a;
}

void freeDeviceMemory(VulkanContext& ctx, VkDeviceMemory memory) {
    if (!memory) return;
    {
        std::lock_guard<std::mutex> lock(ctx.state->memoryMutex);
        auto it = ctx.state->memoryAllocations.find(memory);
        if (it != ctx.state->memoryAllocations.end()) {
            ctx.state->heapBytesInUse[it->second.second] -= it->second.first;
            ctx.state->memoryAllocations.erase(it);
        }
    }
    vkFreeMemory(ctx.device, memory, nullptr); // unmaps implicitly
}

Result<GpuBuffer> createBuffer(VulkanContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                               MemoryUsage memory, std::string_view what) {
    using vk::byteCount;
    if (size == 0) return Error{"cannot create a buffer of 0 bytes for " + std::string(what)};
    if (ctx.info.maxBufferSize && size > ctx.info.maxBufferSize)
        return Error{"cannot create a buffer for " + std::string(what) + ": " + byteCount(size) +
                     " exceed maxBufferSize (" + byteCount(ctx.info.maxBufferSize) + ") of device '" +
                     ctx.info.name + "'"};
    GpuBuffer b;
    b.context = &ctx;
    b.size = size;
    VkBufferCreateInfo info = vkStruct<VkBufferCreateInfo>(VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO);
    info.size = size;
    info.usage = usage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    const VkResult created = vkCreateBuffer(ctx.device, &info, nullptr, &b.buffer);
    if (created != VK_SUCCESS)
        return Error{std::string(vkResultName(created)) + " from vkCreateBuffer for " + std::string(what) + " (" +
                     byteCount(size) + ") on device '" + ctx.info.name + "'"};
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(ctx.device, b.buffer, &req);
    const bool host = memory == MemoryUsage::HostVisible;
    Result<DeviceAllocation> alloc =
        host ? allocateDeviceMemory(ctx, req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, VK_MEMORY_PROPERTY_HOST_CACHED_BIT, what)
             : allocateDeviceMemory(ctx, req, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, what);
    if (!alloc) {
        destroyBuffer(ctx, b);
        return alloc.error();
    }
    b.memory = alloc->memory;
    VkResult r = vkBindBufferMemory(ctx.device, b.buffer, b.memory, 0);
    if (r == VK_SUCCESS && host) r = vkMapMemory(ctx.device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped);
    if (r != VK_SUCCESS) {
        destroyBuffer(ctx, b);
        return Error{std::string(vkResultName(r)) + (host ? " binding or mapping" : " binding") + " the memory of " +
                     std::string(what) + " (" + byteCount(size) + ")"};
    }
    b.hostCoherent = host && (ctx.memoryProperties.memoryTypes[alloc->memoryType].propertyFlags &
                              VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    return b;
}

void destroyBuffer(VulkanContext& ctx, GpuBuffer& b) {
    if (b.buffer) vkDestroyBuffer(ctx.device, b.buffer, nullptr);
    freeDeviceMemory(ctx, b.memory);
    b.context = nullptr; // the emptied state below then releases nothing
    b = GpuBuffer{};
}

void GpuBuffer::swap(GpuBuffer& o) noexcept {
    std::swap(buffer, o.buffer);
    std::swap(memory, o.memory);
    std::swap(size, o.size);
    std::swap(mapped, o.mapped);
    std::swap(hostCoherent, o.hostCoherent);
    std::swap(context, o.context);
}

GpuBuffer& GpuBuffer::operator=(GpuBuffer&& o) noexcept {
    GpuBuffer old(std::move(o)); // then holds what o had
    swap(old);                   // and now what this had, released at its end
    return *this;
}

GpuBuffer::~GpuBuffer() {
    if (context) destroyBuffer(*context, *this);
}

Result<GpuBuffer> createStorageBuffer(VulkanContext& ctx, const void* data, VkDeviceSize size,
                                      std::string_view what) {
    const VkDeviceSize bytes = std::max<VkDeviceSize>(size, 16);
    QUINTESS_TRY(vk::checkStorageBufferRange(ctx, bytes, what));
    Result<GpuBuffer> b = createBuffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal, what);
    if (!b) return b.error();
    if (Status s = uploadBuffer(ctx, *b, data, size); !s) {
        destroyBuffer(ctx, *b);
        return vk::uploadError(what, s.error());
    }
    return b;
}

Status uploadBuffer(VulkanContext& ctx, GpuBuffer& dst, const void* data, VkDeviceSize size,
                    VkDeviceSize offset) {
    assert(offset + size <= dst.size);
    if (size == 0) return {};
    if (dst.mapped) {
        std::memcpy(static_cast<char*>(dst.mapped) + offset, data, size_t(size));
        if (!dst.hostCoherent) {
            const VkMappedMemoryRange range = wholeRange(dst);
            QUINTESS_VK_CHECK(vkFlushMappedMemoryRanges(ctx.device, 1, &range));
        }
        return {}; // host writes are visible to later submissions (implicit host-write guarantee)
    }
    const VkDeviceSize chunk = std::min(size, kMaxStagingBytes);
    Result<GpuBuffer> staging = createBuffer(ctx, chunk, 0, MemoryUsage::HostVisible,
                                             "staging buffer of an upload of " + vk::byteCount(size));
    if (!staging) return staging.error();
    Status s;
    for (VkDeviceSize done = 0; done < size && s; done += chunk) {
        const VkDeviceSize n = std::min(chunk, size - done);
        s = uploadBuffer(ctx, *staging, static_cast<const char*>(data) + done, n, 0);
        if (s) s = submitOneShot(ctx, [&](VkCommandBuffer cmd) {
            const VkBufferCopy copy{0, offset + done, n};
            vkCmdCopyBuffer(cmd, staging->buffer, dst.buffer, 1, &copy);
            VkMemoryBarrier barrier = vkStruct<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
            barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
            barrier.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
            vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                                 0, 1, &barrier, 0, nullptr, 0, nullptr);
        });
    }
    destroyBuffer(ctx, *staging);
    return s;
}

Status readbackBuffer(VulkanContext& ctx, const GpuBuffer& src, void* data, VkDeviceSize size,
                      VkDeviceSize offset) {
    assert(offset + size <= src.size);
    if (size == 0) return {};
    if (src.mapped) {
        if (!src.hostCoherent) {
            const VkMappedMemoryRange range = wholeRange(src);
            QUINTESS_VK_CHECK(vkInvalidateMappedMemoryRanges(ctx.device, 1, &range));
        }
        std::memcpy(data, static_cast<const char*>(src.mapped) + offset, size_t(size));
        return {};
    }
    const VkDeviceSize chunk = std::min(size, kMaxStagingBytes);
    Result<GpuBuffer> staging = createBuffer(ctx, chunk, 0, MemoryUsage::HostVisible,
                                             "staging buffer of a readback of " + vk::byteCount(size));
    if (!staging) return staging.error();
    Status s;
    for (VkDeviceSize done = 0; done < size && s; done += chunk) {
        const VkDeviceSize n = std::min(chunk, size - done);
        s = submitOneShot(ctx, [&](VkCommandBuffer cmd) {
            const VkBufferCopy copy{offset + done, 0, n};
            vkCmdCopyBuffer(cmd, src.buffer, staging->buffer, 1, &copy);
            recordHostReadBarrier(cmd);
        });
        if (s) s = readbackBuffer(ctx, *staging, static_cast<char*>(data) + done, n, 0);
    }
    destroyBuffer(ctx, *staging);
    return s;
}

} // namespace quintess
