// See frame_loop.h.
#include "frame_loop.h"

#include <utility>

#include "quintess/vk_check.h"
#include "quintess/vk_commands.h"

namespace quintess::viewer {

Status createFrameLoop(VulkanContext& ctx, FrameLoop& loop) {
    for (FrameSlot& s : loop.slots) {
        VkCommandPoolCreateInfo pool = vkStruct<VkCommandPoolCreateInfo>(VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO);
        pool.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
        pool.queueFamilyIndex = ctx.queueFamily;
        QUINTESS_VK_CHECK(vkCreateCommandPool(ctx.device, &pool, nullptr, &s.pool));
        VkCommandBufferAllocateInfo alloc = vkStruct<VkCommandBufferAllocateInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO);
        alloc.commandPool = s.pool;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        QUINTESS_VK_CHECK(vkAllocateCommandBuffers(ctx.device, &alloc, &s.cmd));
        VkSemaphoreCreateInfo si = vkStruct<VkSemaphoreCreateInfo>(VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO);
        QUINTESS_VK_CHECK(vkCreateSemaphore(ctx.device, &si, nullptr, &s.imageAcquired));
        VkFenceCreateInfo fi = vkStruct<VkFenceCreateInfo>(VK_STRUCTURE_TYPE_FENCE_CREATE_INFO);
        fi.flags = VK_FENCE_CREATE_SIGNALED_BIT; // the first wait on each slot returns at once
        QUINTESS_VK_CHECK(vkCreateFence(ctx.device, &fi, nullptr, &s.done));
    }
    return {};
}

void destroyFrameLoop(VulkanContext& ctx, FrameLoop& loop) {
    if (loop.capture.buffer) destroyBuffer(ctx, loop.capture);
    for (FrameSlot& s : loop.slots) {
        if (s.done) vkDestroyFence(ctx.device, s.done, nullptr);
        if (s.imageAcquired) vkDestroySemaphore(ctx.device, s.imageAcquired, nullptr);
        if (s.pool) vkDestroyCommandPool(ctx.device, s.pool, nullptr); // frees s.cmd
        s = {};
    }
}

namespace {

/// A host-visible buffer of at least `bytes` for the screenshot copy.
Status ensureCaptureBuffer(VulkanContext& ctx, FrameLoop& loop, VkDeviceSize bytes) {
    if (loop.capture.buffer && loop.capture.size < bytes) destroyBuffer(ctx, loop.capture);
    if (loop.capture.buffer) return {};
    Result<GpuBuffer> b = createBuffer(ctx, bytes, 0, MemoryUsage::HostVisible);
    if (!b) return b.error();
    loop.capture = std::move(*b);
    return {};
}

/// Dynamic rendering on swapchain image `imageIndex`: colour cleared to `background`, depth to 1,
/// viewport and scissor the whole image, then `record`.
void recordRendering(VkCommandBuffer cmd, const Swapchain& sc, uint32_t imageIndex, glm::vec3 background,
                     const std::function<void(VkCommandBuffer)>& record) {
    const VkImage image = sc.images[imageIndex];
    // The acquire semaphore is waited at COLOR_ATTACHMENT_OUTPUT, so the transition from
    // UNDEFINED hangs off that stage (the usual swapchain dependency chain).
    recordImageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                       VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, 0,
                       VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT);
    recordImageBarrier(cmd, sc.depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                       VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
                       VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                       VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
                       VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT);

    VkRenderingAttachmentInfo color = vkStruct<VkRenderingAttachmentInfo>(VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO);
    color.imageView = sc.views[imageIndex];
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.clearValue.color = {{background.r, background.g, background.b, 1.0f}};
    VkRenderingAttachmentInfo depth = vkStruct<VkRenderingAttachmentInfo>(VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO);
    depth.imageView = sc.depthView;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo rendering = vkStruct<VkRenderingInfo>(VK_STRUCTURE_TYPE_RENDERING_INFO);
    rendering.renderArea = {{0, 0}, sc.extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    rendering.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &rendering);
    const VkViewport viewport{0, 0, float(sc.extent.width), float(sc.extent.height), 0, 1};
    const VkRect2D scissor{{0, 0}, sc.extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    record(cmd);
    vkCmdEndRendering(cmd);
}

/// The finished image to PRESENT_SRC, with a copy into `capture` on the way when it is set.
void recordPresentTransition(VkCommandBuffer cmd, const Swapchain& sc, VkImage image, const GpuBuffer* capture) {
    if (!capture) {
        recordImageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                           VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0);
        return;
    }
    recordImageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {sc.extent.width, sc.extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, capture->buffer, 1, &copy);
    recordHostReadBarrier(cmd);
    // Presentation needs no destination access: the present's semaphore wait orders it.
    recordImageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                       VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_TRANSFER_BIT, 0,
                       VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0);
}

/// Submits the slot's command buffer (waiting for the acquired image, signalling the image's
/// "render finished") and presents; returns what vkQueuePresentKHR returned.
Result<VkResult> submitAndPresent(VulkanContext& ctx, Swapchain& sc, FrameSlot& slot, uint32_t imageIndex) {
    const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkSubmitInfo submit = vkStruct<VkSubmitInfo>(VK_STRUCTURE_TYPE_SUBMIT_INFO);
    submit.waitSemaphoreCount = 1;
    submit.pWaitSemaphores = &slot.imageAcquired;
    submit.pWaitDstStageMask = &waitStage;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &slot.cmd;
    submit.signalSemaphoreCount = 1;
    submit.pSignalSemaphores = &sc.renderFinished[imageIndex];
    QUINTESS_VK_CHECK(vkQueueSubmit(ctx.queue, 1, &submit, slot.done));

    VkPresentInfoKHR present = vkStruct<VkPresentInfoKHR>(VK_STRUCTURE_TYPE_PRESENT_INFO_KHR);
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &sc.renderFinished[imageIndex];
    present.swapchainCount = 1;
    present.pSwapchains = &sc.swapchain;
    present.pImageIndices = &imageIndex;
    return vkQueuePresentKHR(ctx.queue, &present);
}

/// After the slot's fence: the captured pixels as RGBA8, alpha 255.
Status readCapture(VulkanContext& ctx, const Swapchain& sc, const FrameLoop& loop, const FrameSlot& slot,
                   Image& capture) {
    QUINTESS_VK_CHECK(vkWaitForFences(ctx.device, 1, &slot.done, VK_TRUE, UINT64_MAX));
    const VkDeviceSize bytes = VkDeviceSize(sc.extent.width) * sc.extent.height * 4;
    capture.width = sc.extent.width;
    capture.height = sc.extent.height;
    capture.rgba.resize(size_t(bytes));
    QUINTESS_TRY(readbackBuffer(ctx, loop.capture, capture.rgba.data(), bytes));
    for (size_t i = 0; i < capture.rgba.size(); i += 4) {
        if (sc.bgra) std::swap(capture.rgba[i], capture.rgba[i + 2]);
        capture.rgba[i + 3] = 255;
    }
    return {};
}

} // namespace

Result<FrameOutcome> drawFrame(VulkanContext& ctx, Swapchain& sc, FrameLoop& loop, glm::vec3 background,
                               const std::function<void(VkCommandBuffer)>& record, Image* capture,
                               const std::function<Status(VkCommandBuffer)>& beforeRendering) {
    FrameSlot& slot = loop.slots[loop.current];
    QUINTESS_VK_CHECK(vkWaitForFences(ctx.device, 1, &slot.done, VK_TRUE, UINT64_MAX));

    uint32_t imageIndex = 0;
    const VkResult acquired =
        vkAcquireNextImageKHR(ctx.device, sc.swapchain, UINT64_MAX, slot.imageAcquired, VK_NULL_HANDLE, &imageIndex);
    // OUT_OF_DATE: nothing was acquired, the semaphore stays unsignalled and the fence signalled.
    if (acquired == VK_ERROR_OUT_OF_DATE_KHR) return FrameOutcome::SwapchainStale;
    if (acquired != VK_SUCCESS && acquired != VK_SUBOPTIMAL_KHR)
        return vkError(acquired, "vkAcquireNextImageKHR", __FILE__, __LINE__);
    QUINTESS_VK_CHECK(vkResetFences(ctx.device, 1, &slot.done));
    if (capture) {
        if (!sc.canCopy) return Error{"screenshot: the swapchain images cannot be copied"};
        QUINTESS_TRY(ensureCaptureBuffer(ctx, loop, VkDeviceSize(sc.extent.width) * sc.extent.height * 4));
    }

    QUINTESS_VK_CHECK(vkResetCommandPool(ctx.device, slot.pool, 0));
    VkCommandBufferBeginInfo begin = vkStruct<VkCommandBufferBeginInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO);
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    QUINTESS_VK_CHECK(vkBeginCommandBuffer(slot.cmd, &begin));
    if (beforeRendering)
        if (Status s = beforeRendering(slot.cmd); !s) {
            vkEndCommandBuffer(slot.cmd); // not submitted; the pool is reset on the slot's next use
            return s.error();
        }
    recordRendering(slot.cmd, sc, imageIndex, background, record);
    recordPresentTransition(slot.cmd, sc, sc.images[imageIndex], capture ? &loop.capture : nullptr);
    QUINTESS_VK_CHECK(vkEndCommandBuffer(slot.cmd));

    Result<VkResult> presented = submitAndPresent(ctx, sc, slot, imageIndex);
    if (!presented) return presented.error();
    loop.current = (loop.current + 1) % kFramesInFlight;
    if (capture) QUINTESS_TRY(readCapture(ctx, sc, loop, slot, *capture));
    if (*presented == VK_ERROR_OUT_OF_DATE_KHR || *presented == VK_SUBOPTIMAL_KHR || acquired == VK_SUBOPTIMAL_KHR)
        return FrameOutcome::SwapchainStale;
    if (*presented != VK_SUCCESS) return vkError(*presented, "vkQueuePresentKHR", __FILE__, __LINE__);
    return FrameOutcome::Presented;
}

} // namespace quintess::viewer
