// See scene.h.
#include "scene.h"

#include <chrono>
#include <utility>

#include "quintess/load_patches.h"

namespace quintess::viewer {

Status loadScene(VulkanContext& ctx, const std::string& path, const std::string& meshPatches,
                           VkFormat colorFormat, VkFormat depthFormat, Scene& scene) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    Result<PatchTable> table = loadPatches(path, meshPatches);
    if (!table) return table.error();
    if (table->patchCount() == 0) return Error{"'" + path + "' holds no patches"};
    const auto t1 = Clock::now();
    PatchRendererDesc desc;
    desc.colorFormat = colorFormat;
    desc.depthFormat = depthFormat;
    desc.wireframe = true;
    desc.controlNet = true;
    Result<PatchRendererPtr> renderer = createPatchRenderer(ctx, *table, desc);
    if (!renderer) return Error{"'" + path + "': " + renderer.error().message};
    scene.path = path;
    scene.box = boundingBox(*table);
    scene.table = std::move(*table);
    scene.renderer = std::move(*renderer); // the old renderer goes here (device idle: caller)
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
