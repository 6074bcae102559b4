// quintess-bench's culling stage: see bench_cull.h. Public API only, as an engine would draw.
#include "bench_cull.h"

#include <algorithm>
#include <functional>
#include <memory>

#include "bench_common.h"
#include "quintess/render.h"
#include "quintess/vk_commands.h"
#include "quintess/vk_context.h"
#include "quintess/vk_tessellation.h"
#include "quintess/vk_targets.h"

namespace quintess::bench {
namespace {

// What one measurement needs alive: the pipeline, the table, the target and the capture buffer
// (16-byte header: the evaluation stage's vertex counter, then one record).
struct CullScene {
    VulkanContext* ctx = nullptr;
    GpuTessellator tess;
    GpuPatchTable patches;
    OffscreenTarget target;
    GpuBuffer capture;
    StorageSet set;
};

// How a frame draws: as recordTessellatedDraw does on this device, or forced into the CPU
// devices' batches, or forced into one vkCmdDraw (the two sides of the lavapipe workaround;
// the picture of the second is wrong on lavapipe).
enum class DrawMode { Library, Batched, Unbatched };

void recordForcedDraw(VkCommandBuffer cmd, const CullScene& s, const TessellationParams& p, uint32_t perDraw) {
    const gpu::GpuTessParams push = tessellationPushConstants(p, s.patches.type);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, s.tess.pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, s.tess.layout.layout, 0, 1, &s.set.set, 0, nullptr);
    vkCmdPushConstants(cmd, s.tess.layout.layout, kTessellationPushConstantStages, 0, sizeof(push), &push);
    recordPatchDraws(cmd, 0, s.patches.patchCount, perDraw);
}

Status recordFrame(CullScene& s, const TessellationParams& p, DrawMode mode = DrawMode::Library) {
    return submitOneShot(*s.ctx, [&](VkCommandBuffer cmd) {
        vkCmdFillBuffer(cmd, s.capture.buffer, 0, 16, 0);
        VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_TRANSFER_WRITE_BIT,
                          VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT};
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TESSELLATION_EVALUATION_SHADER_BIT,
                             0, 1, &b, 0, nullptr, 0, nullptr);
        const float clear[4] = {0, 0, 0, 1};
        recordBeginRendering(cmd, s.target, clear);
        if (mode == DrawMode::Library) recordTessellatedDraw(cmd, s.tess, s.set.set, s.patches, p);
        else recordForcedDraw(cmd, s, p, mode == DrawMode::Batched ? tessellationPatchesPerDraw(p) : s.patches.patchCount);
        vkCmdEndRendering(cmd);
        recordHostReadBarrier(cmd);
    });
}

// The fastest of two or more frames (more while under 0.5 s in all, at most 5), each counting
// the evaluation stage's vertices (an atomic per vertex, the same in every configuration).
Result<CullDraw> measureDraw(CullScene& s, TessellationParams p, DrawMode mode = DrawMode::Library) {
    CullDraw d;
    d.seconds = 1e300;
    p.captureCapacity = 1;
    double spent = 0.0;
    for (int run = 0; run < 5 && (run < 2 || spent < 0.5); ++run) {
        const auto t0 = Clock::now();
        if (Status st = recordFrame(s, p, mode); !st) return st.error();
        const double t = seconds(t0, Clock::now());
        d.seconds = std::min(d.seconds, t);
        spent += t;
    }
    uint32_t count = 0;
    if (Status st = readbackBuffer(*s.ctx, s.capture, &count, 4); !st) return st.error();
    d.vertices = count;
    return d;
}

Status measureAll(CullScene& s, const PatchTable& table, CullRow& row) {
    RenderOptions o;
    o.width = o.height = row.size;
    const glm::mat4 framed(viewProjection(frameCamera(boundingBox(table), o), 1.0));
    glm::mat4 shift(1.0f);
    shift[3][0] = 1.0f; // clip x + 1: the mesh's centre on the right border
    auto params = [&](const glm::mat4& vp, bool frustum, bool back) {
        TessellationParams p;
        p.viewProjection = vp;
        p.viewport = {float(row.size), float(row.size)};
        p.uniformLevel = row.level;
        p.cullOutsideFrustum = frustum;
        p.cullBackFaces = back;
        return p;
    };
    struct Config {
        CullDraw CullRow::*draw;
        TessellationParams params;
    };
    const Config configs[] = {{&CullRow::none, params(framed, false, false)},
                              {&CullRow::back, params(framed, false, true)},
                              {&CullRow::noneHalf, params(shift * framed, false, false)},
                              {&CullRow::frustumHalf, params(shift * framed, true, false)},
                              {&CullRow::bothHalf, params(shift * framed, true, true)}};
    // One untimed frame first: pipeline and memory warm-up.
    if (Status st = recordFrame(s, configs[0].params); !st) return st;
    for (const Config& c : configs) {
        Result<CullDraw> d = measureDraw(s, c.params);
        if (!d) return d.error();
        row.*c.draw = *d;
    }
    Result<CullDraw> batched = measureDraw(s, configs[0].params, DrawMode::Batched);
    if (!batched) return batched.error();
    row.batched = *batched;
    Result<CullDraw> one = measureDraw(s, configs[0].params, DrawMode::Unbatched);
    if (!one) return one.error();
    row.unbatched = *one;
    const uint32_t perDraw = tessellationPatchesPerDraw(configs[0].params);
    row.batchedDraws = (table.patchCount() + perDraw - 1) / perDraw;
    row.libraryBatches = batchesTessellatedDraws(s.ctx->info);
    return {};
}

double ratio(double a, double b) { return b > 0.0 ? a / b : 0.0; }

} // namespace

CullRow measureCulling(const std::string& name, const PatchTable& table, float level, uint32_t size) {
    CullRow row;
    row.mesh = name;
    row.patches = table.patchCount();
    row.level = level;
    row.size = size;
    Result<std::unique_ptr<VulkanContext>> ctx = createVulkanContext({});
    if (!ctx) {
        row.why = "no Vulkan device with tessellation: " + ctx.error().message;
        return row;
    }
    CullScene s;
    s.ctx = ctx->get();
    TessellationPipelineOptions po;
    po.type = table.type;
    Result<GpuTessellator> tess = createGpuTessellator(*s.ctx, po);
    Result<GpuPatchTable> patches = uploadPatchTable(*s.ctx, table);
    Result<OffscreenTarget> target = createOffscreenTarget(*s.ctx, size, size);
    Result<GpuBuffer> capture = createBuffer(*s.ctx, 16 + sizeof(gpu::GpuTessVertex),
                                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                             MemoryUsage::HostVisible, "the culling bench's capture counter");
    if (!tess || !patches || !target || !capture) {
        row.why = !tess ? tess.error().message : !patches ? patches.error().message
                  : !target ? target.error().message : capture.error().message;
        if (target) destroyOffscreenTarget(*s.ctx, *target);
        return row;
    }
    s.tess = std::move(*tess);
    s.patches = std::move(*patches);
    s.target = std::move(*target);
    s.capture = std::move(*capture);
    Result<StorageSet> set = createTessellationSet(*s.ctx, s.tess, s.patches, s.capture.buffer);
    if (!set) row.why = set.error().message;
    else {
        s.set = std::move(*set);
        Status st = measureAll(s, table, row);
        if (!st) row.why = st.error().message;
    }
    row.available = row.why.empty();
    destroyOffscreenTarget(*s.ctx, s.target); // the owners release theirs before the context goes
    return row;
}

void cullJson(const CullRow& r, nlohmann::ordered_json& j) {
    j["cull_available"] = r.available;
    if (!r.available) j["cull_unavailable_reason"] = r.why;
    j["cull_mesh"] = r.mesh;
    j["cull_patches"] = r.patches;
    j["cull_level"] = r.level;
    j["cull_pixels"] = r.size;
    j["cull_none_draw_ms"] = r.none.seconds * 1e3;
    j["cull_none_half_draw_ms"] = r.noneHalf.seconds * 1e3;
    j["cull_back_time_ratio"] = ratio(r.back.seconds, r.none.seconds);
    j["cull_frustum_half_time_ratio"] = ratio(r.frustumHalf.seconds, r.noneHalf.seconds);
    j["cull_both_half_time_ratio"] = ratio(r.bothHalf.seconds, r.noneHalf.seconds);
    j["cull_none_tes_vertices"] = r.none.vertices;
    j["cull_back_vertex_ratio"] = ratio(double(r.back.vertices), double(r.none.vertices));
    j["cull_frustum_half_vertex_ratio"] = ratio(double(r.frustumHalf.vertices), double(r.noneHalf.vertices));
    j["cull_both_half_vertex_ratio"] = ratio(double(r.bothHalf.vertices), double(r.noneHalf.vertices));
    j["cull_batched_draws"] = r.batchedDraws;
    j["cull_unbatched_draw_ms"] = r.unbatched.seconds * 1e3;
    j["cull_batching_time_ratio"] = ratio(r.batched.seconds, r.unbatched.seconds);
    j["cull_unbatched_vertex_ratio"] = ratio(double(r.unbatched.vertices), double(r.batched.vertices));
    j["cull_library_batches"] = r.libraryBatches;
}

void printCulling(const CullRow& r) {
    std::printf("\nculling in the control stage: ");
    if (!r.available) {
        std::printf("unavailable: %s\n", r.why.c_str());
        return;
    }
    std::printf("%s, %u patches, uniform level %.0f, %u^2 pixels; draw time and evaluation-stage vertices "
                "against the unculled draw of the same camera\n", r.mesh.c_str(), r.patches, r.level, r.size);
    auto line = [](const char* what, const CullDraw& d, const CullDraw& base) {
        std::printf("  %-34s %8.2f ms (%.3f)  %10llu vertices (%.3f)\n", what, d.seconds * 1e3,
                    ratio(d.seconds, base.seconds), (unsigned long long)d.vertices,
                    ratio(double(d.vertices), double(base.vertices)));
    };
    line("framed, no culling", r.none, r.none);
    line("framed, back faces", r.back, r.none);
    line("half off screen, no culling", r.noneHalf, r.noneHalf);
    line("half off screen, frustum", r.frustumHalf, r.noneHalf);
    line("half off screen, frustum + back faces", r.bothHalf, r.noneHalf);
    std::printf("  the framed draw in %u batched vkCmdDraws against one unbatched (the lavapipe workaround; "
                "the library batches %s):\n", r.batchedDraws, r.libraryBatches ? "on this device" : "only on CPU devices");
    line("framed, batched vkCmdDraws", r.batched, r.batched);
    line("framed, one unbatched vkCmdDraw", r.unbatched, r.batched);
}

} // namespace quintess::bench
