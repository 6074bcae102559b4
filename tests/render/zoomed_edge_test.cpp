// The classic tessellation crack, looked for where it shows: the camera a hair above one patch
// edge, which runs across the whole frame, so that a gap of a few float ulps between the two
// sides' edge vertices is pixels wide. With back faces culled, a crack shows the background.
#include "render_test_util.h"

#include "quintess/mesh_generators.h"

#include <cmath>

namespace quintess::test {
namespace {

class ZoomedEdge : public test::VulkanTest {};

struct ZoomCase {
    float level, adaptivePixels;
};

// Small render options with back faces culled and the eye on the line from `centre` through
// the surface point `onEdge`, 2e-3 of its distance r above the surface (frameCamera's near plane
// is 1e-3 of the distance), with a 0.2 degree field of view: a pixel is ~4e-8 r, the size of a
// float ulp of the coordinates.
RenderOptions closeUpOnEdge(const glm::dvec3& centre, const glm::dvec3& onEdge, float level) {
    const glm::dvec3 dir = glm::normalize(onEdge - centre);
    RenderOptions o = test::smallOptions();
    o.cullBackFaces = true;
    o.level = level;
    o.yawDegrees = glm::degrees(std::atan2(dir.x, dir.z));
    o.pitchDegrees = glm::degrees(std::asin(dir.y));
    o.distance = glm::length(onEdge - centre) * (1.0 + 2e-3);
    o.fovDegrees = 0.2;
    return o;
}

TEST_F(ZoomedEdge, SharedEdgeShowsNoBackgroundWhenTheCameraIsClose) {
    const PatchTable table = test::g1Table(test::loadMesh("cgal_sphere966.obj"));
    ASSERT_GT(table.patchCount(), 1000u);
    const BoundingBox box = boundingBox(table);
    const glm::dvec3 centre = 0.5 * (box.min + box.max);
    // A point in the middle of an edge of patch 0 (v = 0), on the surface.
    const glm::dvec3 onEdge = evaluatePatch(table, {0, 0.5, 0.0}, 0).position;
    // Uniform levels only: this close, adaptive levels are the maximum on every patch (a level 63
    // draw of all 1,848 patches, minutes on lavapipe); the capture test covers adaptive levels.
    const ZoomCase cases[] = {{2.0f, 0.0f}, {5.0f, 0.0f}, {16.0f, 0.0f}};
    for (const ZoomCase& c : cases) {
        RenderOptions o = closeUpOnEdge(centre, onEdge, c.level);
        o.adaptivePixels = c.adaptivePixels;
        const std::vector<uint8_t> covered = test::coverageMask(*ctx, table, o);
        ASSERT_FALSE(covered.empty());
        const size_t background = covered.size() - test::countCovered(covered);
        std::printf("[ figures  ] zoomed edge, level %g adaptive %g px: %zu background pixels of %zu\n", c.level,
                    c.adaptivePixels, background, covered.size());
        EXPECT_EQ(background, 0u) << "level " << c.level << " adaptive " << c.adaptivePixels;
    }
}

// Levels past 64 (split patches, quintess_levels.glsl): the patch edge and the sub-patches' own
// shared edges, zoomed in the same way on the icosahedron, at uniform 66 (K = 2) and 129 (K = 3).
// (Adaptive levels this close are the highest everywhere: K = 16, minutes on lavapipe; the
// capture tests cover adaptive split levels.)
TEST_F(ZoomedEdge, SplitPatchEdgesShowNoBackground) {
    Result<PatchTable> table = buildG1Patches(makeIcosahedron(), G1Options{});
    ASSERT_TRUE(table.ok()) << table.error().message;
    const BoundingBox box = boundingBox(*table);
    const glm::dvec3 centre = 0.5 * (box.min + box.max);
    // Patch 0's edge v = 0 and, at u = v = 0.25, the sub-patch edge u + v = 1/2 inside it (K = 2).
    const std::pair<PatchCoord, float> cases[] = {{{0, 0.5, 0.0}, 66.0f}, {{0, 0.5, 0.0}, 129.0f}, {{0, 0.25, 0.25}, 66.0f}};
    for (const auto& [at, level] : cases) {
        const RenderOptions o = closeUpOnEdge(centre, evaluatePatch(*table, at, 0).position, level);
        const std::vector<uint8_t> covered = test::coverageMask(*ctx, *table, o);
        ASSERT_FALSE(covered.empty());
        const size_t background = covered.size() - test::countCovered(covered);
        std::printf("[ figures  ] zoomed split edge at (%g, %g), level %g: %zu background pixels of %zu\n", at.u, at.v,
                    level, background, covered.size());
        EXPECT_EQ(background, 0u) << "at " << at.u << ", " << at.v << " level " << level;
    }
}

// The same on the displaced octahedron (a smooth height, S 0.1): at a non-seam edge and at the
// UV seam (the equator), both displaced from the edge's owner patch (quintess_displace.glsl).
TEST_F(ZoomedEdge, DisplacedEdgeShowsNoBackground) {
    Result<TriangleMesh> mesh = readMesh(std::string(QUINTESS_TEST_DATA_DIR) + "/attributes/octahedron_uv.obj");
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    const PatchTable table = test::g1Table(*mesh);
    Image height;
    height.width = height.height = 16;
    for (uint32_t y = 0; y < 16; ++y)
        for (uint32_t x = 0; x < 16; ++x) {
            const uint8_t g = uint8_t(127.5 + 120 * std::sin(0.9 * x) * std::cos(0.7 * y + 0.3 * x));
            height.rgba.insert(height.rgba.end(), {g, g, g, 255});
        }
    const Displacement d{&height, 0.1, 0.5};
    Result<uint32_t> uv = displacementAttribute(table, d);
    ASSERT_TRUE(uv.ok()) << uv.error().message;
    const BoundingBox box = boundingBox(table);
    const glm::dvec3 centre = 0.5 * (box.min + box.max);
    // Patch 0's edge 1 (u + v = 1) is shared with an upper face (no seam); its edge 0 (v = 0) is
    // on the equator, the seam.
    const std::pair<PatchCoord, const char*> points[] = {{{0, 0.5, 0.5}, "non-seam"}, {{0, 0.5, 0.0}, "seam"}};
    for (const auto& [at, what] : points) {
        const PatchSample s = evaluatePatch(table, at, 1);
        const glm::dvec3 onEdge = displacePoint(table, *uv, at, s, d).position;
        for (float level : {5.0f, 16.0f}) {
            RenderOptions o = closeUpOnEdge(centre, onEdge, level);
            o.displacement = &d;
            const std::vector<uint8_t> covered = test::coverageMask(*ctx, table, o);
            ASSERT_FALSE(covered.empty());
            const size_t background = covered.size() - test::countCovered(covered);
            std::printf("[ figures  ] zoomed displaced %s edge, level %g: %zu background pixels of %zu\n", what, level,
                        background, covered.size());
            EXPECT_EQ(background, 0u) << what << " level " << level;
        }
    }
}

} // namespace
} // namespace quintess::test
