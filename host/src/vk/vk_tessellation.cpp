// Tessellation pipelines for every patch type (vk_tessellation.h); shaders: tess.vert,
// tess.tesc, tess_{triangle,quad,isoline}.tese, tess.frag.
#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

#include "quintess/vk_tessellation.h"
#include "quintess/vk_commands.h"
#include "vk_internal.h"

namespace quintess {
namespace {

constexpr VkShaderStageFlags kStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT |
                                       VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT | VK_SHADER_STAGE_GEOMETRY_BIT |
                                       VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr uint32_t kBindings = QT_BINDING_PRIMITIVES + 1;
constexpr VkDeviceSize kCaptureHeader = 16;

const char* evaluationShader(PatchType type) {
    switch (type) {
    case PatchType::QuinticTriangle:
    case PatchType::GregoryTriangle: return "tess_triangle.tese";
    case PatchType::BBSurface: return "tess_quad.tese";
    case PatchType::BBCurve: return "tess_isoline.tese";
    }
    return "";
}

} // namespace

Result<GpuTessellator> createGpuTessellator(VulkanContext& ctx, const TessellationPipelineOptions& o) {
    GpuTessellator t;
    t.type = o.type;
    t.capturePrimitives = o.capturePrimitives;
    if (o.capturePrimitives && !ctx.info.enabled.geometryShader)
        return Error{"capturePrimitives needs the geometryShader feature, which device '" + ctx.info.name +
                     "' lacks"};
    Result<StorageLayout> layout = createStorageLayout(ctx, kBindings, kStages, sizeof(gpu::GpuTessParams));
    if (!layout) return layout.error();
    t.layout = *layout;
    TessellationPipelineDesc d;
    d.layout = t.layout.layout;
    d.vertexShader = "tess.vert";
    d.controlShader = "tess.tesc";
    d.evaluationShader = evaluationShader(o.type);
    d.fragmentShader = "tess.frag";
    if (o.capturePrimitives) {
        // Capture only: the geometry stage emits nothing, so no fragment stage (whose inputs
        // would then have no producer).
        d.geometryShader = o.type == PatchType::BBCurve ? "tess_capture_lines.geom" : "tess_capture.geom";
        d.fragmentShader = {};
        d.fragmentModule = VK_NULL_HANDLE;
    }
    d.fragmentModule = o.fragmentShader;
    d.polygonMode = o.polygonMode;
    d.colorFormat = o.colorFormat;
    d.depthFormat = o.depthFormat;
    d.renderPass = o.renderPass;
    d.subpass = o.subpass;
    Result<VkPipeline> pipeline = createTessellationPipeline(ctx, d);
    if (!pipeline) {
        destroyGpuTessellator(ctx, t);
        return pipeline.error();
    }
    t.pipeline = *pipeline;
    Result<GpuBuffer> dummy = createBuffer(ctx, kCaptureHeader + sizeof(gpu::GpuTessVertex),
                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal,
                                           "the tessellator's placeholder capture buffer");
    if (!dummy) {
        destroyGpuTessellator(ctx, t);
        return dummy.error();
    }
    t.dummyCapture = *dummy;
    // Zero: a primitive capture stage bound to the dummy then sees capacity 0 and writes nothing.
    const std::vector<uint8_t> zeros(size_t(t.dummyCapture.size), 0);
    Status zeroed = uploadBuffer(ctx, t.dummyCapture, zeros.data(), zeros.size());
    if (!zeroed) {
        destroyGpuTessellator(ctx, t);
        return zeroed.error();
    }
    return t;
}

void destroyGpuTessellator(VulkanContext& ctx, GpuTessellator& t) {
    if (t.pipeline) vkDestroyPipeline(ctx.device, t.pipeline, nullptr);
    destroyStorageLayout(ctx, t.layout);
    destroyBuffer(ctx, t.dummyCapture);
    t = GpuTessellator{};
}

Result<StorageSet> createTessellationSet(VulkanContext& ctx, const GpuTessellator& t, const GpuPatchTable& table,
                                         VkBuffer capture, VkBuffer primitives) {
    if (table.type != t.type) return Error{"createTessellationSet: the patch table's type differs from the pipeline's"};
    const VkBuffer buffers[kBindings] = {table.controlPoints.buffer, table.controlIndices.buffer,
                                         capture ? capture : t.dummyCapture.buffer,
                                         primitives ? primitives : t.dummyCapture.buffer};
    return createStorageSet(ctx, t.layout, buffers);
}

gpu::GpuTessParams tessellationPushConstants(const TessellationParams& p, PatchType type) {
    gpu::GpuTessParams g{};
    // glm is column-major: row i of M is (M[0][i], M[1][i], M[2][i], M[3][i]).
    const glm::mat4 rows = glm::transpose(p.viewProjection);
    g.viewProjRow0 = rows[0];
    g.viewProjRow1 = rows[1];
    g.viewProjRow2 = rows[2];
    g.viewProjRow3 = rows[3];
    g.viewport = {p.viewport.x, p.viewport.y, 0.0f, 0.0f};
    g.uniformLevel = p.uniformLevel;
    g.adaptivePixels = p.adaptivePixels;
    g.patchType = uint32_t(type);
    g.captureCapacity = p.captureCapacity;
    return g;
}

void recordTessellatedDraw(VkCommandBuffer cmd, const GpuTessellator& t, VkDescriptorSet set,
                           const GpuPatchTable& table, const TessellationParams& params) {
    const gpu::GpuTessParams push = tessellationPushConstants(params, t.type);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, t.pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, t.layout.layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, t.layout.layout, kStages, 0, sizeof(push), &push);
    vkCmdDraw(cmd, table.patchCount, 1, 0, 0); // one vertex = one patch: gl_PrimitiveID = patch index
}

Result<std::vector<gpu::GpuTessVertex>> tessellateAndCapture(VulkanContext& ctx, const GpuTessellator& t,
                                                            const GpuPatchTable& table,
                                                            const OffscreenTarget& target,
                                                            TessellationParams params) {
    if (params.captureCapacity == 0) {
        // Level 64 everywhere: a triangle has at most ~3.2k distinct vertices, a quad ~4.3k.
        const float level = params.adaptivePixels > 0 ? 64.0f : std::min(64.0f, params.uniformLevel);
        const uint32_t perPatch = uint32_t((level + 3) * (level + 3));
        params.captureCapacity = std::max(1024u, std::min(table.patchCount * perPatch, 1u << 24));
        // The capture buffer is bound whole: no more than one storage-buffer binding holds.
        const VkDeviceSize fit = (ctx.info.limits.maxStorageBufferRange - kCaptureHeader) / sizeof(gpu::GpuTessVertex);
        params.captureCapacity = uint32_t(std::min<VkDeviceSize>(params.captureCapacity, fit));
    }
    for (int attempt = 0; attempt < 2; ++attempt) {
        const VkDeviceSize bytes = kCaptureHeader + VkDeviceSize(params.captureCapacity) * sizeof(gpu::GpuTessVertex);
        const std::string what = "tessellateAndCapture: vertex capture buffer (" +
                                 std::to_string(params.captureCapacity) + " vertices)";
        QT_TRY(vk::checkStorageBufferRange(ctx, bytes, what));
        Result<GpuBuffer> capture = createBuffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::HostVisible,
                                                 what);
        if (!capture) return capture.error();
        Result<StorageSet> set = createTessellationSet(ctx, t, table, capture->buffer);
        if (!set) {
            destroyBuffer(ctx, *capture);
            return set.error();
        }
        auto cleanup = [&] {
            destroyStorageSet(ctx, *set);
            destroyBuffer(ctx, *capture);
        };
        const float clear[4] = {0, 0, 0, 1};
        Status s = submitOneShot(ctx, [&](VkCommandBuffer cmd) {
            vkCmdFillBuffer(cmd, capture->buffer, 0, kCaptureHeader, 0);
            VkMemoryBarrier b = vkStruct<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
            b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
            b.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
            vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TESSELLATION_EVALUATION_SHADER_BIT,
                                 0, 1, &b, 0, nullptr, 0, nullptr);
            recordBeginRendering(cmd, target, clear);
            recordTessellatedDraw(cmd, t, set->set, table, params);
            vkCmdEndRendering(cmd);
            recordHostReadBarrier(cmd);
        });
        uint32_t count = 0;
        if (s) s = readbackBuffer(ctx, *capture, &count, sizeof(count));
        if (!s) {
            cleanup();
            return s.error();
        }
        if (count > params.captureCapacity) {
            cleanup();
            params.captureCapacity = count;
            continue;
        }
        std::vector<gpu::GpuTessVertex> vertices(count);
        s = readbackBuffer(ctx, *capture, vertices.data(), count * sizeof(gpu::GpuTessVertex), kCaptureHeader);
        cleanup();
        if (!s) return s.error();
        return vertices;
    }
    return Error{"tessellateAndCapture: the capture buffer overflowed twice"};
}

namespace {

/// Welds positions closer than `tol` with a hash grid of cell size `tol` (27-cell search), so a
/// pair straddling a cell boundary is still found.
class Welder {
public:
    Welder(double tol, TessellatedMesh& mesh) : tol_(tol > 0 ? tol : 1e-12), mesh_(mesh) {}
    uint32_t add(const glm::dvec3& p, const glm::dvec3& n) {
        const glm::ivec3 c = cell(p);
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    auto it = grid_.find(key(c + glm::ivec3(dx, dy, dz)));
                    if (it == grid_.end()) continue;
                    for (uint32_t v : it->second)
                        if (glm::length(mesh_.positions[v] - p) <= tol_) return v;
                }
        const uint32_t v = uint32_t(mesh_.positions.size());
        mesh_.positions.push_back(p);
        mesh_.normals.push_back(n);
        grid_[key(c)].push_back(v);
        return v;
    }

private:
    glm::ivec3 cell(const glm::dvec3& p) const { return glm::ivec3(glm::floor(p / tol_)); }
    static uint64_t key(const glm::ivec3& c) {
        return (uint64_t(uint32_t(c.x) & 0x1FFFFF) << 42) | (uint64_t(uint32_t(c.y) & 0x1FFFFF) << 21) |
               uint64_t(uint32_t(c.z) & 0x1FFFFF);
    }
    double tol_;
    TessellatedMesh& mesh_;
    std::unordered_map<uint64_t, std::vector<uint32_t>> grid_;
};

// Every primitive the geometry stage captured while drawing `table` in batches (tessellateToMesh).
Result<std::vector<gpu::GpuTessPrimitive>> drawAndCapturePrimitives(VulkanContext& ctx, const GpuTessellator& t,
                                                                    const PatchTable& table,
                                                                    TessellationParams params) {
    Result<GpuPatchTable> full = uploadPatchTable(ctx, table);
    if (!full) return full.error();
    params.captureCapacity = 0; // no per-vertex capture
    const float level = params.adaptivePixels > 0 ? float(QT_TESS_MAX_LEVEL) : std::clamp(params.uniformLevel, 1.0f, 64.0f);
    const uint32_t verticesPerPatch = uint32_t((level + 3) * (level + 3));
    // Batches of at most ~60k tessellated vertices: lavapipe's geometry stage sees wrong vertices
    // past 65536 in one draw (docs/LAVAPIPE.md). Each batch is its own draw with its own
    // control-index buffer, so gl_PrimitiveID is the patch index within the batch.
    const uint32_t batch = std::max(1u, 60000u / verticesPerPatch);
    const uint32_t patches = table.patchCount();
    const uint32_t ppp = pointsPerPatch(table.type);
    constexpr VkDeviceSize kHeader = 16;
    uint32_t capacity = std::max(1024u, std::min(patches * 2 * verticesPerPatch, 1u << 22));
    // The primitive buffer is bound whole: no more than one storage-buffer binding holds.
    capacity = uint32_t(std::min<VkDeviceSize>(
        capacity, (ctx.info.limits.maxStorageBufferRange - kHeader) / sizeof(gpu::GpuTessPrimitive)));
    Result<OffscreenTarget> target = createOffscreenTarget(ctx, 1, 1);
    if (!target) {
        destroyGpuPatchTable(ctx, *full);
        return target.error();
    }
    // Per batch: a control-index buffer and a descriptor set.
    std::vector<GpuPatchTable> views;
    std::vector<StorageSet> sets;
    std::vector<gpu::GpuTessPrimitive> prims;
    Status s;
    for (uint32_t first = 0; first < patches && s; first += batch) {
        GpuPatchTable view = *full;
        view.patchCount = std::min(batch, patches - first);
        Result<GpuBuffer> idx = createBuffer(ctx, VkDeviceSize(view.patchCount) * ppp * 4,
                                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal,
                                             "tessellateToMesh: control indices of a batch of " +
                                                 std::to_string(view.patchCount) + " patches");
        if (!idx) {
            s = idx.error();
            break;
        }
        view.controlIndices = *idx;
        views.push_back(view);
        s = uploadBuffer(ctx, view.controlIndices, table.controlIndices.data() + size_t(first) * ppp,
                         size_t(view.patchCount) * ppp * 4);
    }
    for (int attempt = 0; attempt < 2 && s; ++attempt) {
        const VkDeviceSize bytes = kHeader + VkDeviceSize(capacity) * sizeof(gpu::GpuTessPrimitive);
        const std::string what = "tessellateToMesh: primitive capture buffer (" + std::to_string(capacity) +
                                 " primitives)";
        s = vk::checkStorageBufferRange(ctx, bytes, what);
        if (!s) break;
        Result<GpuBuffer> buf = createBuffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::HostVisible, what);
        if (!buf) {
            s = buf.error();
            break;
        }
        const uint32_t header[4] = {0, capacity, 0, 0};
        s = uploadBuffer(ctx, *buf, header, sizeof(header));
        for (const GpuPatchTable& view : views) {
            if (!s) break;
            Result<StorageSet> set = createTessellationSet(ctx, t, view, VK_NULL_HANDLE, buf->buffer);
            if (!set) s = set.error();
            else sets.push_back(*set);
        }
        const float clear[4] = {0, 0, 0, 0};
        if (s) s = submitOneShot(ctx, [&](VkCommandBuffer cmd) {
            recordBeginRendering(cmd, *target, clear);
            for (size_t b = 0; b < views.size(); ++b) recordTessellatedDraw(cmd, t, sets[b].set, views[b], params);
            vkCmdEndRendering(cmd);
            recordHostReadBarrier(cmd);
        });
        uint32_t count = 0;
        if (s) s = readbackBuffer(ctx, *buf, &count, sizeof(count));
        if (s && count <= capacity) {
            prims.resize(count);
            s = readbackBuffer(ctx, *buf, prims.data(), count * sizeof(gpu::GpuTessPrimitive), kHeader);
            attempt = 2;
        } else if (s) {
            capacity = count; // overflowed: redraw with room for everything
            if (attempt == 1) s = Error{"tessellateToMesh: the primitive buffer overflowed twice"};
        }
        for (StorageSet& set : sets) destroyStorageSet(ctx, set);
        sets.clear();
        destroyBuffer(ctx, *buf);
    }
    for (GpuPatchTable& view : views) destroyBuffer(ctx, view.controlIndices);
    destroyGpuPatchTable(ctx, *full);
    destroyOffscreenTarget(ctx, *target);
    if (!s) return s.error();
    return prims;
}

// The primitive soup welded into an indexed mesh (tessellateToMesh).
TessellatedMesh weldPrimitives(const std::vector<gpu::GpuTessPrimitive>& prims, PatchType type,
                               double weldTolerance) {
    TessellatedMesh mesh;
    mesh.lines = type == PatchType::BBCurve;
    const int corners = mesh.lines ? 2 : 3;
    Welder welder(weldTolerance, mesh);
    // The pipeline may hand a primitive to the geometry stage more than once (lavapipe does at
    // high adaptive levels: docs/LAVAPIPE.md), so keep each vertex set once.
    std::unordered_map<uint64_t, std::vector<std::array<uint32_t, 3>>> seen;
    size_t duplicates = 0;
    for (const gpu::GpuTessPrimitive& p : prims) {
        uint32_t v[3] = {0, 0, 0};
        for (int i = 0; i < corners; ++i)
            v[i] = welder.add(glm::dvec3(glm::vec3(p.position[i])), glm::dvec3(glm::vec3(p.normal[i])));
        const bool degenerate = v[0] == v[1] || (corners == 3 && (v[1] == v[2] || v[0] == v[2]));
        if (degenerate) continue;
        std::array<uint32_t, 3> sorted = {v[0], v[1], v[2]};
        std::sort(sorted.begin(), sorted.begin() + corners);
        const uint64_t h = (uint64_t(sorted[0]) * 0x9E3779B97F4A7C15ull) ^ (uint64_t(sorted[1]) << 21) ^ sorted[2];
        std::vector<std::array<uint32_t, 3>>& bucket = seen[h];
        if (std::find(bucket.begin(), bucket.end(), sorted) != bucket.end()) {
            ++duplicates;
            continue;
        }
        bucket.push_back(sorted);
        mesh.indices.insert(mesh.indices.end(), v, v + corners);
    }
    mesh.duplicatePrimitives = duplicates;
    mesh.capturedPrimitives = prims.size();
    return mesh;
}

} // namespace

Result<TessellatedMesh> tessellateToMesh(VulkanContext& ctx, const GpuTessellator& t, const PatchTable& table,
                                         TessellationParams params, double weldTolerance) {
    if (!t.capturePrimitives) return Error{"tessellateToMesh needs a tessellator created with capturePrimitives"};
    if (table.type != t.type) return Error{"tessellateToMesh: the patch table's type differs from the pipeline's"};
    Result<std::vector<gpu::GpuTessPrimitive>> prims = drawAndCapturePrimitives(ctx, t, table, params);
    if (!prims) return prims.error();
    return weldPrimitives(*prims, table.type, weldTolerance);
}

} // namespace quintess
