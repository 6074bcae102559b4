// The public draw (vk_tessellation.h: createGpuTessellator, recordTessellatedDraw) exactly as
// docs/RENDERER.md shows it, on a mesh large enough that one unbatched vkCmdDraw goes wrong on
// lavapipe (cgal_sphere966: 1,848 patches): against the library renderer's picture of the same
// camera in its "normals" mode (the same colour as the default fragment stage, tess.frag), and
// as golden images at uniform levels 1, 7, 16 and adaptive 8 px.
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
    Image publicDraw(const PatchTable& table, const RenderOptions& o, const DrawSetting& d, bool unbatched = false) {
        Image image;
        TessellationPipelineOptions pipe;
        pipe.type = table.type;
        Result<GpuTessellator> tess = createGpuTessellator(*ctx, pipe);
        EXPECT_TRUE(tess.ok()) << (tess.ok() ? "" : tess.error().message);
        Result<GpuPatchTable> patches = uploadPatchTable(*ctx, table);
        EXPECT_TRUE(patches.ok());
        Result<OffscreenTarget> target = createOffscreenTarget(*ctx, o.width, o.height);
        EXPECT_TRUE(target.ok());
        if (tess && patches && target) {
            Result<StorageSet> set = createTessellationSet(*ctx, *tess, *patches);
            EXPECT_TRUE(set.ok());
            TessellationParams params;
            params.viewProjection = cameraMatrix(table, o);
            params.viewport = {float(o.width), float(o.height)};
            params.uniformLevel = d.level > 0 ? d.level : 1.0f;
            params.adaptivePixels = d.adaptivePixels;
            const float clear[4] = {0, 0, 0, 1};
            Status s = set ? submitOneShot(*ctx, [&](VkCommandBuffer cmd) {
                recordBeginRendering(cmd, *target, clear);
                if (!unbatched) {
                    recordTessellatedDraw(cmd, *tess, set->set, *patches, params);
                    vkCmdEndRendering(cmd);
                    return;
                }
                const gpu::GpuTessParams push = tessellationPushConstants(params, table.type);
                const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT |
                                                  VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT |
                                                  VK_SHADER_STAGE_GEOMETRY_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
                vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, tess->pipeline);
                vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, tess->layout.layout, 0, 1, &set->set,
                                        0, nullptr);
                vkCmdPushConstants(cmd, tess->layout.layout, stages, 0, sizeof(push), &push);
                recordPatchDraws(cmd, 0, patches->patchCount, patches->patchCount);
                vkCmdEndRendering(cmd);
            }) : Status(set.error());
            EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
            Result<std::vector<uint8_t>> rgba = readbackColor(*ctx, *target);
            EXPECT_TRUE(rgba.ok());
            if (rgba) image = Image{o.width, o.height, *rgba};
            if (set) destroyStorageSet(*ctx, *set);
        }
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

TEST_F(PublicDraw, GoldenLargeMeshAtLevels1_7_16AndAdaptive8) {
    const PatchTable table = test::g1Table(test::loadMesh("cgal_sphere966.obj"));
    const DrawSetting settings[] = {{"level1", 1.0f, 0.0f},
                                    {"level7", 7.0f, 0.0f},
                                    {"level16", 16.0f, 0.0f},
                                    {"adaptive8", 0.0f, 8.0f}};
    for (const DrawSetting& d : settings) {
        const Image image = publicDraw(table, normalsOptions(256, d), d);
        test::expectMatchesGolden(*ctx, std::string("public_draw_sphere966_") + d.name, image);
    }
}

} // namespace
} // namespace quintess::test
