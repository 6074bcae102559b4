// Headless rendering to an Image: colour (+ MSAA colour resolved into it) and depth images,
// one submission (clear, draw, resolve, copy), readback, legend.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "render_internal.h"
#include "vk/vk_check.h"
#include "vk/vk_internal.h"

namespace quintess {
namespace {

struct Attachment {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
};

Status createAttachment(VulkanContext& ctx, VkFormat format, VkExtent2D extent, VkSampleCountFlagBits samples,
                        VkImageUsageFlags usage, VkImageAspectFlags aspect, Attachment& a, const char* what) {
    return detail::createImage(ctx, format, extent, samples, usage, aspect, a.image, a.memory, a.view,
                               std::string("render target ") + what + " (" + std::to_string(extent.width) +
                                   "x" + std::to_string(extent.height) + ", " +
                                   std::to_string(int(samples)) + " samples)");
}

void destroyAttachment(VulkanContext& ctx, Attachment& a) {
    if (a.view) vkDestroyImageView(ctx.device, a.view, nullptr);
    if (a.image) vkDestroyImage(ctx.device, a.image, nullptr);
    freeDeviceMemory(ctx, a.memory);
    a = {};
}

Status checkOptions(const VulkanContext& ctx, const RenderOptions& o) {
    if (o.width == 0 || o.height == 0 || o.width > 16384 || o.height > 16384)
        return Error{"image size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                     " is out of range (1..16384 per side)"};
    if (!(o.fovDegrees > 0.0 && o.fovDegrees < 180.0)) return Error{"field of view must be in (0, 180) degrees"};
    if (!std::isfinite(o.yawDegrees) || !std::isfinite(o.pitchDegrees) || !std::isfinite(o.distance))
        return Error{"camera angles and distance must be finite"};
    if (!(o.level >= 0.0f && o.level <= 64.0f)) return Error{"tessellation level must be in [1, 64]"};
    if (o.level <= 0.0f && !(o.adaptivePixels > 0.0f && std::isfinite(o.adaptivePixels)))
        return Error{"adaptive pixel size must be positive"};
    const VkSampleCountFlags supported =
        ctx.info.limits.framebufferColorSampleCounts & ctx.info.limits.framebufferDepthSampleCounts;
    const bool power = o.msaa >= 1 && o.msaa <= 64 && (o.msaa & (o.msaa - 1)) == 0;
    if (!power || !(supported & o.msaa)) {
        std::string list;
        for (uint32_t s = 1; s <= 64; s *= 2)
            if (supported & s) list += (list.empty() ? "" : ", ") + std::to_string(s);
        return Error{"MSAA " + std::to_string(o.msaa) + " is not supported by '" + ctx.info.name +
                     "' (supported: " + list + ")"};
    }
    return {};
}

} // namespace

Result<Image> renderPatchesToImage(VulkanContext& ctx, const PatchTable& table, const RenderOptions& o,
                                   RenderStats* stats) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    QT_TRY(checkOptions(ctx, o));
    PatchRendererDesc desc;
    desc.samples = VkSampleCountFlagBits(o.msaa);
    desc.wireframe = o.wireframe;
    desc.controlNet = o.controlNet;
    desc.cullBackFaces = o.cullBackFaces;
    Result<PatchRendererPtr> renderer = createPatchRenderer(ctx, table, desc);
    if (!renderer) return renderer.error();

    const VkExtent2D extent{o.width, o.height};
    const bool msaa = o.msaa > 1;
    Attachment resolved, colorMS, depth;
    GpuBuffer staging;
    auto cleanup = [&] {
        destroyAttachment(ctx, resolved);
        destroyAttachment(ctx, colorMS);
        destroyAttachment(ctx, depth);
        if (staging.buffer) destroyBuffer(ctx, staging);
    };
    Status s = createAttachment(ctx, desc.colorFormat, extent, VK_SAMPLE_COUNT_1_BIT,
                                VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                VK_IMAGE_ASPECT_COLOR_BIT, resolved, "colour image");
    if (s && msaa)
        s = createAttachment(ctx, desc.colorFormat, extent, desc.samples, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                             VK_IMAGE_ASPECT_COLOR_BIT, colorMS, "multisampled colour image");
    if (s)
        s = createAttachment(ctx, desc.depthFormat, extent, desc.samples, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                             VK_IMAGE_ASPECT_DEPTH_BIT, depth, "depth image");
    const VkDeviceSize bytes = VkDeviceSize(o.width) * o.height * 4;
    if (s) {
        Result<GpuBuffer> b = createBuffer(ctx, bytes, 0, MemoryUsage::HostVisible, "render readback buffer");
        if (b) staging = *b;
        else s = b.error();
    }
    if (!s) {
        cleanup();
        return s.error();
    }

    PatchDrawParams draw;
    draw.camera = frameCamera((*renderer)->box, o);
    draw.viewport = extent;
    draw.level = o.level;
    draw.adaptivePixels = o.adaptivePixels;
    draw.shading = o.shading;
    draw.wireframe = o.wireframe;
    draw.controlNet = o.controlNet;
    draw.meshEdges = o.meshEdges;
    draw.curvatureMin = o.curvatureMin;
    draw.curvatureMax = o.curvatureMax;
    const auto t1 = Clock::now();

    s = submitOneShot(ctx, [&](VkCommandBuffer cmd) {
        const VkImage target = msaa ? colorMS.image : resolved.image;
        detail::imageBarrier(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT);
        if (msaa)
            detail::imageBarrier(cmd, resolved.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0,
                    VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT);
        detail::imageBarrier(cmd, depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0,
                VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
                VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT);

        VkRenderingAttachmentInfo color = detail::vkStruct<VkRenderingAttachmentInfo>(VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO);
        color.imageView = msaa ? colorMS.view : resolved.view;
        color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        color.storeOp = msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
        color.clearValue.color = {{o.background.r, o.background.g, o.background.b, 1.0f}};
        if (msaa) {
            color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
            color.resolveImageView = resolved.view;
            color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        }
        VkRenderingAttachmentInfo depthInfo = detail::vkStruct<VkRenderingAttachmentInfo>(VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO);
        depthInfo.imageView = depth.view;
        depthInfo.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        depthInfo.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        depthInfo.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        depthInfo.clearValue.depthStencil = {1.0f, 0};
        VkRenderingInfo info = detail::vkStruct<VkRenderingInfo>(VK_STRUCTURE_TYPE_RENDERING_INFO);
        info.renderArea = {{0, 0}, extent};
        info.layerCount = 1;
        info.colorAttachmentCount = 1;
        info.pColorAttachments = &color;
        info.pDepthAttachment = &depthInfo;
        vkCmdBeginRendering(cmd, &info);
        const VkViewport viewport{0, 0, float(extent.width), float(extent.height), 0, 1};
        const VkRect2D scissor{{0, 0}, extent};
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        recordPatchDraw(**renderer, cmd, draw);
        vkCmdEndRendering(cmd);

        detail::imageBarrier(cmd, resolved.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
        VkBufferImageCopy copy{};
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        copy.imageExtent = {extent.width, extent.height, 1};
        vkCmdCopyImageToBuffer(cmd, resolved.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.buffer, 1, &copy);
        recordHostReadBarrier(cmd);
    });
    Image image;
    image.width = o.width;
    image.height = o.height;
    image.rgba.resize(size_t(bytes));
    if (s) s = readbackBuffer(ctx, staging, image.rgba.data(), bytes);
    cleanup();
    if (!s) return s.error();
    for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;

    double lo = o.curvatureMin, hi = o.curvatureMax;
    if (!(hi > lo)) autoCurvatureRange(**renderer, o.shading, &lo, &hi);
    if (o.legend) drawLegend(image, o.shading, lo, hi, o.background);
    const auto t2 = Clock::now();
    if (stats) {
        stats->setupSeconds = std::chrono::duration<double>(t1 - t0).count();
        stats->drawSeconds = std::chrono::duration<double>(t2 - t1).count();
        stats->patches = table.patchCount();
        stats->mapMin = lo;
        stats->mapMax = hi;
        stats->device = ctx.info.name;
    }
    return image;
}

} // namespace quintess
