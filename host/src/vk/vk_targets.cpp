// Offscreen colour + depth targets for dynamic rendering, and colour readback (vk_targets.h).
#include <cstring>
#include <string>
#include <utility>

#include "quintess/vk_targets.h"
#include "quintess/vk_buffers.h"
#include "quintess/vk_commands.h"
#include "vk_internal.h"

namespace quintess {
namespace vk {

Status createImage(VulkanContext& ctx, VkFormat format, VkExtent2D extent, VkSampleCountFlagBits samples,
                   VkImageUsageFlags usage, VkImageAspectFlags aspect, VkImage& image,
                   VkDeviceMemory& memory, VkImageView& view, const std::string& what) {
    VkImageCreateInfo info = vkStruct<VkImageCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO);
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {extent.width, extent.height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = samples;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    QUINTESS_VK_CHECK(vkCreateImage(ctx.device, &info, nullptr, &image));
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(ctx.device, image, &req);
    Result<DeviceAllocation> alloc = allocateDeviceMemory(ctx, req, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, what);
    if (!alloc) return alloc.error(); // the caller destroys the image
    memory = alloc->memory;
    QUINTESS_VK_CHECK(vkBindImageMemory(ctx.device, image, memory, 0));
    VkImageViewCreateInfo viewInfo = vkStruct<VkImageViewCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO);
    viewInfo.image = image;
    viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = format;
    viewInfo.subresourceRange = {aspect, 0, 1, 0, 1};
    QUINTESS_VK_CHECK(vkCreateImageView(ctx.device, &viewInfo, nullptr, &view));
    return {};
}

} // namespace vk

namespace {

// The attachments' sample counts the device supports for both colour and depth.
bool supportsSamples(const VulkanContext& ctx, VkSampleCountFlagBits samples) {
    const VkSampleCountFlags both =
        ctx.info.limits.framebufferColorSampleCounts & ctx.info.limits.framebufferDepthSampleCounts;
    return (both & samples) == samples && (samples & (samples - 1)) == 0;
}

Status createTargetImages(VulkanContext& ctx, OffscreenTarget& t) {
    const std::string size = "(" + std::to_string(t.extent.width) + "x" + std::to_string(t.extent.height);
    const std::string samples = t.samples > 1 ? ", " + std::to_string(int(t.samples)) + " samples)" : ")";
    QUINTESS_TRY(vk::createImage(ctx, t.colorFormat, t.extent, VK_SAMPLE_COUNT_1_BIT,
                           VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                               VK_IMAGE_USAGE_SAMPLED_BIT,
                           VK_IMAGE_ASPECT_COLOR_BIT, t.color, t.colorMemory, t.colorView,
                           "offscreen colour image " + size + ")"));
    if (t.samples > 1)
        QUINTESS_TRY(vk::createImage(ctx, t.colorFormat, t.extent, t.samples, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                               VK_IMAGE_ASPECT_COLOR_BIT, t.msaaColor, t.msaaColorMemory, t.msaaColorView,
                               "offscreen multisampled colour image " + size + samples));
    return vk::createImage(ctx, t.depthFormat, t.extent, t.samples, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                           VK_IMAGE_ASPECT_DEPTH_BIT, t.depth, t.depthMemory, t.depthView,
                           "offscreen depth image " + size + samples);
}

void recordColorAttachmentLayout(VkCommandBuffer cmd, VkImage image) {
    recordImageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                       VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0,
                       VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT);
}

} // namespace

Result<OffscreenTarget> createOffscreenTarget(VulkanContext& ctx, uint32_t width, uint32_t height,
                                              VkSampleCountFlagBits samples) {
    const uint32_t maxSize = ctx.info.limits.maxImageDimension2D;
    if (width == 0 || height == 0 || width > maxSize || height > maxSize)
        return Error{"offscreen target " + std::to_string(width) + "x" + std::to_string(height) +
                     ": each side must be 1.." + std::to_string(maxSize) + " (maxImageDimension2D of device '" +
                     ctx.info.name + "')"};
    if (!supportsSamples(ctx, samples))
        return Error{"offscreen target: " + std::to_string(int(samples)) +
                     " samples per pixel are not supported for colour and depth attachments by device '" +
                     ctx.info.name + "'"};
    OffscreenTarget t;
    t.context = &ctx;
    t.extent = {width, height};
    t.samples = samples;
    Status s = createTargetImages(ctx, t);
    if (s) s = submitOneShot(ctx, [&](VkCommandBuffer cmd) {
        recordColorAttachmentLayout(cmd, t.color);
        if (t.msaaColor) recordColorAttachmentLayout(cmd, t.msaaColor);
        recordImageBarrier(cmd, t.depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                           VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0,
                           VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
                           VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
    });
    if (!s) {
        destroyOffscreenTarget(ctx, t);
        return s.error();
    }
    return t;
}

void destroyOffscreenTarget(VulkanContext& ctx, OffscreenTarget& t) {
    for (VkImageView view : {t.colorView, t.msaaColorView, t.depthView})
        if (view) vkDestroyImageView(ctx.device, view, nullptr);
    for (VkImage image : {t.color, t.msaaColor, t.depth})
        if (image) vkDestroyImage(ctx.device, image, nullptr);
    for (VkDeviceMemory memory : {t.colorMemory, t.msaaColorMemory, t.depthMemory}) freeDeviceMemory(ctx, memory);
    t.context = nullptr; // the emptied state below then releases nothing
    t = OffscreenTarget{};
}

void OffscreenTarget::swap(OffscreenTarget& o) noexcept {
    std::swap(extent, o.extent);
    std::swap(samples, o.samples);
    std::swap(colorFormat, o.colorFormat);
    std::swap(depthFormat, o.depthFormat);
    std::swap(color, o.color);
    std::swap(depth, o.depth);
    std::swap(colorMemory, o.colorMemory);
    std::swap(depthMemory, o.depthMemory);
    std::swap(colorView, o.colorView);
    std::swap(depthView, o.depthView);
    std::swap(msaaColor, o.msaaColor);
    std::swap(msaaColorMemory, o.msaaColorMemory);
    std::swap(msaaColorView, o.msaaColorView);
    std::swap(context, o.context);
}

OffscreenTarget& OffscreenTarget::operator=(OffscreenTarget&& o) noexcept {
    OffscreenTarget old(std::move(o)); // then holds what o had
    swap(old);                         // and now what this had, released at its end
    return *this;
}

OffscreenTarget::~OffscreenTarget() {
    if (context) destroyOffscreenTarget(*context, *this);
}

void recordBeginRendering(VkCommandBuffer cmd, const OffscreenTarget& t, const float clear[4], float clearDepth) {
    VkRenderingAttachmentInfo color = vkStruct<VkRenderingAttachmentInfo>(VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO);
    color.imageView = t.colorView;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    if (t.msaaColorView) {
        // Only the resolved image is kept.
        color.imageView = t.msaaColorView;
        color.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        color.resolveImageView = t.colorView;
        color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    std::memcpy(color.clearValue.color.float32, clear, 4 * sizeof(float));
    VkRenderingAttachmentInfo depth = vkStruct<VkRenderingAttachmentInfo>(VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO);
    depth.imageView = t.depthView;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil = {clearDepth, 0};
    VkRenderingInfo info = vkStruct<VkRenderingInfo>(VK_STRUCTURE_TYPE_RENDERING_INFO);
    info.renderArea = {{0, 0}, t.extent};
    info.layerCount = 1;
    info.colorAttachmentCount = 1;
    info.pColorAttachments = &color;
    info.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &info);
    const VkViewport viewport{0, 0, float(t.extent.width), float(t.extent.height), 0, 1};
    const VkRect2D scissor{{0, 0}, t.extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

Result<std::vector<uint8_t>> readbackColor(VulkanContext& ctx, const OffscreenTarget& t) {
    const VkDeviceSize bytes = VkDeviceSize(t.extent.width) * t.extent.height * 4;
    Result<GpuBuffer> staging = createBuffer(ctx, bytes, 0, MemoryUsage::HostVisible,
                                             "readback buffer of a " + std::to_string(t.extent.width) + "x" +
                                                 std::to_string(t.extent.height) + " colour image");
    if (!staging) return staging.error();
    Status s = submitOneShot(ctx, [&](VkCommandBuffer cmd) {
        recordImageBarrier(cmd, t.color, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                           VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                           VK_ACCESS_TRANSFER_READ_BIT);
        VkBufferImageCopy copy{};
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        copy.imageExtent = {t.extent.width, t.extent.height, 1};
        vkCmdCopyImageToBuffer(cmd, t.color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging->buffer, 1, &copy);
        recordImageBarrier(cmd, t.color, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                           VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT);
        recordHostReadBarrier(cmd);
    });
    std::vector<uint8_t> pixels(static_cast<size_t>(bytes));
    if (s) s = readbackBuffer(ctx, *staging, pixels.data(), bytes);
    destroyBuffer(ctx, *staging);
    if (!s) return s.error();
    return pixels;
}

} // namespace quintess
