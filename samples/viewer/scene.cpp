// See scene.h.
#include "scene.h"

#include <chrono>
#include <utility>

#include "quintess/load_patches.h"

namespace quintess::viewer {

namespace {

/// The animation of the mesh at `path` and the patches of its rest pose.
Result<std::unique_ptr<Animation>> loadAnimation(VulkanContext& ctx, const std::string& path,
                                                 const AnimateRequest& animate) {
    const std::string ext = fileExtension(path);
    if (ext == ".json" || ext == ".qtp")
        return Error{"--animate: '" + path + "' is not a mesh (the animation moves a mesh's vertices)"};
    Result<TriangleMesh> mesh = loadMesh(path);
    if (!mesh) return mesh.error();
    Result<std::unique_ptr<Animation>> animation = createAnimation(ctx, std::move(*mesh), animate.motion, animate.device);
    if (!animation) return Error{"'" + path + "': --animate: " + animation.error().message};
    return animation;
}

} // namespace

Status loadScene(VulkanContext& ctx, const std::string& path, const std::string& meshPatches,
                           VkFormat colorFormat, VkFormat depthFormat, Scene& scene,
                           const std::optional<AnimateRequest>& animate, const Image* texture,
                           const Displacement* displacement) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    std::unique_ptr<Animation> animation;
    Result<PatchTable> table = PatchTable{};
    if (animate) {
        Result<std::unique_ptr<Animation>> a = loadAnimation(ctx, path, *animate);
        if (!a) return a.error();
        animation = std::move(*a);
        table = animation->plan->restTable();
    } else {
        table = loadPatches(path, meshPatches);
    }
    if (!table) return table.error();
    if (table->patchCount() == 0) return Error{"'" + path + "' holds no patches"};
    const auto t1 = Clock::now();
    PatchRendererDesc desc;
    desc.colorFormat = colorFormat;
    desc.depthFormat = depthFormat;
    desc.wireframe = true;
    desc.controlNet = !animation;
    desc.texture = texture;
    if (texture)
        if (Status s = checkShadingAttributes(*table, RenderShading::Texture, true); !s) return Error{"'" + path + "': " + s.error().message};
    desc.displacement = displacement;
    if (displacement)
        if (Result<uint32_t> uv = displacementAttribute(*table, *displacement); !uv) return Error{"'" + path + "': " + uv.error().message};
    Result<PatchRendererPtr> renderer = createPatchRenderer(ctx, *table, desc);
    if (!renderer) return Error{"'" + path + "': " + renderer.error().message};
    scene.path = path;
    scene.box = boundingBox(*table);
    if (displacement) { // framing: no point moves farther than the bound
        scene.box.min -= glm::dvec3(displacementBound(*displacement));
        scene.box.max += glm::dvec3(displacementBound(*displacement));
    }
    scene.table = std::move(*table);
    scene.renderer = std::move(*renderer); // the old renderer goes here (device idle: caller)
    scene.animation = std::move(animation);
    scene.loadSeconds = std::chrono::duration<double>(t1 - t0).count();
    scene.rendererSeconds = std::chrono::duration<double>(Clock::now() - t1).count();
    return {};
}

const char* patchTypeName(PatchType type) {
    switch (type) {
    case PatchType::QuinticTriangle: return "quintic triangle";
    case PatchType::BBSurface: return "BB surface";
    case PatchType::BBCurve: return "BB curve";
    case PatchType::GregoryTriangle: return "Gregory triangle";
    }
    return "unknown";
}

} // namespace quintess::viewer
