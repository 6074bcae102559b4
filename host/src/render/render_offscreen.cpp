// Headless rendering to an Image: an offscreen target (vk_targets.h; MSAA resolved into its
// colour image), one submission of the draw, readback, legend.
#include <chrono>
#include <cmath>

#include "quintess/vk_check.h"
#include "quintess/vk_commands.h"
#include "quintess/vk_targets.h"
#include "quintess_shared.h"
#include "render_internal.h"

namespace quintess {
namespace {

// QUINTESS_TESS_MAX_SPLIT segments of level 63.
constexpr float kHighestLevel = float(QUINTESS_TESS_MAX_SPLIT) * (float(QUINTESS_TESS_MAX_LEVEL) - 1.0f);

Status checkOptions(const VulkanContext& ctx, const RenderOptions& o) {
    if (o.width == 0 || o.height == 0 || o.width > 16384 || o.height > 16384)
        return Error{"image size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                     " is out of range (1..16384 per side)"};
    if (!(o.fovDegrees > 0.0 && o.fovDegrees < 180.0)) return Error{"field of view must be in (0, 180) degrees"};
    if (!std::isfinite(o.yawDegrees) || !std::isfinite(o.pitchDegrees) || !std::isfinite(o.distance))
        return Error{"camera angles and distance must be finite"};
    if (!(o.level >= 0.0f && o.level <= kHighestLevel)) return Error{"tessellation level must be in [1, 1008]"};
    if (!(o.maxLevel >= 0.0f && o.maxLevel <= kHighestLevel)) return Error{"maximum tessellation level must be in [1, 1008] (0: automatic)"};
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

PatchRendererDesc rendererDesc(const RenderOptions& o) {
    PatchRendererDesc desc;
    desc.samples = VkSampleCountFlagBits(o.msaa);
    desc.wireframe = o.wireframe;
    desc.controlNet = o.controlNet;
    desc.cullBackFaces = o.cullBackFaces;
    desc.texture = o.shading == RenderShading::Texture ? o.texture : nullptr;
    desc.displacement = o.displacement;
    return desc;
}

PatchDrawParams drawParams(const RenderOptions& o, const BoundingBox& box) {
    PatchDrawParams draw;
    draw.camera = frameCamera(box, o);
    draw.viewport = {o.width, o.height};
    draw.level = o.level;
    draw.adaptivePixels = o.adaptivePixels;
    draw.maxLevel = o.maxLevel;
    draw.shading = o.shading;
    draw.wireframe = o.wireframe;
    draw.controlNet = o.controlNet;
    draw.meshEdges = o.meshEdges;
    draw.curvatureMin = o.curvatureMin;
    draw.curvatureMax = o.curvatureMax;
    return draw;
}

// Draws into a fresh target of the options' size and samples and reads the colour back (alpha
// 255).
Result<Image> drawAndRead(VulkanContext& ctx, const PatchRenderer& renderer, const PatchTable& table, const RenderOptions& o) {
    Result<OffscreenTarget> target = createOffscreenTarget(ctx, o.width, o.height, VkSampleCountFlagBits(o.msaa));
    if (!target) return target.error();
    PatchDrawParams draw = drawParams(o, renderer.box);
    if (draw.level <= 0.0f && draw.maxLevel <= 0.0f) draw.maxLevel = patchDrawLevelNeeded(renderer, table, draw);
    const float clear[4] = {o.background.r, o.background.g, o.background.b, 1.0f};
    Status s = submitOneShot(ctx, [&](VkCommandBuffer cmd) {
        recordBeginRendering(cmd, *target, clear);
        recordPatchDraw(renderer, cmd, draw);
        vkCmdEndRendering(cmd);
    });
    Result<std::vector<uint8_t>> pixels = s ? readbackColor(ctx, *target) : Result<std::vector<uint8_t>>(s.error());
    destroyOffscreenTarget(ctx, *target);
    if (!pixels) return pixels.error();
    Image image;
    image.width = o.width;
    image.height = o.height;
    image.rgba = std::move(*pixels);
    for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
    return image;
}

} // namespace

Result<Image> renderPatchesToImage(VulkanContext& ctx, const PatchTable& table, const RenderOptions& o,
                                   RenderStats* stats) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    QUINTESS_TRY(checkOptions(ctx, o));
    QUINTESS_TRY(checkShadingAttributes(table, o.shading, o.texture != nullptr));
    Result<PatchRendererPtr> renderer = createPatchRenderer(ctx, table, rendererDesc(o));
    if (!renderer) return renderer.error();
    const auto t1 = Clock::now();
    Result<Image> image = drawAndRead(ctx, **renderer, table, o);
    if (!image) return image.error();

    double lo = o.curvatureMin, hi = o.curvatureMax;
    if (!(hi > lo)) autoCurvatureRange(**renderer, o.shading, &lo, &hi);
    if (o.legend) drawLegend(*image, o.shading, lo, hi, o.background);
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
