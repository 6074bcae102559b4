// Shading-mode names, auto-framing and the Vulkan projection (render.h).
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "render_internal.h"

namespace quintess {
namespace {
// Index QUINTESS_SHADE_FLAT_COLOR (8) is the overlays' internal mode, not a RenderShading.
constexpr const char* kShadingNames[] = {"lit",       "normals",  "zebra",    "isophotes", "mean-curvature",
                                         "gaussian-curvature", "g1-error", "patch-id", nullptr, "uv",
                                         "color",     "texture"};
} // namespace

const char* renderShadingName(RenderShading shading) {
    const uint32_t i = uint32_t(shading);
    return i < std::size(kShadingNames) && kShadingNames[i] ? kShadingNames[i] : "unknown";
}

Result<RenderShading> parseRenderShading(std::string_view name) {
    std::string expected;
    for (uint32_t i = 0; i < std::size(kShadingNames); ++i) {
        if (!kShadingNames[i]) continue;
        if (name == kShadingNames[i]) return RenderShading(i);
        expected += std::string(i == 0 ? "" : i + 1 == std::size(kShadingNames) ? " or " : ", ") + kShadingNames[i];
    }
    return Error{"unknown shading mode '" + std::string(name) + "' (expected " + expected + ")"};
}

glm::dmat4 viewProjection(const RenderCamera& c, double aspect) {
    const glm::dmat4 view = glm::lookAtRH(c.eye, c.target, c.up);
    glm::dmat4 proj = glm::perspectiveRH_ZO(glm::radians(c.fovYDegrees), aspect, c.nearPlane, c.farPlane);
    proj[1][1] *= -1.0; // Vulkan: y points down in framebuffer space
    return proj * view;
}

RenderCamera frameCamera(const BoundingBox& box, const RenderOptions& o) {
    RenderCamera c;
    c.target = 0.5 * (box.min + box.max);
    const double radius = std::max(0.5 * box.diagonal(), 1e-12);
    c.fovYDegrees = o.fovDegrees;
    const double aspect = o.height ? double(o.width) / double(o.height) : 1.0;
    const double fovY = glm::radians(o.fovDegrees);
    const double fovX = 2.0 * std::atan(std::tan(0.5 * fovY) * aspect);
    const double fit = std::min(fovY, fovX);
    const double distance = o.distance > 0.0 ? o.distance : 1.05 * radius / std::sin(0.5 * fit);
    const double yaw = glm::radians(o.yawDegrees), pitch = glm::radians(o.pitchDegrees);
    const glm::dvec3 dir(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    c.eye = c.target + distance * dir;
    // Looking straight down or up: +y is parallel to the view direction; use the yaw's forward.
    c.up = std::abs(std::cos(pitch)) > 1e-6 ? glm::dvec3(0.0, 1.0, 0.0)
                                            : glm::dvec3(-std::sin(yaw), 0.0, -std::cos(yaw)) *
                                                  (std::sin(pitch) > 0.0 ? 1.0 : -1.0);
    // Depth range: just around the bounding sphere (D32 precision for the overlays' offset).
    c.nearPlane = std::max(distance - 1.1 * radius, 1e-3 * distance);
    c.farPlane = distance + 1.1 * radius;
    return c;
}

} // namespace quintess
