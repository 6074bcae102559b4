// The classic tessellation crack, looked for where it shows: the camera a hair above one patch
// edge, which runs across the whole frame, so that a gap of a few float ulps between the two
// sides' edge vertices is pixels wide. With back faces culled, a crack shows the background.
#include "render_test_util.h"

#include <cmath>

namespace quintess::test {
namespace {

class ZoomedEdge : public test::VulkanTest {};

struct ZoomCase {
    float level, adaptivePixels;
};

TEST_F(ZoomedEdge, SharedEdgeShowsNoBackgroundWhenTheCameraIsClose) {
    const PatchTable table = test::g1Table(test::loadMesh("cgal_sphere966.obj"));
    ASSERT_GT(table.patchCount(), 1000u);
    const BoundingBox box = boundingBox(table);
    const glm::dvec3 centre = 0.5 * (box.min + box.max);
    // A point in the middle of an edge of patch 0 (v = 0), on the surface.
    const glm::dvec3 onEdge = evaluatePatch(table, {0, 0.5, 0.0}, 0).position;
    const glm::dvec3 dir = glm::normalize(onEdge - centre);
    const double r = glm::length(onEdge - centre);
    // Uniform levels only: this close, adaptive levels are the maximum on every patch (a level 63
    // draw of all 1,848 patches, minutes on lavapipe); the capture test covers adaptive levels.
    const ZoomCase cases[] = {{2.0f, 0.0f}, {5.0f, 0.0f}, {16.0f, 0.0f}};
    for (const ZoomCase& c : cases) {
        RenderOptions o = test::smallOptions();
        o.cullBackFaces = true;
        o.level = c.level;
        o.adaptivePixels = c.adaptivePixels;
        // The eye on the line from the centre through the edge point, 2e-3 r above the surface
        // (frameCamera's near plane is 1e-3 of the distance), with a 0.2 degree field of view:
        // a pixel is ~4e-8 r, the size of a float ulp of the coordinates.
        o.yawDegrees = glm::degrees(std::atan2(dir.x, dir.z));
        o.pitchDegrees = glm::degrees(std::asin(dir.y));
        o.distance = r * (1.0 + 2e-3);
        o.fovDegrees = 0.2;
        const std::vector<uint8_t> covered = test::coverageMask(*ctx, table, o);
        ASSERT_FALSE(covered.empty());
        const size_t background = covered.size() - test::countCovered(covered);
        std::printf("[ figures  ] zoomed edge, level %g adaptive %g px: %zu background pixels of %zu\n", c.level,
                    c.adaptivePixels, background, covered.size());
        EXPECT_EQ(background, 0u) << "level " << c.level << " adaptive " << c.adaptivePixels;
    }
}

} // namespace
} // namespace quintess::test
