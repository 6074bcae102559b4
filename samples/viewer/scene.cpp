// See scene.h.
#include "scene.h"

#include <chrono>
#include <utility>

#include "load_patches.h"

namespace viewer {

quintess::Status loadScene(quintess::VulkanContext& ctx, const std::string& path, const std::string& meshPatches,
                           VkFormat colorFormat, VkFormat depthFormat, Scene& scene) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    quintess::Result<quintess::PatchTable> table = quintess::tools::loadPatches(path, meshPatches);
    if (!table) return table.error();
    if (table->patchCount() == 0) return quintess::Error{"'" + path + "' holds no patches"};
    const auto t1 = Clock::now();
    quintess::PatchRendererDesc desc;
    desc.colorFormat = colorFormat;
    desc.depthFormat = depthFormat;
    desc.wireframe = true;
    desc.controlNet = true;
    quintess::Result<quintess::PatchRendererPtr> renderer = quintess::createPatchRenderer(ctx, *table, desc);
    if (!renderer) return quintess::Error{"'" + path + "': " + renderer.error().message};
    scene.path = path;
    scene.box = quintess::boundingBox(*table);
    scene.table = std::move(*table);
    scene.renderer = std::move(*renderer); // the old renderer goes here (device idle: caller)
    scene.loadSeconds = std::chrono::duration<double>(t1 - t0).count();
    scene.rendererSeconds = std::chrono::duration<double>(Clock::now() - t1).count();
    return {};
}

const char* patchTypeName(quintess::PatchType type) {
    switch (type) {
    case quintess::PatchType::QuinticTriangle: return "quintic triangle";
    case quintess::PatchType::BBSurface: return "BB surface";
    case quintess::PatchType::BBCurve: return "BB curve";
    }
    return "unknown";
}

} // namespace viewer
