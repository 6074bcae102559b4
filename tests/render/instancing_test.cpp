// The public draw in an engine's frame (vk_tessellation.h): pipeline options (MSAA, culling,
// depth, blending, the caller's own descriptor sets and push constants), model and normal
// matrices per instance, back-face culling in the control stage and the varyings a caller's
// fragment stage reads (world position, normal, tangent frame, patch and (u, v)).
#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <list>
#include <random>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "render_test_util.h"

#include "quintess/vk_commands.h"
#include "quintess/vk_glsl_compiler.h"
#include "quintess/vk_shaders.h"
#include "quintess/vk_tessellation.h"
#include "quintess/vk_targets.h"

namespace quintess::test {
namespace {

// A flat colour: the fragment stage the option tests draw with.
const char* kFlatFragment = R"(#version 450
layout(location = 0) in vec3 qtWorldPosition;
layout(location = 1) in vec3 qtWorldNormal;
layout(location = 0) out vec4 color;
void main() { color = vec4(FLAT_RED, 0.0, 0.0, 1.0); }
)";

/// What one scene draws: the pipeline, the draws (all in one rendering) and the instances.
struct Scene {
    TessellationPipelineOptions pipe;
    std::vector<TessellationParams> draws;
    std::vector<gpu::GpuTessInstance> instances; // empty: no instance buffer
    uint32_t size = 256;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    VkDescriptorSet callerSet = VK_NULL_HANDLE;  // bound as set 1
    std::vector<uint8_t> callerPush;             // pushed at offset sizeof(GpuTessParams), fragment stage
    uint32_t captureCapacity = 0;                // > 0: vertex capture of every draw
    float clearDepth = 1.0f;                     // 0 for reverse Z
};

struct SceneResult {
    Image image;
    uint32_t tesInvocations = 0;                 // the capture counter (captureCapacity > 0)
    std::vector<gpu::GpuTessVertex> captured;
    double seconds = 0.0;
};

class EngineDraw : public test::VulkanTest {
protected:
    static glm::mat4 camera(const PatchTable& table, uint32_t size) {
        RenderOptions o;
        o.width = o.height = size;
        return glm::mat4(viewProjection(frameCamera(boundingBox(table), o), 1.0));
    }

    VkShaderModule fragment(const char* source, const std::vector<std::pair<std::string, std::string>>& defines = {}) {
        GlslCompileOptions co;
        co.defines = defines;
        Result<std::vector<uint32_t>> spirv = compileGlsl(ShaderStage::Fragment, source, "engine.frag", co);
        EXPECT_TRUE(spirv.ok()) << (spirv.ok() ? "" : spirv.error().message);
        if (!spirv) return VK_NULL_HANDLE;
        Result<VkShaderModule> m = createShaderModule(*ctx, *spirv);
        EXPECT_TRUE(m.ok());
        modules.push_back(m ? *m : VK_NULL_HANDLE);
        return m ? *m : VK_NULL_HANDLE;
    }

    void TearDown() override {
        if (ctx) {
            for (VkShaderModule m : modules) vkDestroyShaderModule(ctx->device, m, nullptr);
            for (auto& [options, tess] : pipelines) destroyGpuTessellator(*ctx, tess);
        }
        VulkanTest::TearDown();
    }

    // One tessellator per distinct set of plain options: lavapipe takes seconds to compile one,
    // and the culling tests draw dozens of scenes with a few pipelines. Pipelines with a caller's
    // shader, render pass, layouts or push ranges are made for their scene alone.
    static bool plain(const TessellationPipelineOptions& o) {
        return !o.fragmentShader && !o.renderPass && o.setLayouts.empty() && o.pushConstantRanges.empty();
    }
    static bool samePlainOptions(const TessellationPipelineOptions& a, const TessellationPipelineOptions& b) {
        return a.type == b.type && a.polygonMode == b.polygonMode && a.varyings == b.varyings &&
               a.colorFormat == b.colorFormat && a.depthFormat == b.depthFormat && a.subpass == b.subpass &&
               a.capturePrimitives == b.capturePrimitives && a.samples == b.samples && a.cullMode == b.cullMode &&
               a.frontFace == b.frontFace && a.depthTest == b.depthTest && a.depthWrite == b.depthWrite &&
               a.depthCompare == b.depthCompare && std::memcmp(&a.blend, &b.blend, sizeof a.blend) == 0;
    }
    const GpuTessellator* cachedTessellator(const TessellationPipelineOptions& o) {
        for (auto& [options, tess] : pipelines)
            if (samePlainOptions(options, o)) return &tess;
        Result<GpuTessellator> tess = createGpuTessellator(*ctx, o);
        EXPECT_TRUE(tess.ok()) << (tess.ok() ? "" : tess.error().message);
        if (!tess) return nullptr;
        pipelines.emplace_back(o, std::move(*tess));
        return &pipelines.back().second;
    }
    std::list<std::pair<TessellationPipelineOptions, GpuTessellator>> pipelines;

    SceneResult draw(const PatchTable& table, Scene scene) {
        SceneResult out;
        scene.pipe.type = table.type;
        scene.pipe.samples = scene.samples;
        Result<GpuTessellator> own = plain(scene.pipe) ? Result<GpuTessellator>(Error{"cached"})
                                                       : createGpuTessellator(*ctx, scene.pipe);
        EXPECT_TRUE(own.ok() || plain(scene.pipe)) << (own.ok() ? "" : own.error().message);
        const GpuTessellator* tess = own ? &*own : cachedTessellator(scene.pipe);
        Result<GpuPatchTable> patches = uploadPatchTable(*ctx, table);
        Result<OffscreenTarget> target = createOffscreenTarget(*ctx, scene.size, scene.size, scene.samples);
        EXPECT_TRUE(patches.ok() && target.ok());
        const uint32_t capacity = std::max(1u, scene.captureCapacity);
        Result<GpuBuffer> capture = createBuffer(*ctx, 16 + VkDeviceSize(capacity) * sizeof(gpu::GpuTessVertex),
                                                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                 MemoryUsage::HostVisible, "test capture");
        Result<GpuBuffer> instances = Error{"none"};
        if (!scene.instances.empty()) {
            const VkDeviceSize bytes = scene.instances.size() * sizeof(gpu::GpuTessInstance);
            instances = createBuffer(*ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::HostVisible, "instances");
            EXPECT_TRUE(instances.ok());
            if (instances) {
                EXPECT_TRUE(uploadBuffer(*ctx, *instances, scene.instances.data(), bytes).ok());
            }
        }
        if (tess && patches && target && capture) {
            Result<StorageSet> set = createTessellationSet(*ctx, *tess, *patches, capture->buffer, VK_NULL_HANDLE,
                                                           instances ? instances->buffer : VK_NULL_HANDLE);
            EXPECT_TRUE(set.ok());
            Status s = set ? Status{} : Status(set.error());
            if (s) {
                const auto start = std::chrono::steady_clock::now();
                s = submitOneShot(*ctx, [&](VkCommandBuffer cmd) {
                    vkCmdFillBuffer(cmd, capture->buffer, 0, 16, 0);
                    VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_TRANSFER_WRITE_BIT,
                                      VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT};
                    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
                                         VK_PIPELINE_STAGE_TESSELLATION_EVALUATION_SHADER_BIT, 0, 1, &b, 0, nullptr, 0,
                                         nullptr);
                    const float clear[4] = {0, 0, 0, 1};
                    recordBeginRendering(cmd, *target, clear, scene.clearDepth);
                    if (scene.callerSet)
                        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, tess->layout.layout, 1, 1,
                                                &scene.callerSet, 0, nullptr);
                    if (!scene.callerPush.empty())
                        vkCmdPushConstants(cmd, tess->layout.layout, kTessellationPushConstantStages,
                                           sizeof(gpu::GpuTessParams), uint32_t(scene.callerPush.size()),
                                           scene.callerPush.data());
                    for (TessellationParams p : scene.draws) {
                        p.captureCapacity = capacity;
                        recordTessellatedDraw(cmd, *tess, set->set, *patches, p);
                    }
                    vkCmdEndRendering(cmd);
                    recordHostReadBarrier(cmd);
                });
                out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            }
            if (s) s = readbackBuffer(*ctx, *capture, &out.tesInvocations, 4);
            if (s && scene.captureCapacity > 0) {
                out.captured.resize(std::min(out.tesInvocations, scene.captureCapacity));
                s = readbackBuffer(*ctx, *capture, out.captured.data(), out.captured.size() * sizeof(gpu::GpuTessVertex), 16);
            }
            EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
            Result<std::vector<uint8_t>> rgba = readbackColor(*ctx, *target);
            EXPECT_TRUE(rgba.ok());
            if (rgba) out.image = Image{scene.size, scene.size, *rgba};
            if (set) destroyStorageSet(*ctx, *set);
        }
        if (instances) destroyBuffer(*ctx, *instances);
        if (capture) destroyBuffer(*ctx, *capture);
        if (target) destroyOffscreenTarget(*ctx, *target);
        if (patches) destroyGpuPatchTable(*ctx, *patches);
        if (own) destroyGpuTessellator(*ctx, *own);
        return out;
    }

    static TessellationParams params(const glm::mat4& viewProjection, uint32_t size, float level) {
        TessellationParams p;
        p.viewProjection = viewProjection;
        p.viewport = {float(size), float(size)};
        p.uniformLevel = level;
        return p;
    }

    /// Pixels whose red channel is neither 0 nor 255 (blends of the flat colour and the background).
    static size_t partialPixels(const Image& image) {
        size_t n = 0;
        for (size_t i = 0; i < image.rgba.size(); i += 4) n += image.rgba[i] != 0 && image.rgba[i] != 255;
        return n;
    }
    static size_t pixelsWithRed(const Image& image, int red, int tolerance = 1) {
        size_t n = 0;
        for (size_t i = 0; i < image.rgba.size(); i += 4) n += std::abs(int(image.rgba[i]) - red) <= tolerance;
        return n;
    }
    static size_t differingPixels(const Image& a, const Image& b) {
        ImageDiffOptions exact;
        exact.threshold = 0;
        return diffImages(a, b, exact).badPixels;
    }

    /// A caller's own descriptor set (set 1 of its pipelines): one uniform buffer at binding 0,
    /// read by the fragment stage, holding `bytes` of `data`.
    struct UniformSet {
        VkDescriptorSetLayout layout = VK_NULL_HANDLE;
        VkDescriptorPool pool = VK_NULL_HANDLE;
        VkDescriptorSet set = VK_NULL_HANDLE;
        GpuBuffer buffer;
    };
    void makeUniformSet(const void* data, size_t bytes, const char* name, UniformSet& u) {
        const VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
                                                   nullptr};
        VkDescriptorSetLayoutCreateInfo li{};
        li.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
        li.bindingCount = 1;
        li.pBindings = &binding;
        ASSERT_EQ(vkCreateDescriptorSetLayout(ctx->device, &li, nullptr, &u.layout), VK_SUCCESS);
        const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1};
        VkDescriptorPoolCreateInfo pi{};
        pi.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
        pi.maxSets = 1;
        pi.poolSizeCount = 1;
        pi.pPoolSizes = &poolSize;
        ASSERT_EQ(vkCreateDescriptorPool(ctx->device, &pi, nullptr, &u.pool), VK_SUCCESS);
        VkDescriptorSetAllocateInfo ai{};
        ai.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
        ai.descriptorPool = u.pool;
        ai.descriptorSetCount = 1;
        ai.pSetLayouts = &u.layout;
        ASSERT_EQ(vkAllocateDescriptorSets(ctx->device, &ai, &u.set), VK_SUCCESS);
        Result<GpuBuffer> ubo = createBuffer(*ctx, bytes, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUsage::HostVisible, name);
        ASSERT_TRUE(ubo.ok()) << ubo.error().message;
        u.buffer = std::move(*ubo);
        ASSERT_TRUE(uploadBuffer(*ctx, u.buffer, data, bytes).ok());
        VkDescriptorBufferInfo bi{u.buffer.buffer, 0, VK_WHOLE_SIZE};
        VkWriteDescriptorSet w{};
        w.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        w.dstSet = u.set;
        w.descriptorCount = 1;
        w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        w.pBufferInfo = &bi;
        vkUpdateDescriptorSets(ctx->device, 1, &w, 0, nullptr);
    }
    void destroyUniformSet(UniformSet& u) {
        destroyBuffer(*ctx, u.buffer);
        vkDestroyDescriptorPool(ctx->device, u.pool, nullptr);
        vkDestroyDescriptorSetLayout(ctx->device, u.layout, nullptr);
    }

    std::vector<VkShaderModule> modules;
};

// 4x MSAA resolved: the silhouette of a flat white surface gets the blends 1x never has.
TEST_F(EngineDraw, MsaaFourSamplesResolves) {
    const PatchTable table = test::g1Table(test::loadMesh("cgal_sphere966.obj"));
    Scene scene;
    scene.pipe.fragmentShader = fragment(kFlatFragment, {{"FLAT_RED", "1.0"}});
    scene.draws = {params(camera(table, 128), 128, 3.0f)};
    scene.size = 128;
    const SceneResult one = draw(table, scene);
    scene.samples = VK_SAMPLE_COUNT_4_BIT;
    const SceneResult four = draw(table, scene);
    std::printf("[ figures  ] sphere966 128^2 flat white: %zu partly covered pixels at 1x, %zu at 4x\n",
                partialPixels(one.image), partialPixels(four.image));
    EXPECT_EQ(partialPixels(one.image), 0u);
    EXPECT_GT(partialPixels(four.image), 50u);
    EXPECT_GT(pixelsWithRed(four.image, 255, 0), 2000u);
}

// Cull mode, depth compare and write, blending: each option reaches the pipeline.
TEST_F(EngineDraw, CullDepthAndBlendOptions) {
    const PatchTable table = test::g1Table(test::loadMesh("cgal_sphere966.obj"));
    Scene base;
    base.size = 128;
    base.pipe.fragmentShader = fragment(kFlatFragment, {{"FLAT_RED", "0.25"}});
    base.draws = {params(camera(table, 128), 128, 3.0f)};
    const SceneResult plain = draw(table, base);
    const size_t covered = pixelsWithRed(plain.image, 64);
    EXPECT_GT(covered, 2000u);

    Scene culled = base;
    culled.pipe.cullMode = VK_CULL_MODE_FRONT_AND_BACK;
    EXPECT_EQ(pixelsWithRed(draw(table, culled).image, 64), 0u);
    // A closed surface: culling one winding keeps the picture's coverage (the other side is hidden).
    size_t backCovered = 0, frontCovered = 0;
    culled.pipe.cullMode = VK_CULL_MODE_BACK_BIT;
    backCovered = pixelsWithRed(draw(table, culled).image, 64);
    culled.pipe.cullMode = VK_CULL_MODE_FRONT_BIT;
    frontCovered = pixelsWithRed(draw(table, culled).image, 64);
    EXPECT_EQ(std::max(backCovered, frontCovered), covered);

    Scene greater = base; // depth cleared to 1: nothing is greater
    greater.pipe.depthCompare = VK_COMPARE_OP_GREATER;
    EXPECT_EQ(pixelsWithRed(draw(table, greater).image, 64), 0u);

    // Additive blending without depth test: the front and back layers of the sphere add up.
    Scene blended = base;
    blended.pipe.depthTest = false;
    blended.pipe.blend.blendEnable = VK_TRUE;
    blended.pipe.blend.srcColorBlendFactor = VK_BLEND_FACTOR_ONE;
    blended.pipe.blend.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
    const Image added = draw(table, blended).image;
    std::printf("[ figures  ] additive blend: %zu pixels of two layers (red 128), %zu opaque (64)\n",
                pixelsWithRed(added, 128), pixelsWithRed(plain.image, 64));
    EXPECT_GT(pixelsWithRed(added, 128), covered / 2);
    EXPECT_EQ(pixelsWithRed(plain.image, 128), 0u);

    // Depth write: with LESS, a second identical draw (additive) adds nothing where the first
    // wrote its depths; without depth writes it adds everything again.
    Scene once = blended;
    once.pipe.depthTest = true;
    once.pipe.depthCompare = VK_COMPARE_OP_LESS;
    const Image one = draw(table, once).image;
    Scene twice = once;
    twice.draws.push_back(twice.draws[0]);
    EXPECT_EQ(differingPixels(draw(table, twice).image, one), 0u);
    twice.pipe.depthWrite = false;
    const Image unwritten = draw(table, twice).image;
    EXPECT_GT(differingPixels(unwritten, one), covered / 2);
}

// The caller's fragment stage reads a uniform buffer of its own in set 1 and a push constant of
// its own after GpuTessParams: the pixels have the colour it was given.
TEST_F(EngineDraw, CallerSetOneUniformAndPushConstants) {
    const char* frag = R"(#version 450
layout(set = 1, binding = 0) uniform Material { vec4 color; } material;
layout(push_constant) uniform CallerPush { layout(offset = 96) float blue; } callerPush;
layout(location = 0) in vec3 qtWorldPosition;
layout(location = 1) in vec3 qtWorldNormal;
layout(location = 0) out vec4 color;
void main() { color = vec4(material.color.rg, callerPush.blue, 1.0); }
)";
    const glm::vec4 material(0.8f, 0.4f, 0.0f, 1.0f);
    UniformSet uniforms;
    makeUniformSet(&material, sizeof(material), "material", uniforms);
    if (HasFatalFailure()) return;
    const VkDescriptorSetLayout setLayout = uniforms.layout;
    const VkDescriptorSet set = uniforms.set;

    const PatchTable table = test::g1Table(test::loadMesh("loop_toroidal_tet.obj"));
    Scene scene;
    scene.size = 96;
    scene.pipe.fragmentShader = fragment(frag);
    scene.pipe.setLayouts = {setLayout};
    scene.pipe.pushConstantRanges = {{VK_SHADER_STAGE_FRAGMENT_BIT, uint32_t(sizeof(gpu::GpuTessParams)), 4}};
    scene.callerSet = set;
    const float blue = 0.6f;
    scene.callerPush.resize(4);
    std::memcpy(scene.callerPush.data(), &blue, 4);
    scene.draws = {params(camera(table, 96), 96, 4.0f)};
    const Image image = draw(table, scene).image;
    size_t given = 0, other = 0;
    for (size_t i = 0; i < image.rgba.size(); i += 4) {
        const uint8_t* px = &image.rgba[i];
        if (px[0] == 204 && px[1] == 102 && px[2] == 153) ++given;
        else if (px[0] || px[1] || px[2]) ++other;
    }
    std::printf("[ figures  ] caller's set 1 colour on %zu of %d pixels, %zu others\n", given, 96 * 96, other);
    EXPECT_GT(given, 1000u);
    EXPECT_EQ(other, 0u);

    // A range overlapping GpuTessParams is an error naming the range.
    TessellationPipelineOptions bad;
    bad.pushConstantRanges = {{VK_SHADER_STAGE_FRAGMENT_BIT, 64, 16}};
    Result<GpuTessellator> refused = createGpuTessellator(*ctx, bad);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("[64, 80)"), std::string::npos) << refused.error().message;

    destroyUniformSet(uniforms);
}

glm::mat4 translateScale(glm::vec3 t, glm::vec3 s) {
    glm::mat4 m(1.0f);
    m[0][0] = s.x;
    m[1][1] = s.y;
    m[2][2] = s.z;
    m[3] = glm::vec4(t, 1.0f);
    return m;
}

// Three instances in one draw are the three single draws with those matrices, pixel for pixel;
// one instance partly off screen is culled per instance (fewer evaluated vertices than without).
TEST_F(EngineDraw, InstancedDrawEqualsSingleDraws) {
    const PatchTable table = test::g1Table(test::loadMesh("loop_toroidal_tet.obj"));
    const BoundingBox box = boundingBox(table);
    const glm::vec3 c = glm::vec3((box.min + box.max) * 0.5);
    const float r = float(glm::length(box.max - box.min)) * 0.5f;
    const glm::mat4 viewProjection = camera(table, 160);
    // Around the mesh's centre c: scaled to 0.4 (the first non-uniformly) and moved left, kept,
    // moved right until partly off screen.
    auto placed = [&](glm::vec3 offset, glm::vec3 scale) {
        return translateScale(c + offset, scale) * translateScale(-c, glm::vec3(1.0f));
    };
    Scene scene;
    scene.size = 160;
    scene.instances = {tessellationInstance(placed({-0.6f * r, 0, 0}, {0.3f, 0.5f, 0.4f})),
                       tessellationInstance(placed({0, 0, 0}, glm::vec3(0.4f))),
                       tessellationInstance(placed({1.1f * r, 0.2f * r, 0}, glm::vec3(0.4f)))};
    scene.captureCapacity = 1;
    TessellationParams p = params(viewProjection, 160, 5.0f);
    p.instanceTransforms = true;
    p.instanceCount = 3;
    scene.draws = {p};
    const SceneResult instanced = draw(table, scene);
    scene.draws.clear();
    for (uint32_t i = 0; i < 3; ++i) {
        p.instanceCount = 1;
        p.firstInstance = i;
        scene.draws.push_back(p);
    }
    const SceneResult single = draw(table, scene);
    scene.draws = {p};
    scene.draws[0].instanceCount = 3;
    scene.draws[0].firstInstance = 0;
    scene.draws[0].cullOutsideFrustum = false;
    const SceneResult unculled = draw(table, scene);
    std::printf("[ figures  ] 3 instances: %zu pixels differ from 3 single draws; TES vertices %u (culled) vs %u\n",
                differingPixels(instanced.image, single.image), instanced.tesInvocations, unculled.tesInvocations);
    EXPECT_EQ(differingPixels(instanced.image, single.image), 0u);
    EXPECT_EQ(instanced.tesInvocations, single.tesInvocations);
    EXPECT_LT(instanced.tesInvocations, unculled.tesInvocations);
    // The instances are where their matrices put them: not the untransformed picture.
    Scene identity = scene;
    identity.draws[0].instanceTransforms = false;
    EXPECT_GT(differingPixels(draw(table, identity).image, instanced.image), 500u);
}

// Captured positions and derivatives of a transformed draw are model * CPU; normals, with a
// non-uniform scale, follow the normal matrix (and differ from model * normal).
TEST_F(EngineDraw, TransformedCaptureMatchesTheCpu) {
    const PatchTable table = test::g1Table(test::loadMesh("loop_toroidal_tet.obj"));
    glm::mat4 model = translateScale(glm::vec3(0.5f, -1.0f, 2.0f), glm::vec3(2.0f, 0.5f, 1.0f));
    model = model * glm::mat4(glm::mat3(glm::vec3(0.8f, 0.6f, 0), glm::vec3(-0.6f, 0.8f, 0), glm::vec3(0, 0, 1)));
    Scene scene;
    scene.size = 64;
    scene.instances = {tessellationInstance(glm::mat4(1.0f)), tessellationInstance(model)};
    scene.captureCapacity = 200000;
    TessellationParams p = params(camera(table, 64), 64, 3.0f);
    p.cullOutsideFrustum = false;
    p.instanceTransforms = true;
    p.firstInstance = 1;
    scene.draws = {p};
    const SceneResult r = draw(table, scene);
    ASSERT_GT(r.captured.size(), 100u);
    ASSERT_EQ(r.captured.size(), r.tesInvocations);
    const glm::dmat4 m(model);
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(m)));
    double position = 0, derivative = 0, normal = 0, naive = 0;
    for (const gpu::GpuTessVertex& v : r.captured) {
        const PatchSample s = evaluatePatch(table, {v.patchIndex, v.u, v.v}, 1);
        position = std::max(position, glm::length(glm::dvec3(v.position) - glm::dvec3(m * glm::dvec4(s.position, 1.0))));
        derivative = std::max(derivative, glm::length(glm::dvec3(v.du) - glm::dmat3(m) * s.du));
        const glm::dvec3 n = glm::normalize(normalMatrix * s.normal);
        normal = std::max(normal, glm::length(glm::dvec3(v.normal) - n));
        naive = std::max(naive, glm::length(glm::normalize(glm::dmat3(m) * s.normal) - n));
    }
    std::printf("[ figures  ] transformed capture, %zu vertices: max |p - M p_cpu| %.2e, |du - M du| %.2e, "
                "|n - N n| %.2e (M n would be off by %.2f)\n", r.captured.size(), position, derivative, normal, naive);
    EXPECT_LT(position, 1e-4);
    EXPECT_LT(derivative, 1e-3);
    EXPECT_LT(normal, 1e-3);
    EXPECT_GT(naive, 0.1);

    // Shared edges stay bit-identical per instance: the transformed draw has exactly as many
    // distinct positions (bit patterns) as the untransformed one, whose edge vertices are shared.
    scene.draws[0].firstInstance = 0;
    const SceneResult identity = draw(table, scene);
    auto distinct = [](const std::vector<gpu::GpuTessVertex>& vertices) {
        std::set<std::array<uint32_t, 3>> bits;
        for (const gpu::GpuTessVertex& v : vertices) {
            std::array<uint32_t, 3> b{};
            std::memcpy(b.data(), &v.position, sizeof(b));
            bits.insert(b);
        }
        return bits.size();
    };
    std::printf("[ figures  ] distinct positions: %zu untransformed, %zu transformed (of %zu records)\n",
                distinct(identity.captured), distinct(r.captured), r.captured.size());
    EXPECT_EQ(distinct(r.captured), distinct(identity.captured));
    EXPECT_LT(distinct(r.captured), r.captured.size());
}

// Back-face culling in the control stage drops patches and no visible pixel, on a convex and
// a non-convex closed surface (the draw-time gains are the bench's cull_* keys).
TEST_F(EngineDraw, BackFaceCullingKeepsThePicture) {
    struct Case { const char* mesh; float level; uint32_t size; };
    // The cow (5,804 faces) at a lower level.
    for (const Case& c : {Case{"cgal_sphere966.obj", 16.0f, 512}, Case{"cgal_cow.off", 6.0f, 384}}) {
        const PatchTable table = test::g1Table(test::loadMesh(c.mesh));
        for (float shift : {0.0f, 1.0f}) { // 1: half the mesh off screen
            glm::mat4 s(1.0f);
            s[3][0] = shift;
            Scene scene;
            scene.size = c.size;
            scene.captureCapacity = 1;
            TessellationParams p = params(s * camera(table, c.size), c.size, c.level);
            p.cullOutsideFrustum = false;
            scene.draws = {p};
            const SceneResult none = draw(table, scene);
            scene.draws[0].cullOutsideFrustum = true;
            const SceneResult frustum = draw(table, scene);
            scene.draws[0].cullBackFaces = true;
            const SceneResult both = draw(table, scene);
            scene.draws[0].cullOutsideFrustum = false;
            const SceneResult back = draw(table, scene);
            std::printf("[ figures  ] %s level %.0f %u^2 shift %.0f: TES vertices / draw seconds: no culling %u %.3f, "
                        "frustum %u %.3f, back faces %u %.3f, both %u %.3f; pixels differing %zu %zu %zu\n",
                        c.mesh, c.level, c.size, shift, none.tesInvocations, none.seconds, frustum.tesInvocations,
                        frustum.seconds, back.tesInvocations, back.seconds, both.tesInvocations, both.seconds,
                        differingPixels(none.image, frustum.image), differingPixels(none.image, back.image),
                        differingPixels(none.image, both.image));
            EXPECT_EQ(differingPixels(none.image, back.image), 0u) << c.mesh;
            EXPECT_EQ(differingPixels(none.image, both.image), 0u) << c.mesh;
            EXPECT_LT(double(back.tesInvocations), 0.75 * none.tesInvocations) << c.mesh;
        }
    }
}

// The varyings of docs/RENDERER.md in a caller's fragment stage: patch index and (u, v) as
// colour, checked against the CPU (the patch's point at that (u, v) projects into the pixel);
// world position, normal and tangent frame checked in the stage (green where they agree with
// the pixel's position and each other).
TEST_F(EngineDraw, VaryingsReachTheCallersFragmentStage) {
    const char* frag = R"(#version 450
#extension GL_GOOGLE_include_directive : require
#include "quintess_shared.h"
layout(set = 1, binding = 0) uniform Camera { mat4 viewProjection; vec4 viewport; } cam;
layout(location = QUINTESS_TESE_LOCATION_POSITION) in vec3 position;
layout(location = QUINTESS_TESE_LOCATION_NORMAL) in vec3 normal;
layout(location = QUINTESS_TESE_LOCATION_DU) in vec3 du;
layout(location = QUINTESS_TESE_LOCATION_DV) in vec3 dv;
layout(location = QUINTESS_TESE_LOCATION_PATCH) flat in uint patchIndex;
layout(location = QUINTESS_TESE_LOCATION_UV) in vec2 uv;
layout(location = 0) out vec4 color;
void main() {
#ifdef CHECK_FRAME
    vec4 c = cam.viewProjection * vec4(position, 1.0);
    vec2 pixel = (c.xy / c.w * 0.5 + 0.5) * cam.viewport.xy;
    bool here = distance(pixel, gl_FragCoord.xy) < 1.0;
    bool frame = dot(normalize(cross(du, dv)), normalize(normal)) > 0.99;
    color = vec4(here ? 1.0 : 0.0, frame ? 1.0 : 0.0, 1.0, 1.0);
#else
    color = vec4(float(patchIndex & 255u) / 255.0, float(patchIndex >> 8) / 255.0, uv);
#endif
}
)";
    const PatchTable table = test::g1Table(test::loadMesh("loop_toroidal_tet.obj"));
    const uint32_t size = 128;
    const glm::mat4 vp = camera(table, size);
    struct CameraBlock { glm::mat4 viewProjection; glm::vec4 viewport; } block{vp, {float(size), float(size), 0, 0}};
    UniformSet uniforms;
    makeUniformSet(&block, sizeof(block), "camera", uniforms);
    if (HasFatalFailure()) return;
    const VkDescriptorSetLayout setLayout = uniforms.layout;
    const VkDescriptorSet set = uniforms.set;

    Scene scene;
    scene.size = size;
    scene.pipe.setLayouts = {setLayout};
    scene.callerSet = set;
    scene.draws = {params(vp, size, 6.0f)};
    scene.pipe.varyings = true;
    scene.pipe.fragmentShader = fragment(frag);
    const Image coords = draw(table, scene).image;
    scene.pipe.fragmentShader = fragment(frag, {{"CHECK_FRAME", "1"}});
    const Image frame = draw(table, scene).image;

    size_t covered = 0, near = 0, here = 0, framed = 0;
    double worst = 0;
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const uint8_t* px = &coords.rgba[(size_t(y) * size + x) * 4];
            const uint8_t* fx = &frame.rgba[(size_t(y) * size + x) * 4];
            if (fx[2] != 255) continue; // background
            ++covered;
            here += fx[0] == 255;
            framed += fx[1] == 255;
            const uint32_t patch = px[0] | uint32_t(px[1]) << 8;
            if (patch >= table.patchCount()) continue;
            const PatchSample s = evaluatePatch(table, {patch, px[2] / 255.0, px[3] / 255.0}, 1);
            const glm::dvec4 c = glm::dmat4(vp) * glm::dvec4(s.position, 1.0);
            const glm::dvec2 pixel = (glm::dvec2(c) / c.w * 0.5 + 0.5) * double(size);
            const double d = glm::length(pixel - glm::dvec2(x + 0.5, y + 0.5));
            worst = std::max(worst, d);
            near += d < 3.0;
        }
    std::printf("[ figures  ] varyings on %zu pixels: patch+uv within 3 px of the CPU point %zu (worst %.2f px), "
                "position at the pixel %zu, tangent frame along the normal %zu\n",
                covered, near, worst, here, framed);
    EXPECT_GT(covered, 2000u);
    EXPECT_GE(double(near), 0.99 * covered);
    EXPECT_GE(double(here), 0.99 * covered);
    EXPECT_GE(double(framed), 0.99 * covered);

    destroyUniformSet(uniforms);
}


// ---- Back-face culling of every patch type (quintess_cull.glsl) -----------------------------

// Interior points reweighted: rational quintic triangles with the same boundary curves (so the
// surface stays closed), weights in [0.6, 1.6].
PatchTable rationalQuintics(PatchTable t, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> weight(0.6, 1.6);
    for (uint32_t p = 0; p < t.patchCount(); ++p)
        for (uint32_t i : {7u, 8u, 9u, 12u, 13u, 16u}) { // b_ijk with i, j, k >= 1
            uint32_t& index = t.controlIndices[size_t(p) * 21 + i];
            t.controlPoints.push_back(t.controlPoints[index] * weight(rng));
            index = uint32_t(t.controlPoints.size() - 1);
        }
    return t;
}

// The same torus with every weight 1.
PatchTable polynomialBBTorus() {
    PatchTable t = closedBBTorus(8, 12);
    for (glm::dvec4& q : t.controlPoints) q /= q.w;
    return t;
}

struct CullTable {
    const char* name;
    PatchTable table;
    bool culled; // the type is back-face culled
};

std::vector<CullTable> cullTables() {
    const TriangleMesh sphere = test::loadMesh("cgal_sphere966.obj");
    return {{"rational BB torus", closedBBTorus(8, 12), true},
            {"polynomial BB torus", polynomialBBTorus(), true},
            {"rational quintic sphere966", rationalQuintics(test::g1Table(sphere), 7), true},
            {"polynomial quintic sphere966", test::g1Table(sphere), true},
            {"Gregory sphere966", test::g1LocalTable(sphere), true}};
}

/// A camera of each kind on the table's frame: view-projection and whether it is reverse Z.
struct CameraKind {
    const char* name;
    glm::mat4 viewProjection;
    bool reverseDepth;
};

std::vector<CameraKind> cameraKinds(const PatchTable& table) {
    RenderOptions o;
    o.width = o.height = 256;
    const RenderCamera c = frameCamera(boundingBox(table), o);
    const glm::dmat4 view = glm::lookAtRH(c.eye, c.target, c.up);
    const double r = 0.55 * boundingBox(table).diagonal(), fov = glm::radians(c.fovYDegrees);
    auto flipY = [&](glm::dmat4 proj) {
        proj[1][1] *= -1.0;
        return glm::mat4(proj * view);
    };
    return {{"perspective", flipY(glm::perspectiveRH_ZO(fov, 1.0, c.nearPlane, c.farPlane)), false},
            {"perspective reverse Z", flipY(glm::perspectiveRH_ZO(fov, 1.0, c.farPlane, c.nearPlane)), true},
            {"orthographic", flipY(glm::orthoRH_ZO(-r, r, -r, r, c.nearPlane, c.farPlane)), false},
            {"orthographic reverse Z", flipY(glm::orthoRH_ZO(-r, r, -r, r, c.farPlane, c.nearPlane)), true}};
}

// Culling on and off give the same pixels, for every patch type and camera kind, and the
// evaluation stage runs fewer vertices for each culled type (Gregory triangles: as many).
TEST_F(EngineDraw, BackFaceCullingOfEveryPatchTypeKeepsThePicture) {
    for (const CullTable& t : cullTables())
        for (const CameraKind& cam : cameraKinds(t.table)) {
            Scene scene;
            scene.captureCapacity = 1;
            scene.pipe.depthCompare = cam.reverseDepth ? VK_COMPARE_OP_GREATER_OR_EQUAL : VK_COMPARE_OP_LESS_OR_EQUAL;
            scene.clearDepth = cam.reverseDepth ? 0.0f : 1.0f;
            TessellationParams p = params(cam.viewProjection, scene.size, 5.0f);
            p.reverseDepth = cam.reverseDepth;
            scene.draws = {p};
            const SceneResult none = draw(t.table, scene);
            scene.draws[0].cullBackFaces = true;
            const SceneResult back = draw(t.table, scene);
            size_t covered = 0;
            for (size_t i = 0; i < none.image.rgba.size(); i += 4) covered += none.image.rgba[i] != 0;
            const double ratio = double(back.tesInvocations) / std::max(1u, none.tesInvocations);
            std::printf("[ figures  ] %s, %s: TES vertices %u unculled, %u back faces culled (%.3f); %zu covered, %zu "
                        "pixels differing\n", t.name, cam.name, none.tesInvocations, back.tesInvocations, ratio, covered,
                        differingPixels(none.image, back.image));
            EXPECT_GT(covered, none.image.rgba.size() / 4 / 10) << t.name << ", " << cam.name;
            EXPECT_EQ(differingPixels(none.image, back.image), 0u) << t.name << ", " << cam.name;
            if (t.culled) {
                EXPECT_LT(ratio, 0.75) << t.name << ", " << cam.name;
            } else {
                EXPECT_EQ(back.tesInvocations, none.tesInvocations) << t.name << ", " << cam.name;
            }
        }
}

// Gregory triangles whose incoming twist copies are moved by up to 0.3 of the patch's first edge:
// large twist differences, so that the rational blend matters (the boundary, and so the closed
// surface, unchanged).
PatchTable perturbedTwists(PatchTable t, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> offset(-0.3, 0.3);
    for (uint32_t p = 0; p < t.patchCount(); ++p) {
        const glm::dvec4 a = t.point(p, 0), b = t.point(p, 5);
        const double edge = glm::length(glm::dvec3(a) / a.w - glm::dvec3(b) / b.w);
        for (uint32_t i : {21u, 22u, 23u}) {
            uint32_t& index = t.controlIndices[size_t(p) * 24 + i];
            glm::dvec4 q = t.controlPoints[index];
            q += glm::dvec4(edge * q.w * glm::dvec3(offset(rng), offset(rng), offset(rng)), 0.0);
            t.controlPoints.push_back(q);
            index = uint32_t(t.controlPoints.size() - 1);
        }
    }
    return t;
}

// Never a wrong cull: from random eyes (near and far, perspective and orthographic), no patch
// the GPU culls has a sample (double, on a grid) whose normal cross(du, dv) faces the eye.
TEST_F(EngineDraw, CulledPatchesFaceAwayAtEverySample) {
    std::mt19937 rng(23);
    std::normal_distribution<double> gauss;
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::vector<CullTable> tables = cullTables();
    tables.push_back({"Gregory sphere966, twists perturbed",
                      perturbedTwists(test::g1LocalTable(test::loadMesh("cgal_sphere966.obj")), 5), true});
    for (const CullTable& t : tables) {
        const BoundingBox box = boundingBox(t.table);
        const glm::dvec3 centre = 0.5 * (box.min + box.max);
        const double radius = 0.5 * box.diagonal();
        const bool quad = t.table.type == PatchType::BBSurface;
        size_t culledTotal = 0, wrong = 0, samples = 0;
        for (int trial = 0; trial < 6; ++trial) {
            const glm::dvec3 d = glm::normalize(glm::dvec3(gauss(rng), gauss(rng), gauss(rng)));
            const bool orthographic = trial >= 4;
            const double distance = radius * (0.8 + 3.0 * uniform(rng));
            const glm::dvec3 eye = centre + d * (orthographic ? 3.0 * radius : distance);
            const glm::dvec3 up = std::abs(d.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
            const glm::dmat4 view = glm::lookAtRH(eye, centre, up);
            const glm::dmat4 proj = orthographic ? glm::orthoRH_ZO(-radius, radius, -radius, radius, 0.1 * radius, 6.0 * radius)
                                                 : glm::perspectiveRH_ZO(1.0, 1.0, 1e-3 * radius, 10.0 * radius);
            Scene scene;
            scene.size = 64;
            scene.captureCapacity = t.table.patchCount() * 16;
            TessellationParams p = params(glm::mat4(proj * view), scene.size, 1.0f);
            p.cullOutsideFrustum = false;
            p.cullBackFaces = true;
            scene.draws = {p};
            const SceneResult r = draw(t.table, scene);
            ASSERT_LE(r.tesInvocations, scene.captureCapacity);
            std::vector<bool> drawn(t.table.patchCount(), false);
            for (const gpu::GpuTessVertex& v : r.captured) drawn[v.patchIndex] = true;
            for (uint32_t patch = 0; patch < t.table.patchCount(); ++patch) {
                if (drawn[patch]) continue;
                ++culledTotal;
                const int n = 8;
                for (int i = 0; i <= n; ++i)
                    for (int j = 0; j <= n; ++j) {
                        if (!quad && i + j > n) continue;
                        const PatchSample s = evaluatePatch(t.table, {patch, double(i) / n, double(j) / n}, 1);
                        const glm::dvec3 normal = glm::cross(s.du, s.dv);
                        const glm::dvec3 toEye = orthographic ? d : eye - s.position;
                        ++samples;
                        wrong += glm::dot(normal, toEye) > 1e-12 * glm::length(normal) * glm::length(toEye);
                    }
            }
        }
        std::printf("[ figures  ] %s: %zu patches culled over 6 eyes, %zu samples checked, %zu facing the eye\n",
                    t.name, culledTotal, samples, wrong);
        EXPECT_EQ(wrong, 0u) << t.name;
        if (t.culled) {
            EXPECT_GT(culledTotal, size_t(t.table.patchCount())) << t.name; // > 1/6 culled on average
        } else {
            EXPECT_EQ(culledTotal, 0u) << t.name;
        }
    }
}

} // namespace
} // namespace quintess::test
