// One-shot command submission with a fence (vk_resources.h).
#include "quintess/vk_resources.h"
#include "vk_check.h"

namespace quintess {

Status submitOneShot(VulkanContext& ctx, const std::function<void(VkCommandBuffer)>& record) {
    VkCommandBufferAllocateInfo alloc = detail::vkStruct<VkCommandBufferAllocateInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO);
    alloc.commandPool = ctx.commandPool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    QT_VK_CHECK(vkAllocateCommandBuffers(ctx.device, &alloc, &cmd));
    VkFence fence = VK_NULL_HANDLE;
    auto cleanup = [&] {
        if (fence) vkDestroyFence(ctx.device, fence, nullptr);
        vkFreeCommandBuffers(ctx.device, ctx.commandPool, 1, &cmd);
    };
    auto run = [&]() -> Status {
        VkCommandBufferBeginInfo begin = detail::vkStruct<VkCommandBufferBeginInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO);
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        QT_VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
        record(cmd);
        QT_VK_CHECK(vkEndCommandBuffer(cmd));
        VkFenceCreateInfo fenceInfo = detail::vkStruct<VkFenceCreateInfo>(VK_STRUCTURE_TYPE_FENCE_CREATE_INFO);
        QT_VK_CHECK(vkCreateFence(ctx.device, &fenceInfo, nullptr, &fence));
        VkSubmitInfo submit = detail::vkStruct<VkSubmitInfo>(VK_STRUCTURE_TYPE_SUBMIT_INFO);
        submit.commandBufferCount = 1;
        submit.pCommandBuffers = &cmd;
        QT_VK_CHECK(vkQueueSubmit(ctx.queue, 1, &submit, fence));
        QT_VK_CHECK(vkWaitForFences(ctx.device, 1, &fence, VK_TRUE, UINT64_MAX));
        return {};
    };
    Status s = run();
    cleanup();
    return s;
}

} // namespace quintess
