// quintess — offscreen render targets for dynamic rendering: colour (optionally multisampled and
// resolved) + depth, begin rendering on them, read the colour image back.
#pragma once

#include <cstdint>
#include <vector>

#include "quintess/vk_context.h"

namespace quintess {

/// An offscreen render target: colour (R8G8B8A8_UNORM, sampled/copyable) + depth (D32_SFLOAT),
/// for dynamic rendering. With more than one sample, drawing goes to a multisampled colour
/// image (msaaColor) and depth image of that many samples, and recordBeginRendering resolves
/// the colour into `color` (average) when the rendering ends. The images stay in the layouts
/// of createOffscreenTarget between passes. A move-only owner like GpuBuffer: its destructor
/// (or destroyOffscreenTarget, earlier) releases the images, views and memory once, through
/// the context that created it, which must outlive it; a moved-from target owns nothing.
struct OffscreenTarget {
    /// Size in pixels.
    VkExtent2D extent{};
    /// Samples per pixel of the attachments drawn into (pipelines must match).
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    /// Format of the colour images.
    VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
    /// Format of the depth image.
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    /// The single-sample colour image (what readbackColor reads) and the depth image.
    ///@{
    VkImage color = VK_NULL_HANDLE, depth = VK_NULL_HANDLE;
    ///@}
    /// Their memory.
    ///@{
    VkDeviceMemory colorMemory = VK_NULL_HANDLE, depthMemory = VK_NULL_HANDLE;
    ///@}
    /// Views of the whole images (attachments of recordBeginRendering).
    ///@{
    VkImageView colorView = VK_NULL_HANDLE, depthView = VK_NULL_HANDLE;
    ///@}
    /// samples > 1: the multisampled colour image drawn into, its memory and view;
    /// VK_NULL_HANDLE otherwise.
    ///@{
    VkImage msaaColor = VK_NULL_HANDLE;
    VkDeviceMemory msaaColorMemory = VK_NULL_HANDLE;
    VkImageView msaaColorView = VK_NULL_HANDLE;
    ///@}
    /// The context that releases it; null: owns nothing (default-constructed, moved from or
    /// destroyed).
    VulkanContext* context = nullptr;

    OffscreenTarget() = default;
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;
    /// Takes other's handles; other is left empty.
    OffscreenTarget(OffscreenTarget&& other) noexcept { swap(other); }
    /// Releases what this held, then takes other's handles.
    OffscreenTarget& operator=(OffscreenTarget&& other) noexcept;
    ~OffscreenTarget();
    /// Exchanges the two owners' handles (and contexts).
    void swap(OffscreenTarget& other) noexcept;
};

/// Creates the images; they are transitioned to COLOR_ATTACHMENT_OPTIMAL and
/// DEPTH_STENCIL_ATTACHMENT_OPTIMAL (valid without separateDepthStencilLayouts) before the call
/// returns. Errors: a side of 0 or above maxImageDimension2D, a sample count the device does not
/// support for colour and depth attachments, out of device memory (naming the image).
Result<OffscreenTarget> createOffscreenTarget(VulkanContext& ctx, uint32_t width, uint32_t height,
                                              VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);
/// Releases the target's images now (its destructor would later); idempotent: a destroyed or
/// empty target is left as it is.
void destroyOffscreenTarget(VulkanContext& ctx, OffscreenTarget& target);

/// Records vkCmdBeginRendering on the target, clearing colour to `clear` and depth to
/// `clearDepth` (0 for reverse Z), with a full-target viewport and scissor set (pipelines use
/// them as dynamic state). Multisampled: draws into msaaColor and resolves it into `color` at
/// vkCmdEndRendering.
void recordBeginRendering(VkCommandBuffer cmd, const OffscreenTarget& target,
                          const float clear[4], float clearDepth = 1.0f);
/// Reads the colour image back as tightly packed RGBA8 rows (width*height*4 bytes).
Result<std::vector<uint8_t>> readbackColor(VulkanContext& ctx, const OffscreenTarget& target);

} // namespace quintess
