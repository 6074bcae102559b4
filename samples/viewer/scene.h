// What the viewer shows: a patch table loaded from a file (load_patches.h: mesh
// -> G1 patches, BB JSON, patch file), its bounding box and the PatchRenderer (render.h) built
// for the swapchain's formats; with --animate, the mesh's animation (animation.h).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <vulkan/vulkan.h>

#include "quintess/patch_table.h"
#include "quintess/render.h"
#include "quintess/status.h"
#include "animation.h"

namespace quintess::viewer {

struct Scene {
    std::string path;
    PatchTable table;
    BoundingBox box;
    PatchRendererPtr renderer;
    /// --animate: rebuilds the renderer's control points every frame (null: a still scene).
    std::unique_ptr<Animation> animation;
    double loadSeconds = 0.0, rendererSeconds = 0.0;
};

/// What --animate asks for.
struct AnimateRequest {
    Motion motion = Motion::Twist;
    PoseDevice device = PoseDevice::Vulkan;
};

/// Loads `path` (mesh patches: `meshPatches`, "g1" by default) and builds the renderer with the
/// surface, wireframe and control-net pipelines for `colorFormat` + `depthFormat`. With
/// `animate`, `path` must be a mesh: its local construction is planned (the patches are Gregory
/// triangles whatever `meshPatches` says) and the renderer has no control-net overlay, which
/// would show the rest pose. `texture`: the texture mode's image (PatchRendererDesc::texture);
/// `displacement`: --displace (PatchRendererDesc::displacement). On error `scene` is left as it was.
Status loadScene(VulkanContext& ctx, const std::string& path, const std::string& meshPatches,
                           VkFormat colorFormat, VkFormat depthFormat, Scene& scene,
                           const std::optional<AnimateRequest>& animate = std::nullopt,
                           const Image* texture = nullptr, const Displacement* displacement = nullptr);

/// "G1 quintic triangle", "BB surface", "BB curve".
const char* patchTypeName(PatchType type);

} // namespace quintess::viewer
