// Renderer integration: quintess's GLSL as composable text, compiled at run time through
// glslang's library (errors with line numbers), and a renderer's own fragment stage drawing
// the patches inside the renderer's own render pass and command buffer.
#include "quintess/g1_quintic.h"
#include "quintess/mesh.h"
#include "quintess/vk_glsl_compiler.h"
#include "quintess/vk_tessellation.h"
#include "vk_test_util.h"

namespace quintess::test {
namespace {

TEST(GlslCompilerTest, EmbeddedStagesCompileAtRunTime) {
    const std::pair<const char*, ShaderStage> stages[] = {
        {"evaluate.comp", ShaderStage::Compute}, {"tess.vert", ShaderStage::Vertex},
        {"tess.tesc", ShaderStage::TessControl}, {"tess_triangle.tese", ShaderStage::TessEvaluation},
        {"tess_quad.tese", ShaderStage::TessEvaluation}, {"tess_isoline.tese", ShaderStage::TessEvaluation},
        {"tess.frag", ShaderStage::Fragment}};
    for (const auto& [name, stage] : stages) {
        const std::string_view text = findEmbeddedGlsl(name);
        ASSERT_FALSE(text.empty()) << name;
        Result<std::vector<uint32_t>> spirv = compileGlsl(stage, text, name);
        ASSERT_TRUE(spirv.ok()) << name << ": " << spirv.error().message;
        EXPECT_EQ((*spirv)[0], 0x07230203u);
    }
    EXPECT_FALSE(findEmbeddedGlsl("quintess_eval.glsl").empty());
    EXPECT_FALSE(findEmbeddedGlsl("quintess_shared.h").empty());
}

// docs/RENDERER.md's evaluation stage that hands texture coordinates and colours to the
// caller's fragment stage (the QUINTESS_TESE_OUTPUTS hook of quintess_tese_main.glsl and
// quintess_attributes.glsl), with its fragment stage, as the document writes them.
TEST(GlslCompilerTest, AttributeOutputsOfTheDocumentedEvaluationStageCompile) {
    const char* tese = R"(#version 450
#extension GL_GOOGLE_include_directive : require
layout(triangles, fractional_odd_spacing, ccw) in;
#define QUINTESS_TESE_UV gl_TessCoord.xy
#define QUINTESS_TESE_OUTPUTS myAttributes
void myAttributes(uint patchIndex, vec2 uv);
#include "quintess_tese_main.glsl"
#define QUINTESS_ATTRIBUTE_VALUES_BINDING 5
#include "quintess_attributes.glsl"
layout(location = QUINTESS_TESE_FIRST_FREE_LOCATION) out vec2 texCoord;
layout(location = QUINTESS_TESE_FIRST_FREE_LOCATION + 1) out vec4 vertexColor;
void myAttributes(uint patchIndex, vec2 uv) {
    texCoord = qtEvaluateAttribute(qtParams.patchType, patchIndex, uv, UV_OFFSET, 2u).xy;
    vertexColor = qtEvaluateAttribute(qtParams.patchType, patchIndex, uv, COLOR_OFFSET, 4u);
}
)";
    const char* frag = R"(#version 450
layout(location = 0) in vec3 qtWorldPosition;
layout(location = 1) in vec3 qtWorldNormal;
layout(location = 4) in vec2 texCoord;
layout(location = 5) in vec4 vertexColor;
layout(location = 0) out vec4 outColor;
void main() { outColor = vec4(vertexColor.rgb * fract(texCoord.x * 8.0), 1.0); }
)";
    GlslCompileOptions o;
    o.defines.push_back({"UV_OFFSET", "0u"});
    o.defines.push_back({"COLOR_OFFSET", "48u"});
    Result<std::vector<uint32_t>> t = compileGlsl(ShaderStage::TessEvaluation, tese, "attributes.tese", o);
    ASSERT_TRUE(t.ok()) << t.error().message;
    Result<std::vector<uint32_t>> f = compileGlsl(ShaderStage::Fragment, frag, "attributes.frag");
    ASSERT_TRUE(f.ok()) << f.error().message;
}

TEST(GlslCompilerTest, ErrorsNameTheFileAndLine) {
    const char* broken = "#version 450\nvoid main() {\n    int x = ;\n}\n";
    Result<std::vector<uint32_t>> r = compileGlsl(ShaderStage::Fragment, broken, "broken.frag");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("broken.frag:3:"), std::string::npos) << r.error().message;

    GlslCompileOptions o;
    o.includes.push_back({"mine.glsl", "float ok() { return 1.0; }\nfloat bad() { return undefinedThing; }\n"});
    const char* user = "#version 450\n#extension GL_GOOGLE_include_directive : require\n#include \"mine.glsl\"\n"
                       "layout(location = 0) out vec4 c;\nvoid main() { c = vec4(bad()); }\n";
    Result<std::vector<uint32_t>> inc = compileGlsl(ShaderStage::Fragment, user, "user.frag", o);
    ASSERT_FALSE(inc.ok());
    EXPECT_NE(inc.error().message.find("mine.glsl:2:"), std::string::npos) << inc.error().message;
    EXPECT_NE(inc.error().message.find("undefinedThing"), std::string::npos) << inc.error().message;

    const char* missing = "#version 450\n#extension GL_GOOGLE_include_directive : require\n#include \"nope.glsl\"\nvoid main() {}\n";
    Result<std::vector<uint32_t>> m = compileGlsl(ShaderStage::Fragment, missing, "missing.frag");
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.error().message.find("nope.glsl"), std::string::npos) << m.error().message;
}

class RendererIntegrationTest : public test::VulkanTest {};

// The renderer's own fragment stage, composed with quintess's shared header (a define picks its
// colour), in the renderer's own VkRenderPass, recorded into its own command buffer.
TEST_F(RendererIntegrationTest, OwnFragmentStageInOwnRenderPass) {
    const char* frag = R"(#version 450
#extension GL_GOOGLE_include_directive : require
#include "quintess_shared.h"
layout(location = 0) in vec3 qtWorldPosition;
layout(location = 1) in vec3 qtWorldNormal;
layout(location = 0) out vec4 color;
void main() { color = vec4(MY_RED, 0.0, float(QUINTESS_PATCH_QUINTIC_TRIANGLE), 1.0); }
)";
    GlslCompileOptions co;
    co.defines.push_back({"MY_RED", "1.0"});
    Result<std::vector<uint32_t>> spirv = compileGlsl(ShaderStage::Fragment, frag, "renderer.frag", co);
    ASSERT_TRUE(spirv.ok()) << spirv.error().message;
    Result<VkShaderModule> module = createShaderModule(*ctx, *spirv);
    ASSERT_TRUE(module.ok());

    Result<OffscreenTarget> target = createOffscreenTarget(*ctx, 64, 64);
    ASSERT_TRUE(target.ok());
    VkAttachmentDescription att[2] = {};
    att[0].format = target->colorFormat;
    att[0].samples = VK_SAMPLE_COUNT_1_BIT;
    att[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    att[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    att[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    att[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    att[0].initialLayout = att[0].finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    att[1] = att[0];
    att[1].format = target->depthFormat;
    att[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    att[1].initialLayout = att[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    const VkAttachmentReference colorRef{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    const VkAttachmentReference depthRef{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &colorRef;
    subpass.pDepthStencilAttachment = &depthRef;
    VkRenderPassCreateInfo rp{};
    rp.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
    rp.attachmentCount = 2;
    rp.pAttachments = att;
    rp.subpassCount = 1;
    rp.pSubpasses = &subpass;
    VkRenderPass renderPass = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreateRenderPass(ctx->device, &rp, nullptr, &renderPass), VK_SUCCESS);
    const VkImageView views[2] = {target->colorView, target->depthView};
    VkFramebufferCreateInfo fb{};
    fb.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    fb.renderPass = renderPass;
    fb.attachmentCount = 2;
    fb.pAttachments = views;
    fb.width = fb.height = 64;
    fb.layers = 1;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreateFramebuffer(ctx->device, &fb, nullptr, &framebuffer), VK_SUCCESS);

    TessellationPipelineOptions o;
    o.type = PatchType::QuinticTriangle;
    o.fragmentShader = *module;
    o.renderPass = renderPass;
    Result<GpuTessellator> tess = createGpuTessellator(*ctx, o);
    ASSERT_TRUE(tess.ok()) << tess.error().message;
    const PatchTable table = test::randomQuinticTable(4, 5);
    Result<GpuPatchTable> g = uploadPatchTable(*ctx, table);
    ASSERT_TRUE(g.ok());
    Result<StorageSet> set = createTessellationSet(*ctx, *tess, *g);
    ASSERT_TRUE(set.ok());
    TessellationParams p;
    p.viewProjection = glm::mat4(0.5f);
    p.viewProjection[2][2] = 0.05f;
    p.viewProjection[3] = glm::vec4(0.0f, 0.0f, 0.5f, 1.0f);
    p.uniformLevel = 6;
    ASSERT_TRUE(submitOneShot(*ctx, [&](VkCommandBuffer cmd) {
        VkClearValue clears[2] = {};
        clears[1].depthStencil = {1.0f, 0};
        VkRenderPassBeginInfo begin{};
        begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
        begin.renderPass = renderPass;
        begin.framebuffer = framebuffer;
        begin.renderArea = {{0, 0}, {64, 64}};
        begin.clearValueCount = 2;
        begin.pClearValues = clears;
        vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
        const VkViewport viewport{0, 0, 64, 64, 0, 1};
        const VkRect2D scissor{{0, 0}, {64, 64}};
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        recordTessellatedDraw(cmd, *tess, set->set, *g, p);
        vkCmdEndRenderPass(cmd);
    }).ok());
    Result<std::vector<uint8_t>> pixels = readbackColor(*ctx, *target);
    ASSERT_TRUE(pixels.ok());
    size_t mine = 0, other = 0;
    for (size_t i = 0; i < pixels->size(); i += 4) {
        const uint8_t* px = &(*pixels)[i];
        if (px[0] == 255 && px[1] == 0 && px[2] == 255) ++mine;
        else if (px[0] || px[1] || px[2]) ++other;
    }
    std::printf("[ figures  ] renderer's fragment stage covered %zu of %d pixels\n", mine, 64 * 64);
    EXPECT_GT(mine, 100u);
    EXPECT_EQ(other, 0u);

    destroyStorageSet(*ctx, *set);
    destroyGpuPatchTable(*ctx, *g);
    destroyGpuTessellator(*ctx, *tess);
    vkDestroyFramebuffer(ctx->device, framebuffer, nullptr);
    vkDestroyRenderPass(ctx->device, renderPass, nullptr);
    vkDestroyShaderModule(ctx->device, *module, nullptr);
    destroyOffscreenTarget(*ctx, *target);
}

// At run time: docs/RENDERER.md's composition (QUINTESS_TESE_OUTPUTS, qtEvaluateAttribute at binding
// 4) hands the attribute "uv" to a caller's own fragment stage. Two draws of the uv octahedron:
// one writes (u / 2, v, patch / 7) (u is in [0, 2]: the lower half is shifted by 1), the other
// the patch parameters (u, v, patch / 7); at every covered pixel the first must be the CPU's
// evaluateAttribute at the second's patch and parameters, within the 8-bit quantization of
// both (the uv of a triangle patch is linear in its parameters, so interpolating either across
// a tessellated triangle gives the same point).
TEST_F(RendererIntegrationTest, OwnFragmentStageReceivesTheAttributes) {
    Result<TriangleMesh> mesh = readMesh(std::string(QUINTESS_TEST_DATA_DIR) + "/attributes/octahedron_uv.obj");
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    Result<PatchTable> table = buildG1Patches(*mesh, {});
    ASSERT_TRUE(table.ok()) << table.error().message;
    ASSERT_EQ(table->patchCount(), 8u);
    Result<GpuPatchTable> g = uploadPatchTable(*ctx, *table);
    ASSERT_TRUE(g.ok()) << g.error().message;
    uint32_t uv = 0;
    while (uv < table->attributes.size() && table->attributes[uv].name != "uv") ++uv;
    ASSERT_LT(uv, table->attributes.size());
    const char* tese = R"(#version 450
#extension GL_GOOGLE_include_directive : require
layout(triangles, fractional_odd_spacing, ccw) in;
#define QUINTESS_TESE_UV gl_TessCoord.xy
#define QUINTESS_TESE_OUTPUTS myAttributes
void myAttributes(uint patchIndex, vec2 uv);
#include "quintess_tese_main.glsl"
#define QUINTESS_ATTRIBUTE_VALUES_BINDING 5
#include "quintess_attributes.glsl"
layout(location = QUINTESS_TESE_FIRST_FREE_LOCATION) out vec2 texCoord;
layout(location = QUINTESS_TESE_FIRST_FREE_LOCATION + 1) out vec2 patchCoord;
layout(location = QUINTESS_TESE_FIRST_FREE_LOCATION + 2) flat out uint patchId;
void myAttributes(uint patchIndex, vec2 uv) {
    texCoord = qtEvaluateAttribute(qtParams.patchType, patchIndex, uv, UV_OFFSET, 2u).xy;
    patchCoord = uv;
    patchId = patchIndex;
}
)";
    const char* frag = R"(#version 450
layout(location = 0) in vec3 qtWorldPosition;
layout(location = 1) in vec3 qtWorldNormal;
layout(location = 4) in vec2 texCoord;
layout(location = 5) in vec2 patchCoord;
layout(location = 6) flat in uint patchId;
layout(location = 0) out vec4 color;
void main() { color = WRITE_UV ? vec4(texCoord.x * 0.5, texCoord.y, float(patchId) / 7.0, 1.0)
                               : vec4(patchCoord, float(patchId) / 7.0, 1.0); }
)";
    GlslCompileOptions to;
    to.defines.push_back({"UV_OFFSET", std::to_string(g->attributes[uv].offset) + "u"});
    Result<std::vector<uint32_t>> t = compileGlsl(ShaderStage::TessEvaluation, tese, "attributes.tese", to);
    ASSERT_TRUE(t.ok()) << t.error().message;
    Result<VkShaderModule> teseModule = createShaderModule(*ctx, *t);
    ASSERT_TRUE(teseModule.ok());
    // bindings 0..3 as the library's, 4 the instances (declared by quintess_tese_main.glsl; not
    // read without QUINTESS_TESS_FLAG_INSTANCES), 5 the attribute values
    Result<StorageLayout> layout = createStorageLayout(*ctx, 6, VK_SHADER_STAGE_ALL_GRAPHICS, sizeof(gpu::GpuTessParams));
    ASSERT_TRUE(layout.ok()) << layout.error().message;
    const std::vector<uint8_t> zeros(256, 0);
    Result<GpuBuffer> none = createStorageBuffer(*ctx, zeros.data(), zeros.size(), "no capture");
    ASSERT_TRUE(none.ok());
    const VkBuffer buffers[6] = {g->controlPoints.buffer, g->controlIndices.buffer, none->buffer, none->buffer,
                                 none->buffer, g->attributeValues.buffer};
    Result<StorageSet> set = createStorageSet(*ctx, *layout, buffers);
    ASSERT_TRUE(set.ok()) << set.error().message;
    Result<OffscreenTarget> target = createOffscreenTarget(*ctx, 96, 96);
    ASSERT_TRUE(target.ok());
    TessellationParams p;
    p.viewProjection = glm::mat4(0.45f); // orthographic, looking along -z at the upper half
    p.viewProjection[2][2] = -0.2f;
    p.viewProjection[3] = glm::vec4(0.0f, 0.0f, 0.5f, 1.0f);
    p.viewport = {96.0f, 96.0f};
    p.uniformLevel = 7;
    p.cullOutsideFrustum = false;
    const gpu::GpuTessParams push = tessellationPushConstants(p, table->type);
    std::vector<uint8_t> images[2];
    for (int writeUv = 0; writeUv < 2; ++writeUv) {
        GlslCompileOptions fo;
        fo.defines.push_back({"WRITE_UV", writeUv ? "true" : "false"});
        Result<std::vector<uint32_t>> f = compileGlsl(ShaderStage::Fragment, frag, "attributes.frag", fo);
        ASSERT_TRUE(f.ok()) << f.error().message;
        Result<VkShaderModule> fragModule = createShaderModule(*ctx, *f);
        ASSERT_TRUE(fragModule.ok());
        TessellationPipelineDesc d;
        d.layout = layout->layout;
        d.vertexShader = "tess.vert";
        d.controlShader = "tess.tesc";
        d.evaluationModule = *teseModule;
        d.fragmentModule = *fragModule;
        d.colorFormat = target->colorFormat;
        d.depthFormat = target->depthFormat;
        Result<VkPipeline> pipeline = createTessellationPipeline(*ctx, d);
        ASSERT_TRUE(pipeline.ok()) << pipeline.error().message;
        const float clear[4] = {0, 0, 0, 0};
        ASSERT_TRUE(submitOneShot(*ctx, [&](VkCommandBuffer cmd) {
            recordBeginRendering(cmd, *target, clear);
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, *pipeline);
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout->layout, 0, 1, &set->set, 0, nullptr);
            vkCmdPushConstants(cmd, layout->layout, VK_SHADER_STAGE_ALL_GRAPHICS, 0, sizeof(push), &push);
            recordPatchDraws(cmd, 0, g->patchCount, 64);
            vkCmdEndRendering(cmd);
        }).ok());
        Result<std::vector<uint8_t>> pixels = readbackColor(*ctx, *target);
        ASSERT_TRUE(pixels.ok());
        images[writeUv] = *pixels;
        vkDestroyPipeline(ctx->device, *pipeline, nullptr);
        vkDestroyShaderModule(ctx->device, *fragModule, nullptr);
    }
    size_t covered = 0, wrong = 0;
    double worst = 0.0;
    for (size_t i = 0; i < images[0].size(); i += 4) {
        const uint8_t* param = &images[0][i];
        const uint8_t* attr = &images[1][i];
        if (param[3] == 0) continue; // background
        ++covered;
        const uint32_t patch = uint32_t(std::lround(param[2] / 255.0 * 7.0));
        if (patch != uint32_t(std::lround(attr[2] / 255.0 * 7.0))) continue; // a patch border pixel
        double expected[2];
        evaluateAttribute(*table, uv, {patch, param[0] / 255.0, param[1] / 255.0}, expected);
        const double e = std::max(std::abs(attr[0] / 255.0 * 2.0 - expected[0]), std::abs(attr[1] / 255.0 - expected[1]));
        worst = std::max(worst, e);
        if (e > 4.0 / 255.0) ++wrong;
    }
    std::printf("[ figures  ] caller's fragment stage: %zu covered pixels, uv against the CPU within %.4f (%zu over "
                "4/255)\n", covered, worst, wrong);
    EXPECT_GT(covered, 1000u);
    EXPECT_EQ(wrong, 0u);
    destroyOffscreenTarget(*ctx, *target);
    destroyStorageSet(*ctx, *set);
    destroyBuffer(*ctx, *none);
    destroyStorageLayout(*ctx, *layout);
    vkDestroyShaderModule(ctx->device, *teseModule, nullptr);
    destroyGpuPatchTable(*ctx, *g);
}

} // namespace
} // namespace quintess::test
