// Per-frame resources and one frame: wait for the frame slot's fence, acquire a swapchain
// image, record (clear, the caller's draw, optional copy of the finished image for a
// screenshot), submit, present.
//
// Two frames in flight: each slot owns a command pool + buffer, an "image acquired" semaphore
// and a fence; the "render finished" semaphores belong to the swapchain images (swapchain.h).
// The depth attachment is shared by both slots: each frame's first barrier orders its depth
// writes after the previous frame's (same queue, submission order).
#pragma once

#include <cstdint>
#include <functional>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "quintess/image.h"
#include "quintess/status.h"
#include "quintess/vk_resources.h"
#include "quintess/vk_context.h"
#include "swapchain.h"

namespace quintess::viewer {

constexpr uint32_t kFramesInFlight = 2;

struct FrameSlot {
    VkCommandPool pool = VK_NULL_HANDLE;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkSemaphore imageAcquired = VK_NULL_HANDLE;
    VkFence done = VK_NULL_HANDLE;
};

struct FrameLoop {
    FrameSlot slots[kFramesInFlight];
    uint32_t current = 0;
    GpuBuffer capture; ///< host-visible copy of the last captured image
};

Status createFrameLoop(VulkanContext& ctx, FrameLoop& loop);
void destroyFrameLoop(VulkanContext& ctx, FrameLoop& loop);

/// What drawFrame found out about the swapchain.
enum class FrameOutcome {
    Presented,
    SwapchainStale, ///< OUT_OF_DATE or SUBOPTIMAL: recreate before the next frame
};

/// Draws one frame: `record` is called inside dynamic rendering on the acquired image (cleared
/// to `background`, depth cleared to 1, viewport and scissor set to the whole image). With
/// `capture`, the finished image is also copied out and returned as RGBA8 (alpha 255) after
/// the frame's fence: exactly the pixels handed to vkQueuePresentKHR. `beforeRendering`, when
/// set, is recorded first, outside the rendering scope (compute passes the draw reads, such as
/// an animated mesh's construction), after the slot's fence: the slot's earlier frame is done.
Result<FrameOutcome> drawFrame(VulkanContext& ctx, Swapchain& sc, FrameLoop& loop,
                                         glm::vec3 background,
                                         const std::function<void(VkCommandBuffer)>& record,
                                         Image* capture = nullptr,
                                         const std::function<Status(VkCommandBuffer)>& beforeRendering = {});

} // namespace quintess::viewer
