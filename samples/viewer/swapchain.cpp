// See swapchain.h.
#include "swapchain.h"

#include <algorithm>

#include "quintess/vk_check.h"

namespace quintess::viewer {
namespace {

VkSurfaceFormatKHR chooseFormat(const std::vector<VkSurfaceFormatKHR>& formats) {
    for (VkFormat want : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM})
        for (const VkSurfaceFormatKHR& f : formats)
            if (f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return f;
    return formats.front();
}

VkPresentModeKHR choosePresentMode(const std::vector<VkPresentModeKHR>& modes, bool vsync) {
    if (!vsync)
        for (VkPresentModeKHR want : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
            if (std::find(modes.begin(), modes.end(), want) != modes.end()) return want;
    return VK_PRESENT_MODE_FIFO_KHR; // always supported
}

Status createDepth(VulkanContext& ctx, Swapchain& sc) {
    VkImageCreateInfo info = vkStruct<VkImageCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO);
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = sc.depthFormat;
    info.extent = {sc.extent.width, sc.extent.height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    QUINTESS_VK_CHECK(vkCreateImage(ctx.device, &info, nullptr, &sc.depth));
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(ctx.device, sc.depth, &req);
    uint32_t type = UINT32_MAX;
    for (uint32_t i = 0; i < ctx.memoryProperties.memoryTypeCount && type == UINT32_MAX; ++i)
        if ((req.memoryTypeBits & (1u << i)) &&
            (ctx.memoryProperties.memoryTypes[i].propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT))
            type = i;
    if (type == UINT32_MAX) return Error{"no device-local memory type for the depth image"};
    VkMemoryAllocateInfo alloc = vkStruct<VkMemoryAllocateInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO);
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = type;
    QUINTESS_VK_CHECK(vkAllocateMemory(ctx.device, &alloc, nullptr, &sc.depthMemory));
    QUINTESS_VK_CHECK(vkBindImageMemory(ctx.device, sc.depth, sc.depthMemory, 0));
    VkImageViewCreateInfo view = vkStruct<VkImageViewCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO);
    view.image = sc.depth;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = sc.depthFormat;
    view.subresourceRange = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
    QUINTESS_VK_CHECK(vkCreateImageView(ctx.device, &view, nullptr, &sc.depthView));
    return {};
}

/// Everything but the VkSwapchainKHR itself.
void destroyAttachments(VulkanContext& ctx, Swapchain& sc) {
    for (VkImageView v : sc.views) vkDestroyImageView(ctx.device, v, nullptr);
    for (VkSemaphore s : sc.renderFinished) vkDestroySemaphore(ctx.device, s, nullptr);
    sc.views.clear();
    sc.renderFinished.clear();
    sc.images.clear();
    if (sc.depthView) vkDestroyImageView(ctx.device, sc.depthView, nullptr);
    if (sc.depth) vkDestroyImage(ctx.device, sc.depth, nullptr);
    if (sc.depthMemory) vkFreeMemory(ctx.device, sc.depthMemory, nullptr);
    sc.depthView = VK_NULL_HANDLE;
    sc.depth = VK_NULL_HANDLE;
    sc.depthMemory = VK_NULL_HANDLE;
}

} // namespace

Status createSwapchain(VulkanContext& ctx, VkSurfaceKHR surface, const SwapchainOptions& o, Swapchain& sc) {
    VkBool32 presentable = VK_FALSE;
    QUINTESS_VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physicalDevice, ctx.queueFamily, surface, &presentable));
    if (!presentable)
        return Error{"no presentable surface: queue family " + std::to_string(ctx.queueFamily) + " of '" +
                     ctx.info.name + "' cannot present to this window"};
    VkSurfaceCapabilitiesKHR caps;
    QUINTESS_VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx.physicalDevice, surface, &caps));
    uint32_t n = 0;
    QUINTESS_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice, surface, &n, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(n);
    QUINTESS_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice, surface, &n, formats.data()));
    if (formats.empty()) return Error{"no presentable surface: the surface offers no formats"};
    QUINTESS_VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(ctx.physicalDevice, surface, &n, nullptr));
    std::vector<VkPresentModeKHR> modes(n);
    QUINTESS_VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(ctx.physicalDevice, surface, &n, modes.data()));

    const VkSurfaceFormatKHR format = chooseFormat(formats);
    VkExtent2D extent = caps.currentExtent;
    if (extent.width == UINT32_MAX) { // the surface takes the swapchain's size
        extent.width = std::clamp(o.extent.width, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent.height = std::clamp(o.extent.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    const bool canCopy = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;
    if (o.needCopy && !canCopy)
        return Error{"the surface's images cannot be copied (no VK_IMAGE_USAGE_TRANSFER_SRC_BIT): no screenshot"};
    uint32_t imageCount = std::max(caps.minImageCount + 1, 3u);
    if (caps.maxImageCount > 0) imageCount = std::min(imageCount, caps.maxImageCount);

    VkSwapchainCreateInfoKHR info = vkStruct<VkSwapchainCreateInfoKHR>(VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR);
    info.surface = surface;
    info.minImageCount = imageCount;
    info.imageFormat = format.format;
    info.imageColorSpace = format.colorSpace;
    info.imageExtent = extent;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (canCopy ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = (caps.supportedTransforms & VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR)
                            ? VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR
                            : caps.currentTransform;
    info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                              ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                              : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
    info.presentMode = choosePresentMode(modes, o.vsync);
    info.clipped = VK_TRUE;
    info.oldSwapchain = sc.swapchain;
    VkSwapchainKHR created = VK_NULL_HANDLE;
    QUINTESS_VK_CHECK(vkCreateSwapchainKHR(ctx.device, &info, nullptr, &created));
    // The old swapchain (retired by the create above) and its attachments go now: the caller
    // has waited for the device to be idle.
    destroySwapchain(ctx, sc);
    sc.swapchain = created;
    sc.format = format.format;
    sc.extent = extent;
    sc.presentMode = info.presentMode;
    sc.canCopy = canCopy;
    sc.bgra = format.format == VK_FORMAT_B8G8R8A8_UNORM || format.format == VK_FORMAT_B8G8R8A8_SRGB;

    QUINTESS_VK_CHECK(vkGetSwapchainImagesKHR(ctx.device, sc.swapchain, &n, nullptr));
    sc.images.resize(n);
    QUINTESS_VK_CHECK(vkGetSwapchainImagesKHR(ctx.device, sc.swapchain, &n, sc.images.data()));
    for (VkImage image : sc.images) {
        VkImageViewCreateInfo view = vkStruct<VkImageViewCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO);
        view.image = image;
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = sc.format;
        view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView v = VK_NULL_HANDLE;
        QUINTESS_VK_CHECK(vkCreateImageView(ctx.device, &view, nullptr, &v));
        sc.views.push_back(v);
        VkSemaphoreCreateInfo si = vkStruct<VkSemaphoreCreateInfo>(VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO);
        VkSemaphore s = VK_NULL_HANDLE;
        QUINTESS_VK_CHECK(vkCreateSemaphore(ctx.device, &si, nullptr, &s));
        sc.renderFinished.push_back(s);
    }
    return createDepth(ctx, sc);
}

void destroySwapchain(VulkanContext& ctx, Swapchain& sc) {
    destroyAttachments(ctx, sc);
    if (sc.swapchain) vkDestroySwapchainKHR(ctx.device, sc.swapchain, nullptr);
    sc.swapchain = VK_NULL_HANDLE;
}

const char* presentModeName(VkPresentModeKHR mode) {
    switch (mode) {
    case VK_PRESENT_MODE_FIFO_KHR: return "FIFO (vsync)";
    case VK_PRESENT_MODE_MAILBOX_KHR: return "MAILBOX";
    case VK_PRESENT_MODE_IMMEDIATE_KHR: return "IMMEDIATE";
    case VK_PRESENT_MODE_FIFO_RELAXED_KHR: return "FIFO_RELAXED";
    default: return "other";
    }
}

} // namespace quintess::viewer
