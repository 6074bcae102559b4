// The viewer's orbit camera (samples/viewer/camera.cpp): the initial view is exactly
// `quintess render`'s frameCamera; zoom, pan and orbit do what the mouse suggests.
#include <cmath>

#include <gtest/gtest.h>

#include "camera.h"

namespace quintess::test {

namespace {

quintess::BoundingBox unitBox() {
    quintess::BoundingBox box;
    box.min = glm::dvec3(-1.0, -0.5, -2.0);
    box.max = glm::dvec3(3.0, 1.5, 0.0);
    return box;
}

TEST(ViewerCamera, InitialViewIsFrameCamera) {
    quintess::viewer::OrbitCamera c;
    c.yawDegrees = 40.0;
    c.pitchDegrees = 25.0;
    c.fovDegrees = 50.0;
    quintess::RenderOptions o;
    o.width = 320;
    o.height = 240;
    o.yawDegrees = 40.0;
    o.pitchDegrees = 25.0;
    o.fovDegrees = 50.0;
    const quintess::RenderCamera a = quintess::viewer::cameraFor(c, unitBox(), {320, 240});
    const quintess::RenderCamera b = quintess::frameCamera(unitBox(), o);
    EXPECT_EQ(a.eye, b.eye);
    EXPECT_EQ(a.target, b.target);
    EXPECT_EQ(a.up, b.up);
    EXPECT_EQ(a.nearPlane, b.nearPlane);
    EXPECT_EQ(a.farPlane, b.farPlane);
    EXPECT_EQ(a.fovYDegrees, 50.0);
}

TEST(ViewerCamera, ZoomScalesTheEyeDistanceAndKeepsTheDepthRangeAroundTheObject) {
    quintess::viewer::OrbitCamera c;
    const quintess::RenderCamera before = quintess::viewer::cameraFor(c, unitBox(), {400, 300});
    quintess::viewer::zoom(c, 2.0); // two wheel steps towards the object: 0.9^2
    const quintess::RenderCamera after = quintess::viewer::cameraFor(c, unitBox(), {400, 300});
    EXPECT_NEAR(glm::length(after.eye - after.target), 0.81 * glm::length(before.eye - before.target), 1e-12);
    EXPECT_EQ(after.target, before.target);
    const double radius = 0.5 * unitBox().diagonal();
    const double d = glm::length(after.eye - after.target);
    EXPECT_LT(after.nearPlane, d - radius);
    EXPECT_GT(after.farPlane, d + radius);
}

TEST(ViewerCamera, PanMovesEyeAndTargetInTheViewPlaneByPixelsAtTargetDepth) {
    quintess::viewer::OrbitCamera c;
    const VkExtent2D extent{400, 300};
    const quintess::RenderCamera before = quintess::viewer::cameraFor(c, unitBox(), extent);
    quintess::viewer::pan(c, unitBox(), extent, 30.0, 0.0); // drag 30 px to the right
    const quintess::RenderCamera after = quintess::viewer::cameraFor(c, unitBox(), extent);
    const glm::dvec3 shift = after.target - before.target;
    EXPECT_NEAR(glm::length((after.eye - before.eye) - shift), 0.0, 1e-12);
    const glm::dvec3 forward = glm::normalize(before.target - before.eye);
    EXPECT_NEAR(glm::dot(shift, forward), 0.0, 1e-12); // in the view plane
    const glm::dvec3 right = glm::normalize(glm::cross(forward, before.up));
    const double perPixel = 2.0 * glm::length(before.target - before.eye) *
                            std::tan(0.5 * glm::radians(before.fovYDegrees)) / 300.0;
    EXPECT_NEAR(glm::dot(shift, right), -30.0 * perPixel, 1e-12); // the scene follows the cursor
}

TEST(ViewerCamera, OrbitTurnsThreeTenthsOfADegreePerPixelAndClampsPitch) {
    quintess::viewer::OrbitCamera c;
    quintess::viewer::orbit(c, 100.0, 50.0);
    EXPECT_DOUBLE_EQ(c.yawDegrees, 0.0);   // 30 - 0.3 * 100
    EXPECT_DOUBLE_EQ(c.pitchDegrees, 35.0); // 20 + 0.3 * 50
    quintess::viewer::orbit(c, 0.0, 1000.0);
    EXPECT_DOUBLE_EQ(c.pitchDegrees, 89.0);
    quintess::viewer::orbit(c, 0.0, -5000.0);
    EXPECT_DOUBLE_EQ(c.pitchDegrees, -89.0);
}

} // namespace

} // namespace quintess::test
