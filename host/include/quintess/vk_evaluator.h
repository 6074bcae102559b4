// quintess — Vulkan compute evaluator for every patch type (float), OpenSubdiv EvalPatches style:
// a patch table on the GPU (vk_patch_table.h), a coordinate buffer, and output buffer
// descriptors (offset, length, stride, in floats) so results can go straight into a caller's
// interleaved vertex buffer.
//
// Buffer layouts (std430, shaders/quintess_shared.h), besides the patch table's:
//   coordinates      GpuPatchCoord {uint patchIndex; float u, v; uint pad;} (16 bytes)
//   outputs          float arrays; element i at [offset + i*stride, +3)
//   attribute outputs float arrays; element i at [offset + i*stride, +components)
// Attributes (PatchTable::attributes, GpuPatchTable::attributeValues) are interpolated as on the
// CPU (evaluatePatchAttributes): linearly on triangle patches, with the rational basis on BB
// patches; within 1e-6 of the CPU in attribute units for values of magnitude about 1.
// Accuracy against the double CPU evaluator: positions within ~1e-7 of the bounding-box
// diagonal, normals within ~1e-5 rad on random nets. The pipeline for a patch type and output
// set is created by the first recordEvaluatePatches that needs it (docs/PERFORMANCE.md: rates).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "quintess/evaluate.h"
#include "quintess/vk_patch_table.h"
#include "quintess/vk_pipelines.h"

namespace quintess {

/// Uploads `count` coordinates as GpuPatchCoord (device-local). Error if a patch index is out of
/// range for `table` (count may be 0: the buffer then holds one dummy element), or if the buffer
/// would exceed maxStorageBufferRange or the device memory.
Result<GpuBuffer> uploadPatchCoords(VulkanContext& ctx, const GpuPatchTable& table,
                                    const PatchCoord* coords, size_t count);

/// Where one output goes, in floats: element i is written to buffer[offset + i*stride, +length).
/// length must be 3 (attribute outputs: the attribute's components). A null buffer skips the output.
struct GpuBufferDescriptor {
    /// Destination buffer (a storage buffer); VK_NULL_HANDLE skips this output.
    VkBuffer buffer = VK_NULL_HANDLE;
    /// Index (in floats) of element 0.
    uint32_t offset = 0;
    /// Floats written per element; must be 3 (attribute outputs: the attribute's components).
    uint32_t length = 3;
    /// Distance (in floats) between consecutive elements.
    uint32_t stride = 3;
};

/// Where the values of one attribute (PatchTable::attributes) go.
struct GpuAttributeOutput {
    /// Index into PatchTable::attributes (and GpuPatchTable::attributes).
    uint32_t attribute = 0;
    /// Its layout; length: the attribute's components. A null buffer skips it.
    GpuBufferDescriptor desc;
};

/// Most attribute outputs one recordEvaluatePatches call takes (one dispatch and descriptor set
/// each).
constexpr uint32_t kMaxGpuAttributeOutputs = 8;

/// Output buffers of recordEvaluatePatches; outputs with a null buffer are skipped.
struct GpuEvalOutputs {
    /// Position, first partials, unit normal and second partials.
    ///@{
    GpuBufferDescriptor position, du, dv, normal, duu, duv, dvv;
    ///@}
    /// Attribute outputs (attributeCount of them, at most kMaxGpuAttributeOutputs; may be null
    /// when 0).
    ///@{
    const GpuAttributeOutput* attributes = nullptr;
    uint32_t attributeCount = 0;
    ///@}
};

/// The evaluator's pipelines, made on first use (internal to the library).
struct GpuEvaluatorPipelines;

/// The compute pipelines and a descriptor pool for the sets that recordEvaluatePatches allocates.
/// A move-only owner (GpuBuffer says what that means): it releases everything in its destructor.
struct GpuEvaluator {
    /// Descriptor set and pipeline layout of evaluate.comp.
    StorageLayout layout;
    /// Descriptor set and pipeline layout of evaluate_texel.comp: bindings 0 and 1 uniform texel
    /// buffers (GpuPatchTable::controlPointTexels, controlIndexTexels), the others as in layout.
    StorageLayout texelLayout;
    /// Pipelines specialized per patch type and output mask, and the attribute pipeline, each
    /// created by the first recordEvaluatePatches that needs it (lavapipe: tens of ms each).
    std::shared_ptr<GpuEvaluatorPipelines> pipelines;
    /// Pool of the descriptor sets of recordEvaluatePatches (maxBatches sets).
    VkDescriptorPool pool = VK_NULL_HANDLE;
    /// Sets allocated since the last resetGpuEvaluator.
    uint32_t setsInUse = 0;
    GpuBuffer dummy; ///< bound to disabled outputs (no nullDescriptor feature needed)
    /// Descriptor set and pipeline layout of evaluate_attributes.comp (all storage buffers).
    StorageLayout attributeLayout;
    /// Pool of the attribute outputs' descriptor sets (maxBatches * kMaxGpuAttributeOutputs).
    VkDescriptorPool attributePool = VK_NULL_HANDLE;
    /// The context that releases the pools and pipelines (the buffer and layouts release
    /// themselves); null: owns none.
    VulkanContext* context = nullptr;

    GpuEvaluator() = default;
    GpuEvaluator(const GpuEvaluator&) = delete;
    GpuEvaluator& operator=(const GpuEvaluator&) = delete;
    /// Takes other's handles; other is left empty.
    GpuEvaluator(GpuEvaluator&& other) noexcept { swap(other); }
    /// Releases what this held, then takes other's handles.
    GpuEvaluator& operator=(GpuEvaluator&& other) noexcept;
    ~GpuEvaluator();
    /// Exchanges the two owners' contents.
    void swap(GpuEvaluator& other) noexcept;
};

/// maxBatches: how many recordEvaluatePatches calls may be outstanding between resets.
Result<GpuEvaluator> createGpuEvaluator(VulkanContext& ctx, uint32_t maxBatches = 64);
/// Releases the evaluator now (also what its destructor does); idempotent. Precondition (as for
/// the destructor): no pending command buffer uses its pipelines or sets.
void destroyGpuEvaluator(VulkanContext& ctx, GpuEvaluator& evaluator);
/// How many pipelines the evaluator has made so far for patches of `type` on one path
/// (`texel`: through the table's texel views; else through its storage buffers): one per
/// output mask used. For statistics and tests.
size_t gpuEvaluatorPipelineCount(const GpuEvaluator& evaluator, PatchType type, bool texel);

/// Records the evaluation of `count` coordinates into `cmd` (a compute-capable command buffer
/// in the recording state), followed by nothing: the caller adds the barrier its consumer needs
/// (e.g. recordHostReadBarrier, or SHADER_WRITE -> VERTEX_ATTRIBUTE_READ). Allocates one
/// descriptor set from the evaluator; free them with resetGpuEvaluator once the command
/// buffers have completed. Reads the control points through the table's texel views where it
/// has them, through its storage buffers otherwise; binds the pipeline specialized for the
/// table's type and the requested outputs, creating it on first use (the evaluator is not
/// thread-safe). Each attribute output is one more dispatch (evaluate_attributes.comp) and
/// descriptor set. No outputs or count 0: records nothing. Errors: a descriptor with length != 3,
/// an attribute index out of range or a length other than its components, more than
/// kMaxGpuAttributeOutputs attribute outputs,
/// the pool exhausted, pipeline creation failing, more
/// coordinates than one dispatch can cover (maxComputeWorkGroupCount[0] * 64).
Status recordEvaluatePatches(VulkanContext& ctx, GpuEvaluator& evaluator, VkCommandBuffer cmd,
                             const GpuPatchTable& table, VkBuffer coords, uint32_t count,
                             const GpuEvalOutputs& outputs);
Status resetGpuEvaluator(VulkanContext& ctx, GpuEvaluator& evaluator);

/// Convenience (blocking): the CPU evaluator's interface on the GPU. Uploads the coordinates,
/// evaluates, reads back and converts to double into the EvalOutputs of evaluate.h. Large counts
/// go in batches that fit one dispatch and one storage-buffer binding; the coordinate and output
/// buffers (16 bytes, and 12 bytes per requested output and 4 per attribute component per
/// coordinate of a batch) are allocated
/// once. Out of device memory is an Error naming the buffer and its size; the context and the
/// evaluator stay usable. Resets the evaluator (resetGpuEvaluator) when done.
Status evaluatePatchesGpu(VulkanContext& ctx, GpuEvaluator& evaluator, const GpuPatchTable& table,
                          const PatchCoord* coords, size_t count, const EvalOutputs& outputs);

} // namespace quintess
