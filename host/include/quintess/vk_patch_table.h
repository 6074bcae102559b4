// quintess — a PatchTable on the GPU, the input of the compute evaluator (vk_evaluator.h), the
// tessellation pipelines (vk_tessellation.h) and the renderer (render.h).
//
// Buffer layouts (std430, shaders/quintess_shared.h):
//   control points   vec4 per point, homogeneous (w x, w y, w z, w), PatchTable order
//   control indices  uint, pointsPerPatch(type) per patch (21 / 16 / 4), then a few zeros
//   texel views      of the two buffers above (RGBA32F points, RGBA32UI indices), read by the
//                    compute evaluator where the device has them (evaluate_texel.comp)
//   attribute values float, every PatchTable::attributes entry's values one after the other
#pragma once

#include <cstdint>
#include <vector>

#include "quintess/patch_table.h"
#include "quintess/vk_buffers.h"

namespace quintess {

/// A PatchTable on the GPU (device-local, float). A move-only owner (GpuBuffer says what that
/// means): it releases its buffers and views in its destructor.
struct GpuPatchTable {
    /// Patch type of the uploaded table.
    PatchType type = PatchType::QuinticTriangle;
    /// Number of patches.
    uint32_t patchCount = 0;
    GpuBuffer controlPoints;  ///< vec4 per control point
    /// uint, pointsPerPatch(type) per patch, then QUINTESS_INDEX_TEXEL_PADDING zeros rounded up to a
    /// multiple of 4 (quintess_shared.h; for the texel view), then the edge table that the
    /// tessellation evaluation stages read for bit-identical shared edges (its layout:
    /// quintess_shared.h). Bind it whole (VK_WHOLE_SIZE): the stages find the table from its end.
    GpuBuffer controlIndices;
    /// R32G32B32A32_SFLOAT uniform texel buffer view of controlPoints, which the compute
    /// evaluator reads through (evaluate_texel.comp; faster than storage-buffer reads on CPU
    /// implementations). VK_NULL_HANDLE where the device cannot have it (maxTexelBufferElements,
    /// format support): the evaluator then reads the storage buffers (evaluate.comp). Replace
    /// controlPoints or controlIndices and both views must go (set them to VK_NULL_HANDLE).
    VkBufferView controlPointTexels = VK_NULL_HANDLE;
    /// R32G32B32A32_UINT uniform texel buffer view of controlIndices (four indices per texel), or
    /// VK_NULL_HANDLE as for controlPointTexels.
    VkBufferView controlIndexTexels = VK_NULL_HANDLE;
    /// The values of every attribute (PatchTable::attributes, converted to float), attribute
    /// after attribute; an empty GpuBuffer when the table has none. Read by the compute
    /// evaluator's attribute outputs (GpuEvalOutputs::attributes).
    GpuBuffer attributeValues;
    /// Where each attribute is in attributeValues.
    struct Attribute {
        uint32_t components = 0; ///< PatchAttribute::components
        uint32_t offset = 0;     ///< index (in floats) of the attribute's first value
    };
    /// One per PatchTable::attributes entry, in its order.
    std::vector<Attribute> attributes;
    /// The context that releases the texel views (the buffers release themselves); null: owns
    /// no views.
    VulkanContext* context = nullptr;

    GpuPatchTable() = default;
    GpuPatchTable(const GpuPatchTable&) = delete;
    GpuPatchTable& operator=(const GpuPatchTable&) = delete;
    /// Takes other's handles; other is left empty.
    GpuPatchTable(GpuPatchTable&& other) noexcept { swap(other); }
    /// Releases what this held, then takes other's handles.
    GpuPatchTable& operator=(GpuPatchTable&& other) noexcept;
    ~GpuPatchTable();
    /// Exchanges the two owners' contents.
    void swap(GpuPatchTable& other) noexcept;
};

/// Uploads the table's control points (converted to float) and indices. The table must be
/// valid (validatePatchTable); the error names the first problem otherwise. A table whose points
/// or indices do not fit one storage-buffer binding (maxStorageBufferRange) is an error before
/// anything is allocated; out of device memory is an error naming the buffer, its size and the
/// heap or limit (allocateDeviceMemory). Nothing stays allocated after an error.
Result<GpuPatchTable> uploadPatchTable(VulkanContext& ctx, const PatchTable& table);
/// Releases the table now (also what its destructor does); idempotent.
void destroyGpuPatchTable(VulkanContext& ctx, GpuPatchTable& table);

} // namespace quintess
