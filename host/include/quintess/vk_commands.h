// quintess — recording and submitting Vulkan commands: one-shot submissions that wait for
// their fence, and the barriers quintess records (host readback, image layout transitions).
#pragma once

#include <functional>

#include "quintess/vk_context.h"

namespace quintess {

/// Records `record` into a fresh primary command buffer of VulkanContext::commandPool, submits
/// it with a fence and waits.
Status submitOneShot(VulkanContext& ctx, const std::function<void(VkCommandBuffer)>& record);

/// Records the barrier that makes shader and transfer writes visible to host reads and to
/// transfers (what readbackBuffer needs after a dispatch or draw).
void recordHostReadBarrier(VkCommandBuffer cmd);

/// Records one global memory barrier (vkCmdPipelineBarrier with one VkMemoryBarrier, no buffer
/// or image barriers, no dependency flags): the writes of `srcAccess` in `srcStages` recorded
/// before it become visible to the accesses `dstAccess` in `dstStages` recorded after it, in the
/// same queue. `srcAccess` 0 orders execution only (a write after earlier reads).
void recordMemoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags srcStages, VkAccessFlags srcAccess,
                         VkPipelineStageFlags dstStages, VkAccessFlags dstAccess);

/// Records one layout transition of mip level 0, array layer 0 of `image` (aspect `aspect`),
/// from `from` to `to`, with the given source and destination stages and accesses.
void recordImageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                        VkImageLayout to, VkPipelineStageFlags srcStage, VkAccessFlags srcAccess,
                        VkPipelineStageFlags dstStage, VkAccessFlags dstAccess);

/// A pool of `count` timestamp queries on the context's queue, or VK_NULL_HANDLE where that
/// queue family has no timestamps (timestampValidBits 0): timing is then simply unavailable.
/// Ticks are VulkanDeviceInfo::limits.timestampPeriod nanoseconds. The caller destroys it.
Result<VkQueryPool> createTimestampQueryPool(VulkanContext& ctx, uint32_t count);

} // namespace quintess
