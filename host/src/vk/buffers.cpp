// Buffers and their memory; upload and readback (vk_resources.h).
//
// Readback follows the order Sascha Willems' computeheadless uses: barrier (writes -> host
// read) recorded by the producer, fence wait, then vkInvalidateMappedMemoryRanges on memory
// that is not HOST_COHERENT, then memcpy.
#include <cstring>

#include "quintess/vk_resources.h"
#include "vk_check.h"

namespace quintess {
namespace {

Result<uint32_t> findMemoryType(const VulkanContext& ctx, uint32_t typeBits,
                                VkMemoryPropertyFlags want, VkMemoryPropertyFlags prefer) {
    const VkPhysicalDeviceMemoryProperties& m = ctx.memoryProperties;
    for (int pass = 0; pass < 2; ++pass) {
        const VkMemoryPropertyFlags need = pass == 0 ? want | prefer : want;
        for (uint32_t i = 0; i < m.memoryTypeCount; ++i)
            if ((typeBits & (1u << i)) && (m.memoryTypes[i].propertyFlags & need) == need) return i;
    }
    return Error{"no Vulkan memory type with flags " + std::to_string(want) + " on '" +
                 ctx.info.name + "'"};
}

VkMappedMemoryRange wholeRange(const GpuBuffer& b) {
    VkMappedMemoryRange r = detail::vkStruct<VkMappedMemoryRange>(VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE);
    r.memory = b.memory;
    r.offset = 0;
    r.size = VK_WHOLE_SIZE;
    return r;
}

} // namespace

Result<GpuBuffer> createBuffer(VulkanContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                               MemoryUsage memory) {
    GpuBuffer b;
    b.size = size;
    VkBufferCreateInfo info = detail::vkStruct<VkBufferCreateInfo>(VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO);
    info.size = size;
    info.usage = usage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    QT_VK_CHECK(vkCreateBuffer(ctx.device, &info, nullptr, &b.buffer));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(ctx.device, b.buffer, &req);
    const bool host = memory == MemoryUsage::HostVisible;
    Result<uint32_t> type = host ? findMemoryType(ctx, req.memoryTypeBits,
                                                  VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT,
                                                  VK_MEMORY_PROPERTY_HOST_CACHED_BIT)
                                 : findMemoryType(ctx, req.memoryTypeBits, 0,
                                                  VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (!type) {
        destroyBuffer(ctx, b);
        return type.error();
    }
    VkMemoryAllocateInfo alloc = detail::vkStruct<VkMemoryAllocateInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO);
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = *type;
    VkResult r = vkAllocateMemory(ctx.device, &alloc, nullptr, &b.memory);
    if (r == VK_SUCCESS) r = vkBindBufferMemory(ctx.device, b.buffer, b.memory, 0);
    if (r == VK_SUCCESS && host) r = vkMapMemory(ctx.device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped);
    if (r != VK_SUCCESS) {
        destroyBuffer(ctx, b);
        QT_VK_CHECK(r);
    }
    b.hostCoherent = host && (ctx.memoryProperties.memoryTypes[*type].propertyFlags &
                              VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    return b;
}

void destroyBuffer(VulkanContext& ctx, GpuBuffer& b) {
    if (b.buffer) vkDestroyBuffer(ctx.device, b.buffer, nullptr);
    if (b.memory) vkFreeMemory(ctx.device, b.memory, nullptr); // unmaps implicitly
    b = GpuBuffer{};
}

void recordHostReadBarrier(VkCommandBuffer cmd) {
    VkMemoryBarrier barrier = detail::vkStruct<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
    barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                         VK_PIPELINE_STAGE_HOST_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &barrier,
                         0, nullptr, 0, nullptr);
}

Status uploadBuffer(VulkanContext& ctx, GpuBuffer& dst, const void* data, VkDeviceSize size,
                    VkDeviceSize offset) {
    assert(offset + size <= dst.size);
    if (size == 0) return {};
    if (dst.mapped) {
        std::memcpy(static_cast<char*>(dst.mapped) + offset, data, size_t(size));
        if (!dst.hostCoherent) {
            const VkMappedMemoryRange range = wholeRange(dst);
            QT_VK_CHECK(vkFlushMappedMemoryRanges(ctx.device, 1, &range));
        }
        return {}; // host writes are visible to later submissions (implicit host-write guarantee)
    }
    Result<GpuBuffer> staging = createBuffer(ctx, size, 0, MemoryUsage::HostVisible);
    if (!staging) return staging.error();
    Status s = uploadBuffer(ctx, *staging, data, size, 0);
    if (s) s = submitOneShot(ctx, [&](VkCommandBuffer cmd) {
        const VkBufferCopy copy{0, offset, size};
        vkCmdCopyBuffer(cmd, staging->buffer, dst.buffer, 1, &copy);
        VkMemoryBarrier barrier = detail::vkStruct<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
        barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        barrier.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                             0, 1, &barrier, 0, nullptr, 0, nullptr);
    });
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
            QT_VK_CHECK(vkInvalidateMappedMemoryRanges(ctx.device, 1, &range));
        }
        std::memcpy(data, static_cast<const char*>(src.mapped) + offset, size_t(size));
        return {};
    }
    Result<GpuBuffer> staging = createBuffer(ctx, size, 0, MemoryUsage::HostVisible);
    if (!staging) return staging.error();
    Status s = submitOneShot(ctx, [&](VkCommandBuffer cmd) {
        const VkBufferCopy copy{offset, 0, size};
        vkCmdCopyBuffer(cmd, src.buffer, staging->buffer, 1, &copy);
        recordHostReadBarrier(cmd);
    });
    if (s) s = readbackBuffer(ctx, *staging, data, size, 0);
    destroyBuffer(ctx, *staging);
    return s;
}

} // namespace quintess
