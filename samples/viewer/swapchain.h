// The swapchain and what is sized with it: one image view and one "render finished" semaphore
// per swapchain image (a present may still wait on an image's semaphore while another frame is
// recorded, so they cannot be per frame in flight), and the depth attachment.
//
// Images are created with TRANSFER_SRC so that --screenshot can copy the presented image.
// Recreated (createSwapchain with the old one) on VK_ERROR_OUT_OF_DATE_KHR, VK_SUBOPTIMAL_KHR
// and framebuffer resizes; the frame loop waits for the device to be idle first.
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

#include "quintess/status.h"
#include "quintess/vk_context.h"

namespace quintess::viewer {

struct Swapchain {
    VkSwapchainKHR swapchain = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{0, 0};
    VkPresentModeKHR presentMode = VK_PRESENT_MODE_FIFO_KHR;
    std::vector<VkImage> images;
    std::vector<VkImageView> views;
    std::vector<VkSemaphore> renderFinished; ///< per image
    bool canCopy = false;  ///< images have TRANSFER_SRC (screenshots)
    bool bgra = false;     ///< B8G8R8A8 memory order: screenshots swap R and B

    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    VkImage depth = VK_NULL_HANDLE;
    VkDeviceMemory depthMemory = VK_NULL_HANDLE;
    VkImageView depthView = VK_NULL_HANDLE;
};

struct SwapchainOptions {
    VkExtent2D extent{800, 600}; ///< used when the surface leaves the size to the swapchain
    bool vsync = true;           ///< FIFO; otherwise MAILBOX, then IMMEDIATE, when offered
    bool needCopy = false;       ///< TRANSFER_SRC is required (an error when unsupported)
};

/// Creates `sc` for `surface`; `sc` may hold the previous swapchain, which is passed as
/// oldSwapchain and then destroyed (with its views, semaphores and depth image). Prefers an
/// 8-bit UNORM format (B8G8R8A8, then R8G8B8A8) so images match `quintess render` byte for byte.
Status createSwapchain(VulkanContext& ctx, VkSurfaceKHR surface,
                                 const SwapchainOptions& options, Swapchain& sc);
void destroySwapchain(VulkanContext& ctx, Swapchain& sc);

const char* presentModeName(VkPresentModeKHR mode);

} // namespace quintess::viewer
