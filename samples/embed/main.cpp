// quintess-embed-sample: what a renderer author does to draw quintess patches in their own
// renderer, top to bottom, with nothing hidden in helpers that a real renderer would own.
//
//   1. load a triangle mesh and build its G1 patches (CPU, once): quintic triangles, or with
//      --construction local Gregory triangles
//   2. upload the patch table to the GPU (storage buffers, vk_patch_table.h)
//   3. create the renderer's OWN render pass and framebuffer
//   4. compile the renderer's OWN fragment shader from GLSL at run time (vk_glsl_compiler.h)
//   5. create the tessellation pipeline with that fragment module, inside that render pass
//   6. record the tessellated draw into the renderer's OWN command buffer and submit it
//   7. read the image back and write a PNG
//   8. evaluate a few surface points with the compute evaluator (e.g. for picking or placing
//      objects on the surface) and compare them with the CPU evaluator
//
// Usage: quintess-embed-sample MESH OUT.png [--size N] [--construction global|local] [--validation]
//                              [--min-pixels N] [--animate [--frames N]] [--second MESH2]
//   --construction  the G1 construction (g1_quintic.h): global (quintic triangles, the default)
//                   or local (Gregory triangles); everything after step 1 is the same for both
//   --validation    enable the Vulkan validation layer (+ synchronization validation); any
//                   validation message makes the sample exit 3
//   --min-pixels N  re-read OUT.png and exit 4 if fewer than N pixels differ from the background
//   --animate       the animated walkthrough instead (animate.cpp): skinning pass -> construction
//                   pass -> tessellated draw in one command buffer per frame, for --frames N
//                   (default 8); exit 5 if the last frame's control points differ from the CPU's
//   --second MESH2  a scene instead of one object: three instances of MESH and two of MESH2, each
//                   with its own model matrix (one instance buffer per mesh), in one render pass;
//                   the rightmost instance lies partly outside the view (frustum-culled per instance)
// Exit codes: 0 ok, 1 runtime error, 2 usage, 3 validation messages, 4 too few object pixels,
// 5 (--animate) GPU and CPU poses differ.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "animate.h"
#include "quintess/evaluate.h"
#include "quintess/g1_quintic.h"
#include "quintess/image.h"
#include "quintess/mesh.h"
#include "quintess/vk_context.h"
#include "quintess/vk_evaluator.h"
#include "quintess/vk_glsl_compiler.h"
#include "quintess/vk_patch_table.h"
#include "quintess/vk_shaders.h"
#include "quintess/vk_targets.h"
#include "quintess/vk_tessellation.h"

namespace quintess::embed {
namespace {

// The renderer's own fragment stage. The tessellation stages hand it the world-space position
// (location 0) and the true geometric normal (location 1) computed from the patch's analytic
// derivatives (vk_tessellation.h). Here: two-sided Lambert shading from a light direction the
// host injects as a #define, so the shader is genuinely composed at run time.
const char* kFragmentShader = R"(#version 450
layout(location = 0) in vec3 qtWorldPosition;
layout(location = 1) in vec3 qtWorldNormal;
layout(location = 0) out vec4 outColor;
void main() {
    vec3 n = normalize(qtWorldNormal);
    float lambert = abs(dot(n, normalize(LIGHT_DIR))); // two-sided: patches are not culled
    vec3 base = vec3(0.85, 0.55, 0.25);
    outColor = vec4(base * (0.2 + 0.8 * lambert), 1.0);
}
)";

// The clear colour; --min-pixels counts the pixels of the PNG that differ from it.
constexpr float kClear[4] = {0.08f, 0.08f, 0.12f, 1.0f};

struct Args {
    std::string meshPath, pngPath;
    uint32_t size = 256;
    G1Construction construction = G1Construction::Global;
    bool validation = false;
    long minPixels = -1;
    bool animate = false;
    uint32_t frames = 8;
    std::string secondPath; ///< --second: the scene of two meshes
};

int fail(const std::string& what, const std::string& message) {
    std::fprintf(stderr, "quintess-embed-sample: %s: %s\n", what.c_str(), message.c_str());
    return 1;
}

// The renderer's own error check (a real renderer has one already).
Status check(VkResult r, const char* what) {
    if (r == VK_SUCCESS) return {};
    return Error{std::string(what) + " failed (VkResult " + std::to_string(int(r)) + ")"};
}

// ---- command line -------------------------------------------------------------------------------
// Returns 0 when `args` is complete, else the exit code (2).
int parseArgs(int argc, char** argv, Args& args) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--size" && i + 1 < argc) args.size = uint32_t(std::strtoul(argv[++i], nullptr, 10));
        else if (a == "--construction" && i + 1 < argc) {
            Result<G1Construction> c = parseG1Construction(argv[++i]);
            if (!c) {
                std::fprintf(stderr, "quintess-embed-sample: --construction: %s\n", c.error().message.c_str());
                return 2;
            }
            args.construction = *c;
        } else if (a == "--validation") args.validation = true;
        else if (a == "--min-pixels" && i + 1 < argc) args.minPixels = std::strtol(argv[++i], nullptr, 10);
        else if (a == "--animate") args.animate = true;
        else if (a == "--frames" && i + 1 < argc) args.frames = uint32_t(std::strtoul(argv[++i], nullptr, 10));
        else if (a == "--second" && i + 1 < argc) args.secondPath = argv[++i];
        else if (!a.empty() && a[0] != '-' && args.meshPath.empty()) args.meshPath = a;
        else if (!a.empty() && a[0] != '-' && args.pngPath.empty()) args.pngPath = a;
        else {
            std::fprintf(stderr, "quintess-embed-sample: unknown argument '%s'\n", a.c_str());
            return 2;
        }
    }
    if (args.meshPath.empty() || args.pngPath.empty() || args.size < 16 || args.size > 4096 || args.frames < 1 ||
        args.frames > 10000) {
        std::fprintf(stderr, "usage: quintess-embed-sample MESH OUT.png [--size N (16..4096)] "
                             "[--construction global|local] [--validation] [--min-pixels N] "
                             "[--animate [--frames N (1..10000)]] [--second MESH2]\n");
        return 2;
    }
    return 0;
}

// ---- 3. the renderer's own render pass and framebuffer ----------------------------------------
// The images come from a small quintess helper (colour R8G8B8A8 + depth D32, already in
// attachment layouts); a renderer would use its swapchain or G-buffer images instead. The render
// pass and framebuffer are ours: quintess only needs the render pass handle to build a compatible
// pipeline.
struct OwnPass {
    VkRenderPass renderPass = VK_NULL_HANDLE;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
};

Status createOwnPass(VulkanContext& ctx, const OffscreenTarget& target, OwnPass& pass) {
    VkAttachmentDescription attachments[2] = {};
    attachments[0].format = target.colorFormat;
    attachments[0].samples = VK_SAMPLE_COUNT_1_BIT;
    attachments[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    attachments[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachments[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachments[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    // The target keeps its images in these layouts between passes (and readbackColor expects it).
    attachments[0].initialLayout = attachments[0].finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    attachments[1] = attachments[0];
    attachments[1].format = target.depthFormat;
    attachments[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachments[1].initialLayout = attachments[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    const VkAttachmentReference colorRef{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    const VkAttachmentReference depthRef{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &colorRef;
    subpass.pDepthStencilAttachment = &depthRef;
    VkRenderPassCreateInfo renderPassInfo{};
    renderPassInfo.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
    renderPassInfo.attachmentCount = 2;
    renderPassInfo.pAttachments = attachments;
    renderPassInfo.subpassCount = 1;
    renderPassInfo.pSubpasses = &subpass;
    if (Status s = check(vkCreateRenderPass(ctx.device, &renderPassInfo, nullptr, &pass.renderPass),
                         "vkCreateRenderPass");
        !s)
        return s;
    const VkImageView views[2] = {target.colorView, target.depthView};
    VkFramebufferCreateInfo framebufferInfo{};
    framebufferInfo.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    framebufferInfo.renderPass = pass.renderPass;
    framebufferInfo.attachmentCount = 2;
    framebufferInfo.pAttachments = views;
    framebufferInfo.width = target.extent.width;
    framebufferInfo.height = target.extent.height;
    framebufferInfo.layers = 1;
    return check(vkCreateFramebuffer(ctx.device, &framebufferInfo, nullptr, &pass.framebuffer), "vkCreateFramebuffer");
}

// ---- 4. the renderer's own fragment shader, compiled from GLSL at run time ---------------------
// compileGlsl wraps glslang's library; errors come back as "renderer.frag:LINE: message".
Result<VkShaderModule> compileOwnFragmentShader(VulkanContext& ctx) {
    GlslCompileOptions compileOptions;
    compileOptions.defines.push_back({"LIGHT_DIR", "vec3(0.4, 0.5, 0.77)"});
    Result<std::vector<uint32_t>> spirv =
        compileGlsl(ShaderStage::Fragment, kFragmentShader, "renderer.frag", compileOptions);
    if (!spirv) return spirv.error();
    return createShaderModule(ctx, *spirv);
}

// Camera: look at the patches' bounding box from a fixed direction, far enough to see it all.
TessellationParams frameTheBox(const BoundingBox& box, uint32_t size) {
    const glm::dvec3 center = 0.5 * (box.min + box.max);
    const double radius = 0.5 * box.diagonal();
    const double distance = radius / std::sin(glm::radians(20.0)); // fits a 40-degree field of view
    const glm::dvec3 eye = center + glm::normalize(glm::dvec3(1.0, 0.8, 1.3)) * distance;
    glm::dmat4 projection = glm::perspectiveRH_ZO(glm::radians(40.0), 1.0, 0.1 * distance, distance + 2.0 * radius);
    projection[1][1] *= -1.0; // Vulkan's framebuffer y points down
    TessellationParams params;
    params.viewProjection = glm::mat4(projection * glm::lookAtRH(eye, center, glm::dvec3(0, 0, 1)));
    params.viewport = {float(size), float(size)};
    params.adaptivePixels = 4.0f; // adaptive, crack-free levels: edges of about 4 pixels
    return params;
}

// ---- 6. record into our own command buffer and submit -----------------------------------------
// recordTessellatedDraw binds the pipeline and set, pushes the constants and draws; it needs an
// active render pass with viewport and scissor set (dynamic state) — the rest is ours.
struct OwnCommands {
    VkCommandPool pool = VK_NULL_HANDLE;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;
};

Status createOwnCommands(VulkanContext& ctx, OwnCommands& own) {
    VkCommandPoolCreateInfo poolInfo{};
    poolInfo.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
    poolInfo.queueFamilyIndex = ctx.queueFamily;
    if (Status s = check(vkCreateCommandPool(ctx.device, &poolInfo, nullptr, &own.pool), "vkCreateCommandPool"); !s)
        return s;
    VkCommandBufferAllocateInfo allocInfo{};
    allocInfo.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
    allocInfo.commandPool = own.pool;
    allocInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocInfo.commandBufferCount = 1;
    if (Status s = check(vkAllocateCommandBuffers(ctx.device, &allocInfo, &own.cmd), "vkAllocateCommandBuffers"); !s)
        return s;
    VkFenceCreateInfo fenceInfo{};
    fenceInfo.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    return check(vkCreateFence(ctx.device, &fenceInfo, nullptr, &own.fence), "vkCreateFence");
}

// One recordTessellatedDraw: a patch table's set (with its instance buffer) and its parameters.
struct OwnDraw {
    VkDescriptorSet set = VK_NULL_HANDLE;
    const GpuPatchTable* patches = nullptr;
    TessellationParams params;
};

Status drawAndWait(VulkanContext& ctx, const OwnCommands& own, const OwnPass& pass, VkExtent2D extent,
                   const GpuTessellator& tessellator, const std::vector<OwnDraw>& draws) {
    VkCommandBufferBeginInfo beginInfo{};
    beginInfo.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    beginInfo.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    if (Status s = check(vkBeginCommandBuffer(own.cmd, &beginInfo), "vkBeginCommandBuffer"); !s) return s;
    VkClearValue clears[2] = {};
    std::memcpy(clears[0].color.float32, kClear, sizeof(kClear));
    clears[1].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo passBegin{};
    passBegin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    passBegin.renderPass = pass.renderPass;
    passBegin.framebuffer = pass.framebuffer;
    passBegin.renderArea = {{0, 0}, extent};
    passBegin.clearValueCount = 2;
    passBegin.pClearValues = clears;
    vkCmdBeginRenderPass(own.cmd, &passBegin, VK_SUBPASS_CONTENTS_INLINE);
    const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(own.cmd, 0, 1, &viewport);
    vkCmdSetScissor(own.cmd, 0, 1, &scissor);
    // (A renderer would draw its other objects here, in the same pass.)
    for (const OwnDraw& d : draws) recordTessellatedDraw(own.cmd, tessellator, d.set, *d.patches, d.params);
    vkCmdEndRenderPass(own.cmd);
    if (Status s = check(vkEndCommandBuffer(own.cmd), "vkEndCommandBuffer"); !s) return s;
    VkSubmitInfo submit{};
    submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &own.cmd;
    if (Status s = check(vkQueueSubmit(ctx.queue, 1, &submit, own.fence), "vkQueueSubmit"); !s) return s;
    return check(vkWaitForFences(ctx.device, 1, &own.fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
}

// ---- 7. read back and write the PNG -----------------------------------------------------------
// readbackColor records its own layout transition + copy after our (completed) submission.
Status writeImage(VulkanContext& ctx, const OffscreenTarget& target, const std::string& path) {
    Result<std::vector<uint8_t>> pixels = readbackColor(ctx, target);
    if (!pixels) return pixels.error();
    Image image;
    image.width = target.extent.width;
    image.height = target.extent.height;
    image.rgba = std::move(*pixels);
    return writePng(image, path);
}

// ---- 8. a few surface points with the compute evaluator ---------------------------------------
// Same GpuPatchTable as the draw. The blocking convenience call uploads the coordinates,
// dispatches, and reads back doubles in the CPU evaluator's layout; a renderer that keeps the
// results on the GPU records recordEvaluatePatches into its own command buffer instead.
Status evaluateCentres(VulkanContext& ctx, GpuEvaluator& evaluator, const GpuPatchTable& gpuPatches,
                       const PatchTable& patches) {
    std::vector<PatchCoord> coords;
    for (uint32_t k = 0; k < 4; ++k)
        coords.push_back({k * (patches.patchCount() - 1) / 3, 1.0 / 3.0, 1.0 / 3.0}); // patch centres
    std::vector<double> positions(coords.size() * 3), normals(coords.size() * 3);
    EvalOutputs outputs;
    outputs.position = positions.data();
    outputs.normal = normals.data();
    if (Status s = evaluatePatchesGpu(ctx, evaluator, gpuPatches, coords.data(), coords.size(), outputs); !s.ok())
        return s;
    const double diagonal = boundingBox(patches).diagonal();
    double worst = 0.0;
    for (size_t i = 0; i < coords.size(); ++i) {
        const glm::dvec3 p(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
        const glm::dvec3 n(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
        const PatchSample cpu = evaluatePatch(patches, coords[i]); // double-precision reference
        worst = std::max(worst, glm::length(p - cpu.position) / diagonal);
        std::printf("patch %u centre: position (%.5f, %.5f, %.5f) normal (%.4f, %.4f, %.4f)\n", coords[i].patch, p.x,
                    p.y, p.z, n.x, n.y, n.z);
    }
    std::printf("compute evaluator vs CPU: max position difference %.3g of the bounding-box diagonal\n", worst);
    return {};
}

// --min-pixels: re-read the file we wrote and count the pixels that are not background, to prove
// the PNG on disk shows the object. Returns the exit code.
int checkObjectPixels(const Args& args) {
    Result<Image> written = readPng(args.pngPath);
    if (!written) return fail("re-reading the PNG", written.error().message);
    const uint8_t bg[3] = {uint8_t(kClear[0] * 255.0f + 0.5f), uint8_t(kClear[1] * 255.0f + 0.5f),
                           uint8_t(kClear[2] * 255.0f + 0.5f)};
    long object = 0;
    for (size_t i = 0; i < written->rgba.size(); i += 4) {
        const uint8_t* px = &written->rgba[i];
        if (std::abs(px[0] - bg[0]) > 2 || std::abs(px[1] - bg[1]) > 2 || std::abs(px[2] - bg[2]) > 2) ++object;
    }
    std::printf("object pixels: %ld of %u (need >= %ld)\n", object, args.size * args.size, args.minPixels);
    return object < args.minPixels ? 4 : 0;
}

// ---- --second: several instances of two meshes, each with its own model matrix ----------------
// Each mesh's model matrices go into one storage buffer of gpu::GpuTessInstance (object -> world
// and the normal matrix), bound with the mesh's patch table in its descriptor set; one
// recordTessellatedDraw per mesh draws all its instances (gl_InstanceIndex picks the matrix).
glm::mat4 fitUnitSphere(const BoundingBox& box) { // the mesh centred, radius 1
    const glm::dvec3 c = 0.5 * (box.min + box.max);
    return glm::mat4(glm::scale(glm::dmat4(1.0), glm::dvec3(2.0 / box.diagonal())) * glm::translate(glm::dmat4(1.0), -c));
}

glm::mat4 place(glm::vec3 at, glm::vec3 scale, float degreesAboutZ = 0.0f) {
    return glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), at), glm::radians(degreesAboutZ), {0, 0, 1}), scale);
}

int drawScene(VulkanContext& ctx, const Args& args, const PatchTable& first, const GpuPatchTable& firstGpu,
              const GpuTessellator& tessellator, const OwnCommands& own, const OwnPass& pass, VkExtent2D extent) {
    Result<TriangleMesh> mesh = readMesh(args.secondPath);
    if (!mesh) return fail("reading the second mesh", mesh.error().message);
    G1Options g1;
    g1.construction = args.construction;
    Result<PatchTable> second = buildG1Patches(*mesh, g1);
    if (!second) return fail("building the second mesh's patches", second.error().message);
    if (second->type != first.type) return fail("the scene", "both meshes need the same patch type (one pipeline)");
    Result<GpuPatchTable> secondGpu = uploadPatchTable(ctx, *second);
    if (!secondGpu) return fail("uploading the second patch table", secondGpu.error().message);
    const glm::mat4 fitA = fitUnitSphere(boundingBox(first)), fitB = fitUnitSphere(boundingBox(*second));
    // The view spans x in [-2.6, 2.6] at y = 0: the instance at x = 3 is cut by its right edge.
    const std::vector<gpu::GpuTessInstance> instancesA = {
        tessellationInstance(place({-1.4f, 0, 0}, glm::vec3(1.0f)) * fitA),
        tessellationInstance(place({1.2f, 0, 0.2f}, {1.0f, 1.0f, 0.6f}, 45.0f) * fitA),
        tessellationInstance(place({3.0f, 0, 0}, glm::vec3(1.0f)) * fitA)};
    const std::vector<gpu::GpuTessInstance> instancesB = {
        tessellationInstance(place({0, 0.5f, 1.3f}, glm::vec3(0.7f)) * fitB),
        tessellationInstance(place({0, -0.5f, -1.3f}, glm::vec3(0.7f), 90.0f) * fitB)};
    std::vector<GpuBuffer> buffers;
    std::vector<StorageSet> sets;
    auto cleanup = [&] {
        for (StorageSet& set : sets) destroyStorageSet(ctx, set);
        for (GpuBuffer& b : buffers) destroyBuffer(ctx, b);
        destroyGpuPatchTable(ctx, *secondGpu);
    };
    std::vector<OwnDraw> draws;
    const double distance = 2.6 / std::tan(glm::radians(20.0)); // 40-degree field of view
    glm::dmat4 projection = glm::perspectiveRH_ZO(glm::radians(40.0), 1.0, 0.2 * distance, 2.0 * distance);
    projection[1][1] *= -1.0; // Vulkan's framebuffer y points down
    const glm::dvec3 eye(0.0, -distance, 0.35 * distance);
    const glm::mat4 viewProjection(projection * glm::lookAtRH(eye, glm::dvec3(0.0), glm::dvec3(0, 0, 1)));
    using MeshInstances = std::pair<const GpuPatchTable*, const std::vector<gpu::GpuTessInstance>*>;
    for (const auto& [table, instances] : {MeshInstances{&firstGpu, &instancesA}, MeshInstances{&*secondGpu, &instancesB}}) {
        const VkDeviceSize bytes = instances->size() * sizeof(gpu::GpuTessInstance);
        Result<GpuBuffer> buffer = createBuffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal,
                                                "instance buffer");
        Status s = buffer ? uploadBuffer(ctx, *buffer, instances->data(), bytes) : Status(buffer.error());
        Result<StorageSet> set = s ? createTessellationSet(ctx, tessellator, *table, VK_NULL_HANDLE, VK_NULL_HANDLE,
                                                           buffer->buffer)
                                   : Result<StorageSet>(s.error());
        if (buffer) buffers.push_back(std::move(*buffer));
        if (!set) {
            cleanup();
            return fail("creating the scene's descriptor sets", set.error().message);
        }
        OwnDraw d{set->set, table, {}};
        sets.push_back(std::move(*set));
        d.params.viewProjection = viewProjection;
        d.params.viewport = {float(args.size), float(args.size)};
        d.params.adaptivePixels = 4.0f;       // per instance: its own screen size
        d.params.instanceTransforms = true;   // instances[gl_InstanceIndex]
        d.params.instanceCount = uint32_t(instances->size());
        draws.push_back(d);
    }
    Status s = drawAndWait(ctx, own, pass, extent, tessellator, draws);
    vkDeviceWaitIdle(ctx.device);
    cleanup();
    if (!s) return fail("drawing the scene", s.error().message);
    std::printf("scene: %zu + %zu instances of two meshes\n", instancesA.size(), instancesB.size());
    return 0;
}

int run(const Args& args) {
    // ---- 1. mesh -> G1 patches (CPU) ------------------------------------------------------------
    // One patch per mesh triangle, G1 across interior edges: a 21-point quintic triangle (global
    // construction) or a 24-point Gregory triangle (local). A renderer does this once at load
    // time (or loads a patch file written by `quintess g1`).
    Result<TriangleMesh> mesh = readMesh(args.meshPath);
    if (!mesh) return fail("reading mesh", mesh.error().message);
    G1Options g1;
    g1.construction = args.construction;
    Result<PatchTable> patches = buildG1Patches(*mesh, g1);
    if (!patches) return fail("building G1 patches", patches.error().message);
    std::printf("mesh %s: %zu triangles -> %u %s patches\n", args.meshPath.c_str(), mesh->triangles.size(),
                patches->patchCount(), patches->type == PatchType::GregoryTriangle ? "Gregory" : "quintic");

    // ---- Vulkan context ---------------------------------------------------------------------------
    // A real renderer has its own instance and device; quintess only needs a VulkanContext that
    // names them (device, queue, command pool, memory properties). Here the library creates it.
    VulkanContextOptions contextOptions;
    contextOptions.validation = args.validation;
    contextOptions.synchronizationValidation = args.validation;
    Result<std::unique_ptr<VulkanContext>> created = createVulkanContext(contextOptions);
    if (!created) return fail("creating the Vulkan context", created.error().message);
    VulkanContext& ctx = **created;
    std::printf("device: %s, validation %s\n", ctx.info.name.c_str(), ctx.validation ? "on" : "off");

    // ---- 2. patch table -> GPU --------------------------------------------------------------------
    // Control points (vec4, homogeneous) and per-patch control indices in two storage buffers.
    // The same GpuPatchTable feeds both the tessellation pipeline and the compute evaluator.
    Result<GpuPatchTable> gpuPatches = uploadPatchTable(ctx, *patches);
    if (!gpuPatches) return fail("uploading the patch table", gpuPatches.error().message);

    // ---- 3. the renderer's own render pass and framebuffer ----------------------------------------
    Result<OffscreenTarget> target = createOffscreenTarget(ctx, args.size, args.size);
    if (!target) return fail("creating the render target", target.error().message);
    OwnPass pass;
    if (Status s = createOwnPass(ctx, *target, pass); !s) return fail("creating the render pass", s.error().message);

    // ---- 4. the renderer's own fragment shader ----------------------------------------------------
    Result<VkShaderModule> fragment = compileOwnFragmentShader(ctx);
    if (!fragment) return fail("compiling the fragment shader", fragment.error().message);

    // ---- 5. the tessellation pipeline with our fragment stage, in our render pass -----------------
    // quintess supplies the vertex / tessellation control / evaluation stages (one "vertex" per
    // patch; control points fetched from the storage buffers by the vertex index, the draws
    // batched by recordTessellatedDraw).
    TessellationPipelineOptions pipelineOptions;
    pipelineOptions.type = patches->type; // one pipeline per patch type
    pipelineOptions.fragmentShader = *fragment;
    pipelineOptions.renderPass = pass.renderPass;
    pipelineOptions.subpass = 0;
    Result<GpuTessellator> tessellator = createGpuTessellator(ctx, pipelineOptions);
    if (!tessellator) return fail("creating the tessellation pipeline", tessellator.error().message);
    // Descriptor set 0: the patch table's buffers (no capture buffer: we only draw).
    Result<StorageSet> patchSet = createTessellationSet(ctx, *tessellator, *gpuPatches);
    if (!patchSet) return fail("creating the descriptor set", patchSet.error().message);

    // ---- 6. record into our own command buffer and submit -----------------------------------------
    OwnCommands own;
    if (Status s = createOwnCommands(ctx, own); !s) return fail("creating the command buffer", s.error().message);
    const TessellationParams params = frameTheBox(boundingBox(*patches), args.size);
    if (!args.secondPath.empty()) {
        // The scene of two meshes replaces the single draw (--second).
        const int code = drawScene(ctx, args, *patches, *gpuPatches, *tessellator, own, pass, target->extent);
        if (code) return code;
    } else if (Status s = drawAndWait(ctx, own, pass, target->extent, *tessellator,
                                      {OwnDraw{patchSet->set, &*gpuPatches, params}});
               !s)
        return fail("drawing", s.error().message);

    // ---- 7. read back and write the PNG -----------------------------------------------------------
    if (Status s = writeImage(ctx, *target, args.pngPath); !s) return fail("writing the PNG", s.error().message);
    std::printf("wrote %s (%ux%u)\n", args.pngPath.c_str(), args.size, args.size);

    // ---- 8. a few surface points with the compute evaluator ---------------------------------------
    Result<GpuEvaluator> evaluator = createGpuEvaluator(ctx);
    if (!evaluator) return fail("creating the compute evaluator", evaluator.error().message);
    if (Status s = evaluateCentres(ctx, *evaluator, *gpuPatches, *patches); !s)
        return fail("evaluating on the GPU", s.error().message);

    // ---- cleanup (reverse order of creation, once the GPU is idle) --------------------------------
    vkDeviceWaitIdle(ctx.device);
    destroyGpuEvaluator(ctx, *evaluator);
    vkDestroyFence(ctx.device, own.fence, nullptr);
    vkDestroyCommandPool(ctx.device, own.pool, nullptr);
    destroyStorageSet(ctx, *patchSet);
    destroyGpuTessellator(ctx, *tessellator);
    vkDestroyShaderModule(ctx.device, *fragment, nullptr);
    vkDestroyFramebuffer(ctx.device, pass.framebuffer, nullptr);
    vkDestroyRenderPass(ctx.device, pass.renderPass, nullptr);
    destroyOffscreenTarget(ctx, *target);
    destroyGpuPatchTable(ctx, *gpuPatches);

    // With --validation, any message of the layer is a failure (that is what the ctest checks).
    if (args.validation && validationIssueCount(ctx) > 0) {
        std::fprintf(stderr, "quintess-embed-sample: validation messages:\n%s\n", validationReport(ctx).c_str());
        return 3;
    }
    return args.minPixels >= 0 ? checkObjectPixels(args) : 0;
}

// --animate: the animated walkthrough, then the same check of the PNG.
int runAnimatedAndCheck(const Args& args) {
    AnimateArgs animate{args.meshPath, args.pngPath, args.size, args.frames, args.validation, kClear};
    if (const int code = runAnimated(animate)) return code;
    return args.minPixels >= 0 ? checkObjectPixels(args) : 0;
}

} // namespace
} // namespace quintess::embed

int main(int argc, char** argv) {
    quintess::embed::Args args;
    if (const int code = quintess::embed::parseArgs(argc, argv, args)) return code;
    if (args.animate) return quintess::embed::runAnimatedAndCheck(args);
    return quintess::embed::run(args);
}
