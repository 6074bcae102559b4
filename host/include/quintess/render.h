// quintess — rendering patch tables with the Vulkan tessellation pipelines: surface-analysis
// shading (reflection lines, isophotes, curvature, G1 error), overlays, and headless rendering
// to an Image (what `quintess render` and the golden-image tests use).
//
// Two levels:
//   renderPatchesToImage   one call: offscreen target (optionally MSAA), auto-framed camera,
//                          legends, readback. Works with no display (lavapipe).
//   PatchRenderer          for a host renderer (the viewer, an application): creates the
//                          pipelines for the caller's attachment formats (dynamic rendering) or
//                          render pass + subpass, and records the draw into the caller's command
//                          buffer inside the caller's rendering scope (recordPatchDraw). The caller
//                          owns the frame: it begins/ends rendering and sets viewport and scissor
//                          (dynamic state).
//
// Camera convention: the world's up axis is +y; yaw turns about +y (0: the eye on +z looking
// towards -z), pitch raises the eye above the xz plane. Clip space is Vulkan's (y down, depth in
// [0, 1]).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "quintess/displacement.h"
#include "quintess/image.h"
#include "quintess/patch_table.h"
#include "quintess/pn_triangles.h" // buildFlatPatches: the flat mesh, a render input of its own
#include "quintess/status.h"
#include "quintess/vk_context.h"
#include "quintess/vk_patch_table.h"

namespace quintess {

/// Shading modes; the numbers are QUINTESS_SHADE_* of shaders/render_shared.glsl (checked at compile
/// time).
enum class RenderShading : uint32_t {
    Lit = 0,               ///< key + fill light, Blinn-Phong, two-sided
    Normals = 1,           ///< unit geometric normal as colour (n * 0.5 + 0.5)
    Zebra = 2,             ///< reflection lines: stripes of an environment fixed to the camera
    Isophotes = 3,         ///< lines of constant angle between normal and light, over lit
    MeanCurvature = 4,     ///< H (a sphere with outward normals: +1/r), Turbo map + legend
    GaussianCurvature = 5, ///< K, Turbo map + legend
    G1Error = 6,           ///< lit, with a log-scale heat map of the normal jump along edges
    PatchId = 7,           ///< one colour per patch, lit
    /// A checker of the attribute "uv" (8 squares per unit, tinted by the position in the
    /// unit square), lit: shows the mapping's distortion and its seams.
    Uv = 9,
    Color = 10,            ///< the attribute "color" (RGB), lit
    /// The texture (RenderOptions::texture, PatchRendererDesc::texture) through the attribute
    /// "uv", bilinear and repeating, v = 0 at the image's bottom row (as OBJ `vt`), lit.
    Texture = 11,
};

/// The CLI spelling: "lit", "normals", "zebra", "isophotes", "mean-curvature",
/// "gaussian-curvature", "g1-error", "patch-id", "uv", "color", "texture".
const char* renderShadingName(RenderShading shading);
/// The mode of a CLI spelling; the error names the spelling and lists the valid ones.
Result<RenderShading> parseRenderShading(std::string_view name);

/// A perspective camera in world units.
struct RenderCamera {
    glm::dvec3 eye{0.0, 0.0, 1.0};    ///< eye position
    glm::dvec3 target{0.0};           ///< the point looked at (image centre)
    glm::dvec3 up{0.0, 1.0, 0.0};     ///< world direction that appears upwards
    double fovYDegrees = 35.0;        ///< vertical field of view
    double nearPlane = 0.01;          ///< distance of the near clipping plane
    double farPlane = 100.0;          ///< distance of the far clipping plane
};

/// Column-vector view-projection matrix into Vulkan clip space (y down, z in [0, 1]).
glm::dmat4 viewProjection(const RenderCamera& camera, double aspect);

/// Options of renderPatchesToImage (and the CLI flags of the same names).
struct RenderOptions {
    uint32_t width = 800;  ///< image width in pixels
    uint32_t height = 600; ///< image height in pixels
    /// Camera orbit about the bounding-box centre (degrees, see the convention above).
    double yawDegrees = 30.0;
    double pitchDegrees = 20.0; ///< see yawDegrees
    /// Eye distance from the bounding-box centre in world units; <= 0: the bounding sphere
    /// just fits the narrower field of view (with a 5% margin).
    double distance = 0.0;
    /// Vertical field of view (degrees), in (0, 180).
    double fovDegrees = 35.0;
    /// Uniform tessellation level when > 0, in [1, 1008]: above 64 every patch is drawn as
    /// K x K sub-patches (tessellationSplit, vk_tessellation.h); otherwise adaptive.
    float level = 0.0f;
    /// Adaptive levels: target length in pixels of one tessellated edge segment, measured on
    /// the edge's boundary control polygon (crack-free: quintess_tess.glsl).
    float adaptivePixels = 8.0f;
    /// Adaptive levels: the highest edge level (above 64 patches are split); 0: what the view
    /// needs (adaptiveLevelNeeded), so that every edge keeps adaptivePixels however close.
    float maxLevel = 64.0f;
    /// Samples per pixel: 1, 2, 4, 8 (what the device supports).
    uint32_t msaa = 1;
    glm::vec3 background{1.0f, 1.0f, 1.0f}; ///< clear colour, linear 0..1
    RenderShading shading = RenderShading::Lit; ///< shading mode
    bool wireframe = false;  ///< tessellation lines (second pass, polygon mode LINE)
    /// The control polygons of the patches (Gregory triangles: the net of the quintic with
    /// mean twists, and a segment joining each corner's two twist copies).
    bool controlNet = false;
    bool meshEdges = false;  ///< the patch boundaries (the input mesh's edges on the surface)
    /// Colour legend (curvature and g1-error modes) drawn into the image.
    bool legend = true;
    /// Cull back faces (front = cross(du, dv) towards the eye). Only for closed, consistently
    /// oriented surfaces: through a crack the viewer then sees the background, not the inside.
    bool cullBackFaces = false;
    /// Curvature map range; min == max: automatic (2nd to 98th percentile of CPU samples).
    double curvatureMin = 0.0;
    double curvatureMax = 0.0; ///< see curvatureMin
    /// RenderShading::Texture's image (not owned; read during the call). Its size must be
    /// within the device's maxImageDimension2D per side and maxStorageBufferRange in bytes.
    const Image* texture = nullptr;
    /// Displacement mapping of the surface (displacement.h; not owned; read during the call);
    /// null: none. Errors as displacementAttribute and uploadDisplacement.
    const Displacement* displacement = nullptr;
};

/// Auto-framing: the camera renderPatchesToImage uses for `options` on this bounding box.
RenderCamera frameCamera(const BoundingBox& box, const RenderOptions& options);

/// What a render measured.
struct RenderStats {
    double setupSeconds = 0.0;  ///< pipelines (slow the first time: docs/LAVAPIPE.md), buffers, CPU data
    double drawSeconds = 0.0;   ///< submission to readback done
    uint32_t patches = 0;       ///< patches drawn
    double mapMin = 0.0;        ///< low end of the curvature range used (curvature modes)
    double mapMax = 0.0;        ///< high end of the curvature range used
    std::string device;         ///< the Vulkan device's name
};

/// Renders `table` offscreen and reads the image back (RGBA8, alpha 255). Errors: invalid
/// options (size 0 or > 16384, unsupported MSAA count, bad fov), an invalid table, a shading
/// mode whose attribute the table lacks (uv and texture: "uv" with 2 components; color:
/// "color" with 3 or 4), texture mode without a texture, a texture of 0 pixels or larger than
/// the device allows, Vulkan failures. Identical inputs give identical images on the same device.
Result<Image> renderPatchesToImage(VulkanContext& ctx, const PatchTable& table,
                                   const RenderOptions& options, RenderStats* stats = nullptr);

// ---- lower level: draw inside a caller's frame --------------------------------------------

/// What a PatchRenderer's pipelines are created for.
struct PatchRendererDesc {
    VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;       ///< colour attachment format
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;           ///< depth attachment format
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT; ///< rasterization samples
    /// A caller's render pass: the pipelines are made for it (formats above ignored);
    /// VK_NULL_HANDLE: dynamic rendering with the formats above.
    VkRenderPass renderPass = VK_NULL_HANDLE;
    uint32_t subpass = 0; ///< the subpass of renderPass
    /// Cull back faces of the surface (see RenderOptions::cullBackFaces).
    bool cullBackFaces = false;
    /// Which overlay pipelines to build (each is a pipeline compile; lavapipe compiles slowly).
    bool wireframe = true;
    bool controlNet = true; ///< see wireframe
    /// The image RenderShading::Texture draws with, uploaded at creation (not kept); null: none
    /// (texture mode then draws black). Size limits as RenderOptions::texture.
    const Image* texture = nullptr;
    /// Displacement mapping of the surface in every mode, uploaded at creation (not kept);
    /// null: none. The overlays (control net) stay undisplaced.
    const Displacement* displacement = nullptr;
};

/// Per-draw parameters of recordPatchDraw.
struct PatchDrawParams {
    RenderCamera camera;           ///< the view
    VkExtent2D viewport{800, 600}; ///< pixels; adaptive levels and the projection use it
    float level = 0.0f;            ///< > 0: uniform
    float adaptivePixels = 8.0f;   ///< adaptive levels when level <= 0 (RenderOptions)
    float maxLevel = 64.0f;        ///< adaptive: the highest edge level (TessellationParams::maxLevel)
    RenderShading shading = RenderShading::Lit; ///< shading mode
    bool wireframe = false;        ///< overlay: tessellation lines (needs desc.wireframe)
    bool controlNet = false;       ///< overlay: control nets (needs desc.controlNet)
    bool meshEdges = false;        ///< overlay: patch boundaries
    /// Curvature map range; min == max: the renderer's automatic range for the mode.
    double curvatureMin = 0.0;
    double curvatureMax = 0.0;     ///< see curvatureMin
};

/// GPU buffers of one patch table (control points, indices, the CPU-computed normal jumps
/// along edges, control-net lines), its pipelines and descriptor set. Opaque.
struct PatchRenderer;
/// Frees everything createPatchRenderer made (the GPU must be done with it). Null is ignored.
void destroyPatchRenderer(PatchRenderer* renderer);
/// unique_ptr deleter calling destroyPatchRenderer.
struct PatchRendererDeleter {
    /// Destroys `r`.
    void operator()(PatchRenderer* r) const { destroyPatchRenderer(r); }
};
/// Owning handle of a PatchRenderer.
using PatchRendererPtr = std::unique_ptr<PatchRenderer, PatchRendererDeleter>;

/// Uploads the table and builds the pipelines. The context must outlive the renderer. Draws in
/// the uv, color and texture modes of a table without the attribute draw it as 0 (black).
Result<PatchRendererPtr> createPatchRenderer(VulkanContext& ctx, const PatchTable& table,
                                             const PatchRendererDesc& desc = {});

/// Records the surface (and the requested overlays, if their pipelines were built) into `cmd`,
/// which must be inside a rendering scope compatible with the renderer's desc, with viewport
/// and scissor set. Binds its own pipelines, descriptor set and push constants.
void recordPatchDraw(const PatchRenderer& renderer, VkCommandBuffer cmd, const PatchDrawParams& params);

/// The highest adaptive edge level that drawing `table` (the renderer's) with `params` asks
/// for (adaptiveLevelNeeded, vk_tessellation.h): set params.maxLevel to it to keep
/// adaptivePixels however close the camera comes.
float patchDrawLevelNeeded(const PatchRenderer& renderer, const PatchTable& table, const PatchDrawParams& params);

/// The renderer's GPU patch table: the control points and indices its draws read. A compute
/// pass may rewrite the control points between draws (an animated mesh: vk_pose.h
/// recordPosePatches, with `renderer` made from the plan's restTable()); what the renderer
/// computed on the CPU at creation (the g1-error edge jumps, the control-net overlay, the
/// automatic curvature ranges) stays that of the table it was made from.
const GpuPatchTable& patchRendererTable(const PatchRenderer& renderer);

/// The automatic colour-map range of a curvature mode (2nd and 98th percentiles of the CPU
/// reference evaluator's values on a grid of every patch), widened if it is (nearly) empty.
void autoCurvatureRange(const PatchRenderer& renderer, RenderShading shading, double* lo, double* hi);

/// Whether `shading` can draw `table`: Ok, or an Error naming the missing attribute (and the
/// ones the table has) or the missing texture. Modes without attributes are always Ok.
Status checkShadingAttributes(const PatchTable& table, RenderShading shading, bool haveTexture);

/// Whether `texture` fits the device (RenderOptions::texture): an Error giving its size and
/// the limit it exceeds.
Status checkTexture(const VulkanContext& ctx, const Image& texture);

/// log10 of the normal-jump angle (radians) at the ends of the g1-error heat map.
constexpr double kG1ErrorLog10Min = -7.0;
constexpr double kG1ErrorLog10Max = -1.0; ///< see kG1ErrorLog10Min

/// Draws a colour legend for `shading` (curvature: [lo, hi]; g1-error: the fixed log range)
/// into the right edge of `image`; text in black or white, whichever contrasts `background`.
/// Other modes: nothing.
void drawLegend(Image& image, RenderShading shading, double lo, double hi, glm::vec3 background);

} // namespace quintess
