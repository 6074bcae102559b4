// See camera.h.
#include "camera.h"

#include <algorithm>
#include <cmath>

namespace quintess::viewer {
namespace {

RenderOptions frameOptions(const OrbitCamera& c, VkExtent2D extent) {
    RenderOptions o;
    o.width = std::max(extent.width, 1u);
    o.height = std::max(extent.height, 1u);
    o.yawDegrees = c.yawDegrees;
    o.pitchDegrees = c.pitchDegrees;
    o.distance = c.distance;
    o.fovDegrees = c.fovDegrees;
    return o;
}

} // namespace

RenderCamera cameraFor(const OrbitCamera& c, const BoundingBox& box, VkExtent2D extent) {
    RenderOptions o = frameOptions(c, extent);
    RenderCamera cam = frameCamera(box, o);
    if (c.zoom != 1.0) {
        // frameCamera's near/far planes follow the distance, so re-frame at the zoomed one.
        o.distance = glm::length(cam.eye - cam.target) * c.zoom;
        cam = frameCamera(box, o);
    }
    cam.eye += c.pan;
    cam.target += c.pan;
    return cam;
}

void orbit(OrbitCamera& c, double dx, double dy) {
    c.yawDegrees = std::fmod(c.yawDegrees - 0.3 * dx, 360.0);
    c.pitchDegrees = std::clamp(c.pitchDegrees + 0.3 * dy, -89.0, 89.0);
}

void pan(OrbitCamera& c, const BoundingBox& box, VkExtent2D extent, double dx, double dy) {
    if (extent.height == 0) return;
    const RenderCamera cam = cameraFor(c, box, extent);
    const glm::dvec3 forward = glm::normalize(cam.target - cam.eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, cam.up));
    const glm::dvec3 up = glm::cross(right, forward);
    // World units per pixel at the target's depth.
    const double perPixel = 2.0 * glm::length(cam.target - cam.eye) *
                            std::tan(0.5 * glm::radians(cam.fovYDegrees)) / double(extent.height);
    c.pan += (-dx * right + dy * up) * perPixel;
}

void zoom(OrbitCamera& c, double steps) { c.zoom = std::clamp(c.zoom * std::pow(0.9, steps), 1e-3, 1e3); }

} // namespace quintess::viewer
