// What the viewer shows: a patch table loaded from a file (load_patches.h: mesh
// -> G1 patches, BB JSON, patch file), its bounding box and the PatchRenderer (render.h) built
// for the swapchain's formats.
#pragma once

#include <string>

#include <vulkan/vulkan.h>

#include "quintess/patch_table.h"
#include "quintess/render.h"
#include "quintess/status.h"

namespace quintess::viewer {

struct Scene {
    std::string path;
    PatchTable table;
    BoundingBox box;
    PatchRendererPtr renderer;
    double loadSeconds = 0.0, rendererSeconds = 0.0;
};

/// Loads `path` (mesh patches: `meshPatches`, "g1" by default) and builds the renderer with the
/// surface, wireframe and control-net pipelines for `colorFormat` + `depthFormat`. On error
/// `scene` is left as it was.
Status loadScene(VulkanContext& ctx, const std::string& path, const std::string& meshPatches,
                           VkFormat colorFormat, VkFormat depthFormat, Scene& scene);

/// "G1 quintic triangle", "BB surface", "BB curve".
const char* patchTypeName(PatchType type);

} // namespace quintess::viewer
