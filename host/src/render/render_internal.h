// Internal: what the files of host/src/render share.
#pragma once

#include <vector>

#include "quintess/render.h"
#include "quintess/vk_buffers.h"
#include "quintess/vk_patch_table.h"
#include "quintess/vk_pipelines.h"

namespace quintess {

/// PatchRenderer::uvOffset of a table without "uv" (render_tese_main.glsl tests for it).
constexpr uint32_t kNoAttribute = 0xFFFFFFFFu;

struct PatchRenderer {
    VulkanContext* ctx = nullptr;
    BoundingBox box;
    /// Bindings QUINTESS_BINDING_CONTROL_POINTS and QUINTESS_BINDING_CONTROL_INDICES of the render set.
    GpuPatchTable patches;
    uint32_t netVertexCount = 0;
    GpuBuffer edgeJump, netLines;
    /// Bindings QUINTESS_RENDER_BINDING_ATTRIBUTES and _TEXTURE where the table has no attributes
    /// or no texture was given: one zero word, so that the set is complete.
    GpuBuffer emptyAttributes, texture;
    /// Binding QUINTESS_RENDER_BINDING_DISPLACEMENT: uploadDisplacement's buffer, or a zero header
    /// (displacement off).
    GpuBuffer displacement;
    float displacementBound = 0.0f; ///< displacementBound of the displacement (adaptive levels)
    /// Where "uv" and "color" are in patches.attributeValues: uvOffset kNoAttribute and
    /// colorComponents 0 where absent.
    uint32_t uvOffset = kNoAttribute, colorOffset = 0, colorComponents = 0;
    uint32_t textureWidth = 0, textureHeight = 0;
    StorageLayout layout;
    StorageSet set;
    VkPipeline surface = VK_NULL_HANDLE;   ///< fill (isolines for curves)
    VkPipeline wireframe = VK_NULL_HANDLE; ///< polygon mode LINE (surfaces only)
    VkPipeline net = VK_NULL_HANDLE;       ///< LINE_LIST of the control net
    // Automatic curvature ranges (2nd, 98th percentile) for H and K.
    double meanLo = 0, meanHi = 0, gaussLo = 0, gaussHi = 0;
};

namespace render {

/// Angle between the two patches' normals at QUINTESS_RENDER_EDGE_SAMPLES points along every edge of
/// every triangle patch ([patch][edge][sample]); -1 where there is no G1 neighbour.
std::vector<float> computeEdgeJumps(const PatchTable& table);

/// Control polygon as LINE_LIST vertices (homogeneous). Gregory triangles: the net of the quintic
/// with mean twists, plus a segment joining each corner's two twist copies.
std::vector<glm::vec4> controlNetLines(const PatchTable& table);

/// Percentile range of H (mean) or K (Gaussian) over a grid on every patch.
void curvaturePercentiles(const PatchTable& table, bool gaussian, double* lo, double* hi);

/// Finds the attributes of the uv, color and texture modes (PatchRenderer::uvOffset, ...) and
/// uploads the placeholder buffer and `texture` (checked: checkTexture; null: none).
Status uploadShadingData(VulkanContext& ctx, PatchRenderer& r, const PatchTable& table, const Image* texture);

/// Uploads `displacement` (null: a header that turns displacement off) into r.displacement.
Status uploadDisplacementData(VulkanContext& ctx, PatchRenderer& r, const PatchTable& table,
                              const Displacement* displacement);

/// Turbo colour map (the same polynomial as shaders/render_colormap.glsl).
glm::vec3 turbo(double t);

} // namespace render
} // namespace quintess
