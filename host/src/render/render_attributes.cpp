// What the uv, color and texture shading modes need (render.h): the table's attributes found
// and checked, the texture checked against the device and uploaded as a storage buffer of RGBA8
// texels (filtered in render_surface.frag, so the renderer needs no sampler or image binding).
#include <algorithm>
#include <string>

#include "quintess/vk_check.h"
#include "quintess/vk_tessellation.h"
#include "render_internal.h"

namespace quintess {
namespace {

const PatchAttribute* findAttribute(const PatchTable& table, const char* name) {
    for (const PatchAttribute& a : table.attributes)
        if (a.name == name) return &a;
    return nullptr;
}

std::string attributeList(const PatchTable& table) {
    if (table.attributes.empty()) return "none";
    std::string list;
    for (const PatchAttribute& a : table.attributes)
        list += (list.empty() ? "" : ", ") + ("'" + a.name + "' (" + std::to_string(a.components) + ")");
    return list;
}

} // namespace

Status checkShadingAttributes(const PatchTable& table, RenderShading shading, bool haveTexture) {
    const bool uv = shading == RenderShading::Uv || shading == RenderShading::Texture;
    if (!uv && shading != RenderShading::Color) return {};
    const char* name = uv ? "uv" : "color";
    const PatchAttribute* a = findAttribute(table, name);
    const bool fits = a && (uv ? a->components == 2 : a->components >= 3);
    if (!fits)
        return Error{std::string("shading '") + renderShadingName(shading) + "' needs the attribute '" + name + "' (" +
                     (uv ? "2 components: texture coordinates" : "3 or 4 components: colours") +
                     "), which the patch table does not have; its attributes: " + attributeList(table)};
    if (shading == RenderShading::Texture && !haveTexture)
        return Error{"shading 'texture' needs a texture image (--texture IMG.png)"};
    return {};
}

Status checkTexture(const VulkanContext& ctx, const Image& texture) {
    const std::string size = std::to_string(texture.width) + "x" + std::to_string(texture.height);
    if (texture.width == 0 || texture.height == 0 || texture.rgba.size() != size_t(texture.width) * texture.height * 4)
        return Error{"the texture is " + size + " pixels: it has no pixels"};
    const uint32_t side = ctx.info.limits.maxImageDimension2D;
    if (texture.width > side || texture.height > side || texture.width > 0xFFFFu || texture.height > 0xFFFFu)
        return Error{"the texture is " + size + " pixels, larger than device '" + ctx.info.name + "' allows (" +
                     std::to_string(std::min(side, 0xFFFFu)) + " per side)"};
    if (texture.rgba.size() > ctx.info.limits.maxStorageBufferRange)
        return Error{"the texture is " + size + " pixels (" + std::to_string(texture.rgba.size()) +
                     " bytes), larger than device '" + ctx.info.name + "' allows (" +
                     std::to_string(ctx.info.limits.maxStorageBufferRange) + " bytes in a storage buffer)"};
    return {};
}

namespace render {

Status uploadShadingData(VulkanContext& ctx, PatchRenderer& r, const PatchTable& table, const Image* texture) {
    for (size_t k = 0; k < table.attributes.size() && k < r.patches.attributes.size(); ++k) {
        const PatchAttribute& a = table.attributes[k];
        if (a.name == "uv" && a.components == 2 && r.uvOffset == kNoAttribute) r.uvOffset = r.patches.attributes[k].offset;
        if (a.name == "color" && a.components >= 3 && !r.colorComponents) {
            r.colorOffset = r.patches.attributes[k].offset;
            r.colorComponents = a.components;
        }
    }
    const uint32_t zero = 0;
    Result<GpuBuffer> empty = createStorageBuffer(ctx, &zero, sizeof zero, "renderer placeholder (no attributes or texture)");
    if (!empty) return empty.error();
    r.emptyAttributes = std::move(*empty);
    if (!texture) return {};
    QUINTESS_TRY(checkTexture(ctx, *texture));
    Result<GpuBuffer> t = createStorageBuffer(ctx, texture->rgba.data(), texture->rgba.size(),
                                              "renderer texture (" + std::to_string(texture->width) + "x" +
                                                  std::to_string(texture->height) + ")");
    if (!t) return t.error();
    r.texture = std::move(*t);
    r.textureWidth = texture->width;
    r.textureHeight = texture->height;
    return {};
}

Status uploadDisplacementData(VulkanContext& ctx, PatchRenderer& r, const PatchTable& table,
                              const Displacement* displacement) {
    Result<GpuBuffer> b = Result<GpuBuffer>(GpuBuffer{});
    if (displacement) {
        b = uploadDisplacement(ctx, table, *displacement);
        r.displacementBound = float(displacementBound(*displacement));
    } else {
        const gpu::GpuDisplacementHeader off{};
        b = createStorageBuffer(ctx, &off, sizeof off, "renderer placeholder (no displacement)");
    }
    if (!b) return b.error();
    r.displacement = std::move(*b);
    return {};
}

} // namespace render
} // namespace quintess
