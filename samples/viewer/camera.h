// The orbit camera: yaw / pitch / distance / fov about the bounding-box centre exactly as
// `quintess render` frames its view (frameCamera, render.h), plus what only the
// viewer does: a zoom factor on the distance and a pan offset of eye and target in the view
// plane. With zoom 1 and no pan the camera is frameCamera's, so a screenshot of the initial
// view matches the headless render of the same options.
#pragma once

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "quintess/patch_table.h"
#include "quintess/render.h"

namespace quintess::viewer {

struct OrbitCamera {
    double yawDegrees = 30.0, pitchDegrees = 20.0;
    double distance = 0.0; ///< <= 0: auto-framed (frameCamera)
    double fovDegrees = 35.0;
    double zoom = 1.0;     ///< multiplies the (auto or given) distance
    glm::dvec3 pan{0.0};   ///< world-space offset of eye and target
};

/// The render camera for a viewport of `extent` pixels.
RenderCamera cameraFor(const OrbitCamera& camera, const BoundingBox& box, VkExtent2D extent);

/// Mouse drag of (dx, dy) pixels: 0.3 degrees per pixel; pitch stays within +-89 degrees.
void orbit(OrbitCamera& camera, double dx, double dy);
/// Drag of (dx, dy) pixels: moves the view so the point under the cursor (at the target's depth)
/// follows it.
void pan(OrbitCamera& camera, const BoundingBox& box, VkExtent2D extent, double dx, double dy);
/// Wheel steps: each step towards the object brings the eye 10% closer.
void zoom(OrbitCamera& camera, double steps);

} // namespace quintess::viewer
