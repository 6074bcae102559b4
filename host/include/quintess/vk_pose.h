// quintess — the local G1 construction of an animated mesh as a Vulkan compute pass: a PosePlan
// (pose_plan.h, G1Construction::Local) on the GPU, so that a renderer's frame is
// skinning pass -> construction pass -> tessellation draw, with nothing read back.
//
//   Result<GpuPosePlan> gpuPlan = createGpuPosePlan(ctx, plan);             // once
//   Result<GpuPatchTable> table = uploadPatchTable(ctx, plan.restTable());  // once
//   per frame, in the frame's command buffer:
//     ... the renderer's skinning pass writes the posed vertices (float) ...
//     recordPosePatches(ctx, *gpuPlan, cmd, {positions}, *table);
//     ... tessellated draws / recordEvaluatePatches read table's control points ...
//
// The pass runs the five passes of the CPU construction (sectors, vertices, edge ends, edges,
// half-edges) in float, one dispatch each: the control points are those of PosePlan::update on
// the same positions to within about 5e-8 of the bounding-box diagonal (an ulp or two of the
// coordinates). Every decision was taken by the plan, so nothing pops between frames.
//
// Buffer layouts (std430, shaders/quintess_shared.h): positions and corner normals are float
// arrays addressed like GpuBufferDescriptor (element i is xyz at offset + i * stride, in floats;
// stride 3 or 4 typical); the control points are the GpuPatchTable's (vec4, w = 1).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "quintess/pose_plan.h"
#include "quintess/vk_evaluator.h"
#include "quintess/vk_patch_table.h"
#include "quintess/vk_pipelines.h"
#include "quintess_shared.h"

namespace quintess {

/// What a recorded pose reads: element i of `positions` is vertex i's posed position, element c
/// of `cornerNormals` (3 per triangle, triangle t's corners at 3t, 3t + 1, 3t + 2) its normal.
/// Each buffer must hold offset + (n - 1) * stride + 3 floats for its n elements.
struct GpuPoseInputs {
    /// One position per vertex of the plan (required).
    GpuBufferDescriptor positions;
    /// One normal per triangle corner: required where the plan needsNormals(), ignored otherwise.
    GpuBufferDescriptor cornerNormals;
};

/// The barriers recordPosePatches records around its passes (a global memory barrier each).
struct GpuPoseBarriers {
    /// Stages and accesses of the caller's writes of the inputs (its skinning pass, an upload)
    /// that the pass waits for and reads. The caller may overwrite the inputs after the pass
    /// without a barrier of its own for these stages: the closing barrier waits for the reads.
    VkPipelineStageFlags inputStages = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
    /// See inputStages.
    VkAccessFlags inputAccess = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    /// Stages and accesses that read the control points after the pass (and read the previous
    /// pose's before it: the pass waits for them before it writes). 0: every stage that may read
    /// them on this context: vertex, tessellation and geometry (where enabled), fragment and
    /// compute shaders and transfers.
    VkPipelineStageFlags outputStages = 0;
    /// See outputStages; 0: shader and transfer reads.
    VkAccessFlags outputAccess = 0;
};

/// The buffers one recorded pose was bound to, and their descriptor set (GpuPosePlan::bindings).
struct GpuPoseBinding {
    /// The positions, corner normals and control-point buffers of the set.
    ///@{
    VkBuffer positions = VK_NULL_HANDLE, cornerNormals = VK_NULL_HANDLE, controlPoints = VK_NULL_HANDLE;
    ///@}
    /// The descriptor set (and its pool).
    StorageSet set;
};

/// A PosePlan of the local construction on the GPU (createGpuPosePlan). A move-only owner
/// (GpuBuffer says what that means): it releases its buffers, pipelines, descriptor sets and
/// queries in its destructor.
struct GpuPosePlan {
    /// The plan's sizes: vertices, triangles, edges, sectors and control points.
    ///@{
    uint32_t vertexCount = 0, triangleCount = 0, edgeCount = 0, sectorCount = 0, controlPointCount = 0;
    ///@}
    /// Whether poses supply corner normals (PosePlan::needsNormals).
    bool needsNormals = false;
    /// The plan's index arrays (one uint buffer, sections as in params), sector tilts
    /// (vec4) and edge ends (GpuPoseEnd).
    ///@{
    GpuBuffer plan, tilts, ends;
    ///@}
    /// Scratch of one pose: GpuPoseSector per sector, (eps, umbilic) per vertex (Fitted rule),
    /// the tangent vector per edge end (vec4).
    ///@{
    GpuBuffer sectors, vertexFit, tangents;
    ///@}
    /// The push constants every dispatch starts from (counts, the plan buffer's sections).
    gpu::GpuPoseParams params{};
    /// Descriptor set and pipeline layout of the passes' stages.
    StorageLayout layout;
    /// One pipeline per pass, specialized for the plan's normal mode and length rule.
    VkPipeline pipelines[QUINTESS_POSE_PASS_COUNT] = {};
    /// Descriptor sets made by recordPosePatches, one per combination of input and control-point
    /// buffers, reused while those buffers are the same; at most maxBindings.
    std::vector<GpuPoseBinding> bindings;
    /// See bindings.
    uint32_t maxBindings = 8;
    /// Host copies for posePatchesGpu: each corner's sector and vertex.
    ///@{
    std::vector<uint32_t> cornerSector;
    std::vector<std::array<uint32_t, 3>> triangles;
    ///@}
    /// posePatchesGpu's host-visible buffers (made on its first call) and timestamp queries.
    ///@{
    GpuBuffer hostPositions, hostNormals, hostPoints, hostSectors;
    VkQueryPool timestamps = VK_NULL_HANDLE;
    ///@}
    /// Nanoseconds per timestamp tick (0: the queue has no timestamps).
    double timestampPeriod = 0.0;
    /// The context that releases the pipelines and queries (buffers, layout and sets release
    /// themselves); null: owns none.
    VulkanContext* context = nullptr;

    GpuPosePlan() = default;
    GpuPosePlan(const GpuPosePlan&) = delete;
    GpuPosePlan& operator=(const GpuPosePlan&) = delete;
    /// Takes other's handles; other is left empty.
    GpuPosePlan(GpuPosePlan&& other) noexcept { swap(other); }
    /// Releases what this held, then takes other's handles.
    GpuPosePlan& operator=(GpuPosePlan&& other) noexcept;
    ~GpuPosePlan();
    /// Exchanges the two owners' contents.
    void swap(GpuPosePlan& other) noexcept;
};

/// Uploads the arrays of `plan` and creates the pipelines of its passes (lavapipe: tens of ms
/// each). Errors: a plan of the global construction (the compute construction is the local
/// one), a plan with Loop normals (computed per pose on the CPU only), a device with fewer than
/// QUINTESS_POSE_BINDING_COUNT storage buffers per stage, buffers larger than maxStorageBufferRange,
/// out of device memory; nothing stays allocated then. `maxBindings`: see GpuPosePlan::bindings.
Result<GpuPosePlan> createGpuPosePlan(VulkanContext& ctx, const PosePlan& plan, uint32_t maxBindings = 8);
/// Releases the plan now (also what its destructor does); idempotent. Precondition (as for the
/// destructor): no pending command buffer uses it.
void destroyGpuPosePlan(VulkanContext& ctx, GpuPosePlan& plan);

/// Records the construction of one pose into `cmd` (a compute-capable command buffer in the
/// recording state, outside a render pass): a barrier after the caller's writes of the inputs
/// (`barriers`), the five passes with a barrier after each, and a closing barrier before the
/// readers of the control points. Writes every control point of `table`, which must be
/// uploaded from the plan's restTable() (uploadPatchTable); its indices are not touched. Binds
/// a descriptor set of the plan, made on first use of this combination of buffers; destroying
/// one of those buffers requires resetGpuPosePlan first. Errors: a missing or malformed
/// descriptor (length != 3, stride < 3), missing corner normals for a plan that needs them, a
/// table of another size or type, all maxBindings sets in use. The plan's scratch is shared by
/// every recorded pose, so poses of one plan run one after the other (the barriers see to it).
Status recordPosePatches(VulkanContext& ctx, GpuPosePlan& plan, VkCommandBuffer cmd, const GpuPoseInputs& inputs,
                         const GpuPatchTable& table, const GpuPoseBarriers& barriers = {});

/// Frees the descriptor sets of recordPosePatches. Precondition: no command buffer that uses
/// them is pending.
void resetGpuPosePlan(VulkanContext& ctx, GpuPosePlan& plan);

/// What posePatchesGpu measured (PoseReport's fields that the local construction has).
struct GpuPoseReport {
    /// Corners whose triangle faces away from their normal at this pose (PoseReport).
    uint32_t foldedCorners = 0;
    /// The vertex of the first folded corner (meaningful when foldedCorners > 0).
    uint32_t firstFoldedVertex = 0;
    /// GPU time of the five passes in microseconds (timestamps); negative where the queue has no
    /// timestamps.
    double gpuMicroseconds = -1.0;
};

/// Convenience (blocking): PosePlan::update on the GPU. Uploads `positions` (and the corner
/// normals, 3 per triangle, for plans that need them) converted to float, records the pass on
/// `gpuTable` (uploaded from the plan's restTable()), and reads the control points back into
/// `table` (a copy of restTable()), together with the source data (points, the sector normals
/// per corner) as PosePlan::update writes them. Errors as PosePlan::update (sizes, non-finite
/// values naming the vertex, a table that does not come from the plan) and recordPosePatches.
Status posePatchesGpu(VulkanContext& ctx, GpuPosePlan& plan, const GpuPatchTable& gpuTable,
                      std::span<const glm::dvec3> positions, std::span<const glm::dvec3> cornerNormals,
                      PatchTable& table, GpuPoseReport* report = nullptr);

} // namespace quintess
