// PatchRenderer (render.h): the patch table on the GPU (vk_patch_table.h) with the renderer's
// own buffers, the render pipelines (shaders/render_*), and recording a draw into a caller's
// command buffer.
//
// Pipelines come from createTessellationPipeline (vk_pipelines.h) with multisampling, clockwise
// front faces, and a LINE_LIST pipeline without tessellation for the control net.
#include <algorithm>
#include <cstring>
#include <string>

#include "quintess/evaluate.h"
#include "quintess/vk_check.h"
#include "quintess/vk_tessellation.h"
#include "quintess_shared.h"
#include "render_shared.glsl"
#include "render_internal.h"

namespace quintess {

// The shaders' shading numbers are RenderShading's.
static_assert(uint32_t(RenderShading::Lit) == QUINTESS_SHADE_LIT);
static_assert(uint32_t(RenderShading::Normals) == QUINTESS_SHADE_NORMALS);
static_assert(uint32_t(RenderShading::Zebra) == QUINTESS_SHADE_ZEBRA);
static_assert(uint32_t(RenderShading::Isophotes) == QUINTESS_SHADE_ISOPHOTES);
static_assert(uint32_t(RenderShading::MeanCurvature) == QUINTESS_SHADE_MEAN_CURVATURE);
static_assert(uint32_t(RenderShading::GaussianCurvature) == QUINTESS_SHADE_GAUSSIAN_CURVATURE);
static_assert(uint32_t(RenderShading::G1Error) == QUINTESS_SHADE_G1_ERROR);
static_assert(uint32_t(RenderShading::PatchId) == QUINTESS_SHADE_PATCH_ID);
static_assert(uint32_t(RenderShading::Uv) == QUINTESS_SHADE_UV);
static_assert(uint32_t(RenderShading::Color) == QUINTESS_SHADE_COLOR);
static_assert(uint32_t(RenderShading::Texture) == QUINTESS_SHADE_TEXTURE);

namespace {

constexpr VkShaderStageFlags kStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT |
                                       VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr uint32_t kPushBytes = sizeof(gpu::GpuTessParams) + sizeof(gpu::GpuRenderParams);

struct PipelineSpec {
    const char* vertex;
    const char* control;    // nullptr: no tessellation (LINE_LIST)
    const char* evaluation;
    VkPolygonMode polygonMode;
};

Result<VkPipeline> createPipeline(VulkanContext& ctx, VkPipelineLayout layout, const PatchRendererDesc& d,
                                  const PipelineSpec& spec) {
    const bool tess = spec.control != nullptr;
    TessellationPipelineDesc p;
    p.layout = layout;
    p.vertexShader = spec.vertex;
    if (tess) p.controlShader = spec.control, p.evaluationShader = spec.evaluation;
    p.fragmentShader = "render_surface.frag";
    // One "vertex" per patch: control points come from storage buffers by the patch index
    // (lavapipe's maxTessellationPatchSize is 32).
    p.patchControlPoints = 1;
    p.topology = tess ? VK_PRIMITIVE_TOPOLOGY_PATCH_LIST : VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
    p.polygonMode = spec.polygonMode;
    // Two-sided by default: open meshes and BB sheets show both sides.
    p.cullMode = d.cullBackFaces && tess ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE;
    // The tessellator emits triangles that appear clockwise on screen for an outward
    // cross(du, dv) (checked by Render.CullingBackFacesKeepsTheVisibleSide).
    p.frontFace = VK_FRONT_FACE_CLOCKWISE;
    p.samples = d.samples;
    p.depthTest = true;
    p.colorFormat = d.colorFormat;
    p.depthFormat = d.depthFormat;
    p.renderPass = d.renderPass;
    p.subpass = d.subpass;
    return createTessellationPipeline(ctx, p);
}

template <class T>
Status uploadVector(VulkanContext& ctx, GpuBuffer& buffer, const std::vector<T>& data, const char* what) {
    Result<GpuBuffer> b = createStorageBuffer(ctx, data.data(), data.size() * sizeof(T),
                                              std::string("renderer ") + what + " (" + std::to_string(data.size()) + ")");
    if (!b) return b.error();
    buffer = std::move(*b);
    return {};
}

Status buildRenderer(VulkanContext& ctx, PatchRenderer& r, const PatchTable& table, const PatchRendererDesc& desc) {
    if (ctx.info.limits.maxPushConstantsSize < kPushBytes)
        return Error{"device '" + ctx.info.name + "' offers " + std::to_string(ctx.info.limits.maxPushConstantsSize) +
                     " bytes of push constants; the renderer needs " + std::to_string(kPushBytes)};
    Result<GpuPatchTable> patches = uploadPatchTable(ctx, table);
    if (!patches) return patches.error();
    r.patches = std::move(*patches);
    QUINTESS_TRY(uploadVector(ctx, r.edgeJump, render::computeEdgeJumps(table), "edge normal jumps"));
    const std::vector<glm::vec4> net = desc.controlNet ? render::controlNetLines(table) : std::vector<glm::vec4>{};
    r.netVertexCount = uint32_t(net.size());
    QUINTESS_TRY(uploadVector(ctx, r.netLines, net, "control net lines"));
    QUINTESS_TRY(render::uploadShadingData(ctx, r, table, desc.texture));
    QUINTESS_TRY(render::uploadDisplacementData(ctx, r, table, desc.displacement));

    Result<StorageLayout> layout = createStorageLayout(ctx, QUINTESS_RENDER_BINDING_COUNT, kStages, kPushBytes);
    if (!layout) return layout.error();
    r.layout = std::move(*layout);
    VkBuffer buffers[QUINTESS_RENDER_BINDING_COUNT] = {};
    buffers[QUINTESS_BINDING_CONTROL_POINTS] = r.patches.controlPoints.buffer;
    buffers[QUINTESS_BINDING_CONTROL_INDICES] = r.patches.controlIndices.buffer;
    buffers[QUINTESS_RENDER_BINDING_EDGE_JUMP] = r.edgeJump.buffer;
    buffers[QUINTESS_RENDER_BINDING_LINES] = r.netLines.buffer;
    buffers[QUINTESS_RENDER_BINDING_ATTRIBUTES] =
        r.patches.attributeValues.buffer ? r.patches.attributeValues.buffer : r.emptyAttributes.buffer;
    buffers[QUINTESS_RENDER_BINDING_TEXTURE] = r.texture.buffer ? r.texture.buffer : r.emptyAttributes.buffer;
    buffers[QUINTESS_RENDER_BINDING_DISPLACEMENT] = r.displacement.buffer;
    Result<StorageSet> set = createStorageSet(ctx, r.layout, buffers);
    if (!set) return set.error();
    r.set = std::move(*set);

    const char* tese = isTrianglePatch(table.type)        ? "render_triangle.tese"
                     : table.type == PatchType::BBSurface ? "render_quad.tese"
                                                          : "render_isoline.tese";
    Result<VkPipeline> surface = createPipeline(ctx, r.layout.layout, desc, {"render_patch.vert", "render_patch.tesc", tese, VK_POLYGON_MODE_FILL});
    if (!surface) return surface.error();
    r.surface = std::move(*surface);
    if (desc.wireframe && table.type != PatchType::BBCurve) {
        Result<VkPipeline> wire = createPipeline(ctx, r.layout.layout, desc, {"render_patch.vert", "render_patch.tesc", tese, VK_POLYGON_MODE_LINE});
        if (!wire) return wire.error();
        r.wireframe = std::move(*wire);
    }
    if (desc.controlNet && r.netVertexCount) {
        Result<VkPipeline> net2 = createPipeline(ctx, r.layout.layout, desc, {"render_lines.vert", nullptr, nullptr, VK_POLYGON_MODE_FILL});
        if (!net2) return net2.error();
        r.net = *net2;
    }
    render::curvaturePercentiles(table, false, &r.meanLo, &r.meanHi);
    render::curvaturePercentiles(table, true, &r.gaussLo, &r.gaussHi);
    return {};
}

gpu::vec4 row(const glm::dmat4& m, int i) { return gpu::vec4(float(m[0][i]), float(m[1][i]), float(m[2][i]), float(m[3][i])); }

} // namespace

void destroyPatchRenderer(PatchRenderer* r) {
    if (!r) return;
    VulkanContext& ctx = *r->ctx;
    for (VkPipeline p : {r->surface, r->wireframe, r->net})
        if (p) vkDestroyPipeline(ctx.device, p, nullptr);
    destroyStorageSet(ctx, r->set);
    destroyStorageLayout(ctx, r->layout);
    destroyGpuPatchTable(ctx, r->patches);
    for (GpuBuffer* b : {&r->edgeJump, &r->netLines, &r->emptyAttributes, &r->texture, &r->displacement})
        if (b->buffer) destroyBuffer(ctx, *b);
    delete r;
}

Result<PatchRendererPtr> createPatchRenderer(VulkanContext& ctx, const PatchTable& table, const PatchRendererDesc& desc) {
    if (Status s = validatePatchTable(table); !s) return s.error();
    if (table.patchCount() == 0) return Error{"the patch table has no patches"};
    PatchRendererPtr r(new PatchRenderer);
    r->ctx = &ctx;
    r->box = boundingBox(table);
    if (desc.displacement) {
        // Framing: no point moves farther than the bound.
        const double bound = displacementBound(*desc.displacement);
        r->box.min -= glm::dvec3(bound);
        r->box.max += glm::dvec3(bound);
    }
    if (Status s = buildRenderer(ctx, *r, table, desc); !s) return s.error();
    return r;
}

const GpuPatchTable& patchRendererTable(const PatchRenderer& r) { return r.patches; }

void autoCurvatureRange(const PatchRenderer& r, RenderShading shading, double* lo, double* hi) {
    const bool gaussian = shading == RenderShading::GaussianCurvature;
    *lo = gaussian ? r.gaussLo : r.meanLo;
    *hi = gaussian ? r.gaussHi : r.meanHi;
}

namespace {

// The tessellation side of a draw, as the public pipelines take it (levels, split).
TessellationParams tessellationParams(const PatchRenderer& r, const PatchDrawParams& p) {
    const double aspect = p.viewport.height ? double(p.viewport.width) / double(p.viewport.height) : 1.0;
    TessellationParams t;
    t.viewProjection = glm::mat4(viewProjection(p.camera, aspect));
    t.viewport = {float(p.viewport.width), float(p.viewport.height)};
    t.uniformLevel = std::clamp(p.level > 0.0f ? p.level : 1.0f, 1.0f,
                                float(QUINTESS_TESS_MAX_SPLIT) * (float(QUINTESS_TESS_MAX_LEVEL) - 1.0f));
    t.adaptivePixels = p.level > 0.0f ? 0.0f : std::max(p.adaptivePixels, 0.25f);
    t.maxLevel = p.maxLevel;
    t.displacementBound = r.displacementBound;
    return t;
}

} // namespace

float patchDrawLevelNeeded(const PatchRenderer& r, const PatchTable& table, const PatchDrawParams& p) {
    return adaptiveLevelNeeded(table, tessellationParams(r, p));
}

void recordPatchDraw(const PatchRenderer& r, VkCommandBuffer cmd, const PatchDrawParams& p) {
    const double aspect = p.viewport.height ? double(p.viewport.width) / double(p.viewport.height) : 1.0;
    const glm::dmat4 m = viewProjection(p.camera, aspect);
    const TessellationParams levels = tessellationParams(r, p);
    const uint32_t split = tessellationSplit(levels);
    gpu::GpuTessParams tess{};
    tess.viewProjRow0 = row(m, 0);
    tess.viewProjRow1 = row(m, 1);
    tess.viewProjRow2 = row(m, 2);
    tess.viewProjRow3 = row(m, 3);
    // No culling flags: the render pipelines' control stage (render_patch.tesc) culls nothing.
    tess.viewport = {float(p.viewport.width), float(p.viewport.height), float((split - 1u) << QUINTESS_TESS_SPLIT_SHIFT),
                     r.displacementBound};
    tess.uniformLevel = levels.uniformLevel;
    tess.adaptivePixels = levels.adaptivePixels;
    tess.patchType = uint32_t(r.patches.type);
    tess.captureCapacity = 0;

    // Lights and the zebra environment are fixed to the camera; the shaders derive them from
    // the matrix (shaders/render_camera.glsl).
    gpu::GpuRenderParams rp{};
    rp.shading = uint32_t(p.shading);
    rp.flags = p.meshEdges ? QUINTESS_RENDER_FLAG_PATCH_EDGES : 0u;
    rp.depthOffset = 0.0f;
    rp.baseColor = r.patches.type == PatchType::BBCurve ? 0xFF992A1Au : 0xFFB8A89Eu; // RGBA8, r low byte
    if (p.shading == RenderShading::MeanCurvature || p.shading == RenderShading::GaussianCurvature) {
        double lo = p.curvatureMin, hi = p.curvatureMax;
        if (!(hi > lo)) autoCurvatureRange(r, p.shading, &lo, &hi);
        rp.value = gpu::vec4(float(lo), float(hi), 0.0f, 0.0f);
    } else if (p.shading == RenderShading::G1Error) {
        rp.value = gpu::vec4(float(kG1ErrorLog10Min), float(kG1ErrorLog10Max), 3.0f, 0.0f);
    } else if (p.shading == RenderShading::Uv || p.shading == RenderShading::Color || p.shading == RenderShading::Texture) {
        // Offsets, not numbers: the shaders read the bits (render_shared.glsl).
        const uint32_t at[4] = {r.uvOffset, r.colorOffset, r.colorComponents, r.textureWidth | (r.textureHeight << 16)};
        std::memcpy(&rp.value, at, sizeof at);
    }

    auto push = [&] {
        uint8_t bytes[kPushBytes];
        std::memcpy(bytes, &tess, sizeof tess);
        std::memcpy(bytes + QUINTESS_RENDER_PARAMS_OFFSET, &rp, sizeof rp);
        vkCmdPushConstants(cmd, r.layout.layout, kStages, 0, kPushBytes, bytes);
    };
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.layout.layout, 0, 1, &r.set.set, 0, nullptr);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.surface);
    push();
    // Batched like the public draw (vk_tessellation.h); the patch index is gl_VertexIndex
    // (render_patch.vert).
    const uint32_t perDraw = tessellationPatchesPerDraw(r.ctx->info, levels);
    const uint32_t patchVertices = r.patches.patchCount * tessellationSubPatches(split, r.patches.type);
    recordPatchDraws(cmd, 0, patchVertices, perDraw);
    if (p.wireframe && r.wireframe) {
        rp.shading = QUINTESS_SHADE_FLAT_COLOR;
        rp.value = gpu::vec4(0.1f, 0.12f, 0.3f, 1.0f);
        rp.depthOffset = 2e-4f;
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.wireframe);
        push();
        recordPatchDraws(cmd, 0, patchVertices, perDraw);
    }
    if (p.controlNet && r.net) {
        rp.shading = QUINTESS_SHADE_FLAT_COLOR;
        rp.value = gpu::vec4(0.85f, 0.3f, 0.05f, 1.0f);
        rp.depthOffset = 5e-4f;
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.net);
        push();
        vkCmdDraw(cmd, r.netVertexCount, 1, 0, 0);
    }
}

} // namespace quintess
