// quintess — drawing patches with the hardware tessellator: quintic triangles in the triangle
// domain, rational BB surfaces in the quad domain, BB curves as isolines.
//
// The pipeline draws one "vertex" per patch (patchControlPoints = 1, vertex index = patch index):
// control points are fetched from the patch table's storage buffers by that index, so the
// 21-point quintic and 16-point BB patches never meet maxTessellationPatchSize (32 on lavapipe).
// On CPU devices draws are split into batches of patches (recordPatchDraws): lavapipe corrupts
// single draws of more than 65,536 tessellated vertices. Other devices draw every patch at once.
// The evaluation stage computes position and the true geometric normal from the analytic
// derivatives (shaders/quintess_eval.glsl, the compute evaluator's code).
//
// Levels: uniform, or adaptive per edge = projected length (pixels) of the edge's boundary
// control polygon / adaptivePixels, fractional_odd_spacing, clamped to [1, 64]. Only the edge's
// boundary control points enter an edge's level, and they are shared by the two patches of the
// edge, so neighbours agree on the level and the surface has no cracks. Levels past 64
// (TessellationParams::maxLevel, a uniform level above 64) split every patch into K x K
// sub-patches (K segments for curves; tessellationSplit) of level at most 63 each, with patch
// edges and the sub-patches' shared edges still bit-identical from both sides.
//
// The (u, v) <-> gl_TessCoord mapping and gl_TessLevelOuter edge order are documented in
// shaders/quintess_tess.glsl. Descriptor set 0: binding 0 control points, 1 control indices,
// 2 capture buffer ({uint count; uint pad[3]; GpuTessVertex v[];}), 3 primitive capture, 4
// instances (GpuTessInstance[]), 5 the attribute values, 6 the displacement buffer
// (uploadDisplacement); push constants
// GpuTessParams (quintess_shared.h), stages VERTEX|TESS_CONTROL|TESS_EVALUATION|FRAGMENT.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "quintess/displacement.h"
#include "quintess/evaluate.h"
#include "quintess/vk_buffers.h"
#include "quintess/vk_patch_table.h"
#include "quintess/vk_pipelines.h"
#include "quintess/vk_targets.h"
#include "quintess_shared.h"

namespace quintess {

/// The stages of the tessellation pipelines' push-constant range (GpuTessParams and the
/// caller's ranges after it): vkCmdPushConstants on a tessellator's layout takes exactly these.
inline constexpr VkShaderStageFlags kTessellationPushConstantStages =
    VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT | VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT |
    VK_SHADER_STAGE_GEOMETRY_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

/// Options of createGpuTessellator.
struct TessellationPipelineOptions {
    /// Patch type the pipeline draws (one pipeline per type).
    PatchType type = PatchType::QuinticTriangle;
    /// Fill or wireframe (LINE needs fillModeNonSolid).
    VkPolygonMode polygonMode = VK_POLYGON_MODE_FILL;
    /// A renderer's own fragment stage (inputs: location 0 vec3 world position, location 1
    /// vec3 world unit normal; with `varyings` also the QUINTESS_TESE_LOCATION_* of quintess_shared.h);
    /// VK_NULL_HANDLE: shaders/tess.frag (colour from the normal).
    VkShaderModule fragmentShader = VK_NULL_HANDLE;
    /// The evaluation stage also writes the world tangent frame dP/du, dP/dv, the patch index
    /// and (u, v) for the fragment stage (quintess_shared.h QUINTESS_TESE_LOCATION_DU .. _UV).
    bool varyings = false;
    /// Dynamic rendering formats, or a caller's render pass (then the formats are ignored).
    VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
    /// Depth format for dynamic rendering.
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    /// The caller's render pass; VK_NULL_HANDLE: dynamic rendering.
    VkRenderPass renderPass = VK_NULL_HANDLE;
    /// Subpass of renderPass the pipeline is used in.
    uint32_t subpass = 0;
    /// Add the geometry capture stage (tess_capture*.geom; needs geometryShader): every
    /// tessellated triangle / segment is appended to the primitive buffer (binding 3).
    bool capturePrimitives = false;
    /// Rasterization samples (MSAA): must match the attachments (OffscreenTarget::samples).
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    /// Rasterizer face culling of the tessellated triangles, and which winding is front (the
    /// evaluation stages emit triangles counter-clockwise in (u, v); what that is on screen
    /// depends on the projection's handedness).
    ///@{
    VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
    VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    ///@}
    /// Depth test (false: neither test nor write), write, and comparison.
    ///@{
    bool depthTest = true;
    bool depthWrite = true;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    ///@}
    /// The colour attachment's blend state, as Vulkan takes it (default: opaque, RGBA written;
    /// e.g. premultiplied alpha: blendEnable, ONE, ONE_MINUS_SRC_ALPHA).
    VkPipelineColorBlendAttachmentState blend{VK_FALSE, VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ZERO, VK_BLEND_OP_ADD,
                                              VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ZERO, VK_BLEND_OP_ADD, 0xF};
    /// The caller's descriptor set layouts, bound as sets 1, 2, ... of the pipeline layout
    /// (set 0 is the library's): uniforms, textures, lights of its own fragment stage. The
    /// caller keeps them alive while the tessellator exists and binds its sets itself
    /// (vkCmdBindDescriptorSets with GpuTessellator::layout.layout, firstSet 1).
    std::vector<VkDescriptorSetLayout> setLayouts;
    /// The caller's push constants, after the library's GpuTessParams (offset >=
    /// sizeof(gpu::GpuTessParams); they share the device's maxPushConstantsSize, 128 bytes on
    /// lavapipe, so 32 bytes are left), for stages among kTessellationPushConstantStages.
    /// Vulkan allows one range per stage, so the layout has one range of those stages from 0 to
    /// the end of the last range: push with stageFlags = kTessellationPushConstantStages.
    std::vector<VkPushConstantRange> pushConstantRanges;
};

/// A tessellation pipeline for one patch type (createGpuTessellator). A move-only owner (GpuBuffer
/// says what that means): it releases the pipeline, layout and buffer in its destructor.
struct GpuTessellator {
    /// Patch type it draws.
    PatchType type = PatchType::QuinticTriangle;
    /// Descriptor set and pipeline layout (bind sets of createTessellationSet).
    StorageLayout layout;
    /// The graphics pipeline.
    VkPipeline pipeline = VK_NULL_HANDLE;
    /// The geometry capture stage is present.
    bool capturePrimitives = false;
    GpuBuffer dummyCapture; ///< bound when the caller captures nothing
    /// The context that releases the pipeline; null: owns none.
    VulkanContext* context = nullptr;

    GpuTessellator() = default;
    GpuTessellator(const GpuTessellator&) = delete;
    GpuTessellator& operator=(const GpuTessellator&) = delete;
    /// Takes other's handles; other is left empty.
    GpuTessellator(GpuTessellator&& other) noexcept { swap(other); }
    /// Releases what this held, then takes other's handles.
    GpuTessellator& operator=(GpuTessellator&& other) noexcept;
    ~GpuTessellator();
    /// Exchanges the two owners' contents.
    void swap(GpuTessellator& other) noexcept;
};

Result<GpuTessellator> createGpuTessellator(VulkanContext& ctx, const TessellationPipelineOptions& options);
/// Releases the tessellator now (also what its destructor does); idempotent.
void destroyGpuTessellator(VulkanContext& ctx, GpuTessellator& tessellator);

/// Binds a patch table (and optionally a vertex capture buffer and a primitive capture buffer,
/// each >= 16 bytes, an instance buffer of gpu::GpuTessInstance, one per instance drawn, read
/// when TessellationParams::instanceTransforms is set, and a displacement buffer from
/// uploadDisplacement) for drawing. Without a displacement buffer the surface is drawn
/// undisplaced.
Result<StorageSet> createTessellationSet(VulkanContext& ctx, const GpuTessellator& tessellator,
                                         const GpuPatchTable& table, VkBuffer capture = VK_NULL_HANDLE,
                                         VkBuffer primitives = VK_NULL_HANDLE, VkBuffer instances = VK_NULL_HANDLE,
                                         VkBuffer displacement = VK_NULL_HANDLE);

/// The instance record of an object -> world matrix: `model` and its normal matrix (the
/// inverse transpose of its upper 3x3). `model` must be affine and invertible.
gpu::GpuTessInstance tessellationInstance(const glm::mat4& model);

/// The displacement buffer of `d` for `table` (binding QUINTESS_BINDING_DISPLACEMENT: a
/// gpu::GpuDisplacementHeader and the float heights): the evaluation stages then move every
/// point by (h(uv) - M) S along its normal and give the displaced normal, as displacePoint
/// (displacement.h) does in double. Errors: those of displacementAttribute, a texture larger
/// than maxStorageBufferRange, Vulkan failures.
Result<GpuBuffer> uploadDisplacement(VulkanContext& ctx, const PatchTable& table, const Displacement& d);

/// Per-draw parameters of recordTessellatedDraw (sent as push constants).
struct TessellationParams {
    glm::mat4 viewProjection{1.0f}; ///< world -> clip (column vectors, Vulkan clip space)
    glm::vec2 viewport{1.0f};       ///< pixels, for adaptive levels
    float uniformLevel = 8.0f;      ///< used when adaptivePixels <= 0; above 64 patches are split
    float adaptivePixels = 0.0f;    ///< > 0: target edge length in pixels
    /// Adaptive levels: the highest level of a patch edge. Up to 64 every patch is drawn whole;
    /// above, patches are split (tessellationSplit) so that edges get up to 63 K segments.
    /// adaptiveLevelNeeded says what a view asks for.
    float maxLevel = 64.0f;
    uint32_t captureCapacity = 0;   ///< > 0: record up to this many TES vertices
    /// The control stage discards patches whose control points all lie outside one plane of
    /// the view frustum (conservative: such a patch is invisible). tessellateAndCapture and
    /// tessellateToMesh capture every patch and ignore it.
    bool cullOutsideFrustum = true;
    /// With a displacement buffer bound: displacementBound of its Displacement (world units), so
    /// that culling and adaptive levels allow for it; 0: no displacement. tessellateToMesh sets
    /// it itself.
    float displacementBound = 0.0f;
    /// The control stage discards surface patches of every type (quintic triangles, polynomial
    /// or rational, Gregory triangles, BB surfaces) that face away from the eye at every point
    /// (a conservative bound, quintess_cull.glsl; docs/RENDERER.md states it). Such a patch is
    /// hidden when the surface is closed, its normals point outwards and the eye is outside; on
    /// an open surface its back side would be visible, so leave it off there. Curves and
    /// displaced surfaces are never culled by it. Its cost per patch depends on the type: on
    /// lavapipe it saves time for quintic triangles and polynomial BB surfaces, and costs more
    /// than it saves for Gregory triangles (docs/PERFORMANCE.md).
    bool cullBackFaces = false;
    /// viewProjection maps nearer points to larger depth (reverse Z, drawn with a GREATER depth
    /// compare). Only back-face culling with an orthographic viewProjection needs it: the
    /// matrix alone does not say which way the viewer is.
    bool reverseDepth = false;
    /// Draw `instanceCount` instances from `firstInstance`: instance i uses the set's instance
    /// buffer entry i (gl_InstanceIndex) for its model and normal matrices, when
    /// instanceTransforms is set; otherwise every instance is drawn untransformed (identity).
    /// Levels, culling and the outputs (positions, normals, derivatives, captures) are per
    /// instance, in world space. instanceTransforms needs a set made with an instance buffer of
    /// at least firstInstance + instanceCount entries. tessellateAndCapture and tessellateToMesh
    /// draw one untransformed instance and ignore these (and cullBackFaces).
    ///@{
    bool instanceTransforms = false;
    uint32_t instanceCount = 1;
    uint32_t firstInstance = 0;
    ///@}
};

/// The push constants for `params` (exposed for renderers that compose their own stages).
gpu::GpuTessParams tessellationPushConstants(const TessellationParams& params, PatchType type);

/// K, the number of segments every patch edge is split into for `params`' highest level L
/// (uniformLevel, or maxLevel with adaptive levels): 1 up to L = 64, else ceil(L / 63), at most
/// QUINTESS_TESS_MAX_SPLIT (levels past 63 K are clamped).
uint32_t tessellationSplit(const TessellationParams& params);
/// Sub-patches per patch at split K: K^2 for surfaces, K for curves. A draw of P patches is
/// P * tessellationSubPatches(...) patch vertices (recordPatchDraws).
uint32_t tessellationSubPatches(uint32_t split, PatchType type);

/// The highest unrounded edge level that adaptive levels at `params` (viewProjection, viewport,
/// adaptivePixels, displacementBound; no instance transform) ask for on `table`, computed on the
/// CPU as the control stage does (quintess_tess.glsl), over the edges in view (not wholly
/// outside one frustum plane) and in front of the eye, at most QUINTESS_TESS_MAX_SPLIT * 63; 1
/// when none is. Set maxLevel to it to draw every visible edge at its adaptive level.
float adaptiveLevelNeeded(const PatchTable& table, const TessellationParams& params);

/// Patch vertices (sub-patches, when split) per vkCmdDraw such that one draw tessellates at most
/// ~60,000 vertices at the highest level `params` can produce (adaptive: QUINTESS_TESS_MAX_LEVEL
/// per sub-patch), and at most 64 of them: the batches of CPU devices. lavapipe draws larger
/// tessellated draws wrongly (missing surface, other patches' triangles, aliased geometry-stage
/// inputs).
uint32_t tessellationPatchesPerDraw(const TessellationParams& params);
/// The same for a uniform level (`level` > 0) or adaptive levels (`level` <= 0).
uint32_t tessellationPatchesPerDraw(float level);
/// Whether the library batches tessellated draws on `device`: on CPU devices (lavapipe needs it,
/// and there the batches cost nothing), not on GPUs, where one draw call does it all.
bool batchesTessellatedDraws(const VulkanDeviceInfo& device);
/// Patch vertices per vkCmdDraw on `device`: tessellationPatchesPerDraw(params) where
/// batchesTessellatedDraws(device), else UINT32_MAX (one draw). What recordTessellatedDraw,
/// tessellateToMesh and the library's renderer use.
uint32_t tessellationPatchesPerDraw(const VulkanDeviceInfo& device, const TessellationParams& params);

/// Draws patch vertices [firstPatch, firstPatch + patchCount) of instances [firstInstance,
/// firstInstance + instanceCount) with vkCmdDraw(count, instances, first, firstInstance) in
/// batches of at most `patchesPerDraw` patch instances per draw, the patch vertex being
/// gl_VertexIndex (which includes `first`) and the instance gl_InstanceIndex. A patch vertex is
/// a patch, or with split patches (tessellationSplit K > 1) patch * tessellationSubPatches + sub
/// (tess.vert): pass counts multiplied by tessellationSubPatches. This is what
/// recordTessellatedDraw does after binding; stages of your own read the patch index from
/// gl_VertexIndex in the vertex stage (tess.vert), never from gl_PrimitiveID, which restarts at 0
/// in every draw.
void recordPatchDraws(VkCommandBuffer cmd, uint32_t firstPatch, uint32_t patchCount, uint32_t patchesPerDraw,
                      uint32_t instanceCount = 1, uint32_t firstInstance = 0);

/// Records the draw into the caller's command buffer, inside its render pass / dynamic
/// rendering, with viewport and scissor already set (dynamic state): binds the pipeline and the
/// set, pushes the constants and draws every patch of `table` (recordPatchDraws with
/// tessellationPatchesPerDraw(device, params) and params' instances: batches on CPU devices). The caller's own sets (1 and up)
/// and push constants (TessellationPipelineOptions) may be bound before or after.
void recordTessellatedDraw(VkCommandBuffer cmd, const GpuTessellator& tessellator, VkDescriptorSet set,
                           const GpuPatchTable& table, const TessellationParams& params);

/// Convenience (blocking): draws `table` into `target` and returns every vertex the evaluation
/// stage produced (one record per TES invocation; implementations may repeat vertices), every
/// patch whether in view or not. params.captureCapacity (0: enough for every patch at the
/// highest level `params` can produce, at least one patch's worth) sizes the capture buffer,
/// which is bound whole and so holds at most maxStorageBufferRange bytes: the patches are
/// captured in as many submissions as that needs (tessellateToMesh does the same), the vertices
/// come back in patch-group order, and a group that overflows is captured again in smaller
/// groups. Errors: a single patch that produces more vertices than the buffer holds, running out
/// of device memory (naming the buffer and its size). `displacement`: a buffer of uploadDisplacement
/// (the vertices are then the displaced ones), or none.
Result<std::vector<gpu::GpuTessVertex>> tessellateAndCapture(VulkanContext& ctx,
                                                            const GpuTessellator& tessellator,
                                                            const GpuPatchTable& table,
                                                            const OffscreenTarget& target,
                                                            TessellationParams params,
                                                            VkBuffer displacement = VK_NULL_HANDLE);

/// A tessellated mesh: triangles (surfaces) or segments (curves), indexed, vertices shared.
struct TessellatedMesh {
    bool lines = false;                 ///< BB curves: `indices` holds 2 per segment
    /// Vertex positions: one per patch corner, per tessellated point of a patch edge (shared by
    /// the edge's patches) and per inner tessellated point.
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec3> normals;    ///< unit; zero for curves
    std::vector<uint32_t> indices;      ///< 3 per triangle (or 2 per segment)
    /// Per index: the patch and the (u, v) of that primitive corner in it, as the evaluation
    /// stage had them (float gl_TessCoord). A vertex shared by patches has one coordinate per
    /// patch, which is what its face-varying attributes are evaluated at (tessellatedAttributes).
    std::vector<PatchCoord> cornerCoords;
    size_t capturedPrimitives = 0;      ///< what the geometry stage saw
    size_t duplicatePrimitives = 0;     ///< primitives seen more than once (dropped)
};

/// Draws `table` through a capturePrimitives tessellator (blocking; uploads the table itself,
/// drawing in batches of patches, and captures in as many submissions as the device's
/// maxStorageBufferRange needs, so any patch count and level fit) and returns the primitives
/// as an indexed mesh whose vertices are shared by topology, not by distance: one vertex per
/// patch corner (the control point it interpolates, shared by the corner's patches), one per
/// tessellated point of a patch edge (both patches of an edge tessellate it with the same level,
/// so their k-th points along it are one vertex, with the position and normal of the edge's
/// patch of lower index; across a crease the two normals differ and the vertex keeps that
/// patch's), one per inner point. A closed patch table therefore gives a closed mesh at every
/// level: every edge in exactly two triangles. Degenerate and repeated primitives are dropped.
/// `weldTolerance` is unused (vertices used to be welded by distance); kept for source
/// compatibility.
Result<TessellatedMesh> tessellateToMesh(VulkanContext& ctx, const GpuTessellator& tessellator,
                                         const PatchTable& table, TessellationParams params,
                                         double weldTolerance);
/// The same, displaced by `displacement` (null: not displaced; errors: uploadDisplacement's).
/// Edge and corner vertices are displaced from their owner patch's data (the patch of lower
/// index across a smooth edge), so the displaced mesh stays closed wherever the undisplaced
/// one does, UV seams included; across a crease the two normals differ and so do the points.
Result<TessellatedMesh> tessellateToMesh(VulkanContext& ctx, const GpuTessellator& tessellator,
                                         const PatchTable& table, TessellationParams params,
                                         const Displacement* displacement);

/// Host memory the results of a tessellation at `params`' uniform level need, about, in bytes:
/// for tessellateToMesh (`mesh`) the captured primitives and the indexed mesh built from them
/// with its vertex maps, else tessellateAndCapture's captured vertices. 0 for adaptive levels,
/// which depend on the control points: see the overload below.
uint64_t tessellationHostBytes(PatchType type, uint32_t patchCount, const TessellationParams& params, bool mesh);
/// The same for `table`, adaptive levels included: there, an upper bound, every patch taken at
/// the highest level its edges can get at `params` (edges out of view counted, an edge reaching
/// behind the eye at the highest level). tessellateToMesh checks it before any GPU work.
uint64_t tessellationHostBytes(const PatchTable& table, const TessellationParams& params, bool mesh);

/// Host memory available to this process in bytes: env QUINTESS_HOST_MEMORY_LIMIT (a byte count
/// as parseByteCount reads it, to pretend a smaller machine) when set, else /proc/meminfo's
/// MemAvailable, else the available physical pages (sysconf); 0 where unknown. Errors: a
/// malformed QUINTESS_HOST_MEMORY_LIMIT.
Result<uint64_t> availableHostMemory();

/// Error when `needBytes` exceed availableHostMemory(), naming `who`, `what` needs the memory,
/// both sizes and where the available figure came from; ok when it fits or is unknown.
/// tessellateToMesh checks tessellationHostBytes(table, ...) this way before any GPU work, at
/// uniform and adaptive levels; tessellateAndCapture checks uniform levels only (it has no control
/// points on the host to bound adaptive ones).
Status checkHostMemory(const std::string& who, const std::string& what, uint64_t needBytes);

/// One attribute of a tessellated mesh, face-varying: `values` holds `components` values per
/// entry, `indices` one entry per mesh index (TessellatedMesh::indices). Every entry belongs to
/// one mesh vertex, and a vertex has several entries only where its primitives' values differ
/// (a seam: OBJ writes them as several `vt` of one `v`).
struct TessellatedAttribute {
    std::string name;             ///< the patch table's attribute name ("uv", "color", ...)
    uint32_t components = 0;      ///< values per entry
    std::vector<double> values;   ///< components values per entry
    std::vector<uint32_t> indices;///< per mesh index: its entry
};

/// The attributes of `table` on a mesh that tessellateToMesh made from it, in the table's
/// order: each corner's values are evaluateAttribute at its cornerCoords (the interpolation
/// the GPU stage does, evaluated on the CPU in double). Two corners of one vertex share an
/// entry when their values agree within 1e-6 of the attribute's largest magnitude (at least 1):
/// the two patches of an edge see its points at float coordinates that differ by a rounding,
/// so their values differ by ~1e-7 where the attribute is continuous; a seam differs by more.
std::vector<TessellatedAttribute> tessellatedAttributes(const TessellatedMesh& mesh, const PatchTable& table);

} // namespace quintess
