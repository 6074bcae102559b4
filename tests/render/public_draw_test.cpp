// The public draw (vk_tessellation.h: createGpuTessellator, recordTessellatedDraw) exactly as
// docs/RENDERER.md shows it, on a mesh large enough that one unbatched vkCmdDraw goes wrong on
// lavapipe (cgal_sphere966: 1,848 patches): against the library renderer's picture of the same
// camera in its "normals" mode (the same colour as the default fragment stage, tess.frag), and
// as golden images at uniform levels 1, 7, 16 and adaptive 8 px.
#include <chrono>
#include <cstdio>

#include "render_test_util.h"

#include "quintess/vk_commands.h"
#include "quintess/vk_tessellation.h"
#include "quintess/vk_targets.h"

namespace quintess::test {
namespace {

struct DrawSetting {
    const char* name;
    float level;          // > 0: uniform
    float adaptivePixels; // > 0: adaptive
};

/// `shift`: clip-space x offset (1: the image moves right by half its width). `tesVertices`:
/// counts the evaluation stage's invocations; `seconds`: the fastest of three submissions.
struct DrawExtras {
    float shift = 0.0f;
    bool cull = true;
    uint32_t* tesVertices = nullptr;
    double* seconds = nullptr;
};

/// Records the draw: clears the capture counter, then recordTessellatedDraw, or (`unbatched`)
/// one vkCmdDraw of every patch, what the public draw did before.
void recordDraw(VkCommandBuffer cmd, const GpuTessellator& tess, VkDescriptorSet set, const GpuPatchTable& patches,
                const TessellationParams& params, VkBuffer capture, const OffscreenTarget& target, bool unbatched) {
    const float clear[4] = {0, 0, 0, 1};
    vkCmdFillBuffer(cmd, capture, 0, 16, 0);
    VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_TRANSFER_WRITE_BIT,
                      VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT};
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TESSELLATION_EVALUATION_SHADER_BIT,
                         0, 1, &b, 0, nullptr, 0, nullptr);
    recordBeginRendering(cmd, target, clear);
    if (!unbatched) {
        recordTessellatedDraw(cmd, tess, set, patches, params);
        vkCmdEndRendering(cmd);
        return;
    }
    const gpu::GpuTessParams push = tessellationPushConstants(params, patches.type);
    const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT |
                                      VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT |
                                      VK_SHADER_STAGE_GEOMETRY_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, tess.pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, tess.layout.layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, tess.layout.layout, stages, 0, sizeof(push), &push);
    recordPatchDraws(cmd, 0, patches.patchCount, patches.patchCount);
    vkCmdEndRendering(cmd);
}

class PublicDraw : public test::VulkanTest {
protected:
    /// The camera renderPatchesToImage uses for `o`, as the public draw's matrix.
    static glm::mat4 cameraMatrix(const PatchTable& table, const RenderOptions& o) {
        const RenderCamera camera = frameCamera(boundingBox(table), o);
        return glm::mat4(viewProjection(camera, double(o.width) / double(o.height)));
    }

    /// Draws `table` through the public pipeline into an offscreen target on a black background.
    /// `unbatched`: one vkCmdDraw of every patch instead of recordTessellatedDraw's batches (what
    /// the public draw did before; only to print how much that differs).
    Image publicDraw(const PatchTable& table, const RenderOptions& o, const DrawSetting& d, bool unbatched = false,
                     const DrawExtras& extras = {}) {
        Image image;
        TessellationPipelineOptions pipe;
        pipe.type = table.type;
        Result<GpuTessellator> tess = createGpuTessellator(*ctx, pipe);
        EXPECT_TRUE(tess.ok()) << (tess.ok() ? "" : tess.error().message);
        Result<GpuPatchTable> patches = uploadPatchTable(*ctx, table);
        EXPECT_TRUE(patches.ok());
        Result<OffscreenTarget> target = createOffscreenTarget(*ctx, o.width, o.height);
        EXPECT_TRUE(target.ok());
        // Capacity 1: the counter still counts every invocation.
        Result<GpuBuffer> capture = createBuffer(*ctx, 16 + sizeof(gpu::GpuTessVertex), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                                 VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::HostVisible, "test capture");
        EXPECT_TRUE(capture.ok());
        if (tess && patches && target && capture) {
            Result<StorageSet> set = createTessellationSet(*ctx, *tess, *patches, capture->buffer);
            EXPECT_TRUE(set.ok());
            TessellationParams params;
            glm::mat4 shift(1.0f);
            shift[3][0] = extras.shift;
            params.viewProjection = shift * cameraMatrix(table, o);
            params.cullOutsideFrustum = extras.cull;
            params.captureCapacity = extras.tesVertices ? 1u : 0u;
            params.viewport = {float(o.width), float(o.height)};
            params.uniformLevel = d.level > 0 ? d.level : 1.0f;
            params.adaptivePixels = d.adaptivePixels;
            Status s;
            double best = 1e30;
            for (int rep = 0; rep < (extras.seconds ? 3 : 1) && s; ++rep) {
                const auto start = std::chrono::steady_clock::now();
                s = set ? submitOneShot(*ctx, [&](VkCommandBuffer cmd) {
                    recordDraw(cmd, *tess, set->set, *patches, params, capture->buffer, *target, unbatched);
                }) : Status(set.error());
                best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
            }
            if (extras.seconds) *extras.seconds = best;
            if (s && extras.tesVertices) s = readbackBuffer(*ctx, *capture, extras.tesVertices, 4);
            EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
            Result<std::vector<uint8_t>> rgba = readbackColor(*ctx, *target);
            EXPECT_TRUE(rgba.ok());
            if (rgba) image = Image{o.width, o.height, *rgba};
            if (set) destroyStorageSet(*ctx, *set);
        }
        if (capture) destroyBuffer(*ctx, *capture);
        if (target) destroyOffscreenTarget(*ctx, *target);
        if (patches) destroyGpuPatchTable(*ctx, *patches);
        if (tess) destroyGpuTessellator(*ctx, *tess);
        return image;
    }

    static RenderOptions normalsOptions(uint32_t size, const DrawSetting& d) {
        RenderOptions o;
        o.width = o.height = size;
        o.shading = RenderShading::Normals;
        o.background = {0.0f, 0.0f, 0.0f};
        o.legend = false;
        o.level = d.level;
        o.adaptivePixels = d.adaptivePixels > 0 ? d.adaptivePixels : 8.0f;
        return o;
    }
};

// One unbatched draw of this mesh at level 7 differed from the batched one in 46,978 of 512^2
// pixels (the far side showing through the near one). The renderer shades per pixel and the
// default fragment stage interpolates the normal, so colours differ slightly everywhere and
// more along silhouettes: a bad pixel differs by more than 40 of 255, and 0.5% may.
TEST_F(PublicDraw, LargeMeshMatchesTheLibraryRendererAtLevel7AndAdaptive) {
    const PatchTable table = test::g1Table(test::loadMesh("cgal_sphere966.obj"));
    ASSERT_EQ(table.patchCount(), 1848u);
    for (const DrawSetting& d : {DrawSetting{"level 7", 7.0f, 0.0f}, DrawSetting{"adaptive 8 px", 0.0f, 8.0f}}) {
        const RenderOptions o = normalsOptions(512, d);
        Result<Image> library = renderPatchesToImage(*ctx, table, o);
        ASSERT_TRUE(library.ok()) << library.error().message;
        const Image ours = publicDraw(table, o, d);
        ImageDiffOptions diff;
        diff.threshold = 40;
        diff.maxBadPixels = size_t(o.width) * o.height / 200;
        const ImageDiffResult r = diffImages(*library, ours, diff);
        std::printf("[ figures  ] sphere966 %s: %zu of %u pixels differ from the library renderer by more "
                    "than %d\n", d.name, r.badPixels, o.width * o.height, diff.threshold);
        EXPECT_TRUE(r.same) << d.name << ": " << r.badPixels << " pixels differ";
        // Not asserted: whether one large draw goes wrong is the driver's business.
        const ImageDiffResult one = diffImages(*library, publicDraw(table, o, d, true), diff);
        std::printf("[ figures  ] sphere966 %s, one unbatched vkCmdDraw: %zu pixels differ\n", d.name, one.badPixels);
    }
}

// Half the sphere off screen: frustum culling draws the same picture with fewer evaluated
// vertices; the draw times (lavapipe) go to docs/PERFORMANCE.md.
TEST_F(PublicDraw, FrustumCullingDropsOnlyInvisiblePatches) {
    const PatchTable table = test::g1Table(test::loadMesh("cgal_sphere966.obj"));
    const DrawSetting level16{"level 16", 16.0f, 0.0f};
    const RenderOptions o = normalsOptions(512, level16);
    uint32_t culledCount = 0, allCount = 0;
    double culledSeconds = 0, allSeconds = 0;
    const Image culled = publicDraw(table, o, level16, false, {1.0f, true, &culledCount, &culledSeconds});
    const Image all = publicDraw(table, o, level16, false, {1.0f, false, &allCount, &allSeconds});
    ImageDiffOptions exact;
    exact.threshold = 0;
    const ImageDiffResult r = diffImages(all, culled, exact);
    std::printf("[ figures  ] sphere966 level 16, half off screen, 512^2: culling on %u TES vertices %.3f s, off %u "
                "vertices %.3f s (%.2fx)\n", culledCount, culledSeconds, allCount, allSeconds, allSeconds / culledSeconds);
    EXPECT_TRUE(r.same) << r.badPixels << " pixels differ";
    EXPECT_GT(culledCount, 0u);
    EXPECT_LT(double(culledCount), 0.75 * allCount);
}

TEST_F(PublicDraw, GoldenLargeMeshAtLevels1_7_16AndAdaptive8) {
    const PatchTable table = test::g1Table(test::loadMesh("cgal_sphere966.obj"));
    const DrawSetting settings[] = {{"level1", 1.0f, 0.0f},
                                    {"level7", 7.0f, 0.0f},
                                    {"level16", 16.0f, 0.0f},
                                    {"adaptive8", 0.0f, 8.0f}};
    for (const DrawSetting& d : settings) {
        const Image image = publicDraw(table, normalsOptions(256, d), d);
        test::expectMatchesGolden(*ctx, std::string("public_draw_sphere966_") + d.name, image, RenderShading::Normals);
    }
}

} // namespace
} // namespace quintess::test
