// Renderer behaviour: determinism, no cracks, back-face culling, options, the CPU data behind
// the analysis modes.
#include "render_test_util.h"

#include <algorithm>
#include <cstdio>

#include "quintess/mesh_generators.h"
#include "quintess_shared.h"
#include "render/render_internal.h"
#include "render_shared.glsl"

namespace quintess::test {
namespace {

class Render : public test::VulkanTest {};

TEST_F(Render, IdenticalInputGivesIdenticalImage) {
    const PatchTable table = test::g1Table(test::loadMesh("loop_toroidal_tet.obj"));
    RenderOptions o = test::smallOptions();
    o.shading = RenderShading::Zebra;
    o.msaa = 4;
    Result<Image> a = renderPatchesToImage(*ctx, table, o);
    Result<Image> b = renderPatchesToImage(*ctx, table, o);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a->rgba, b->rgba);
}

// For a closed convex surface, culling back faces must not change the picture: the kept side
// is the visible one (cross(du, dv) outwards is front-facing).
TEST_F(Render, CullingBackFacesKeepsTheVisibleSide) {
    const PatchTable table = test::g1Table(makeIcosphere(1));
    RenderOptions o = test::smallOptions();
    Result<Image> a = renderPatchesToImage(*ctx, table, o);
    o.cullBackFaces = true;
    Result<Image> b = renderPatchesToImage(*ctx, table, o);
    ASSERT_TRUE(a.ok() && b.ok());
    const ImageDiffResult d = diffImages(*a, *b, {2, 0});
    EXPECT_TRUE(d.same) << d.badPixels << " pixels differ";
}

struct CrackCase {
    float level, adaptivePixels;
};

// No cracks: with back faces culled, a crack in a closed genus-0 surface shows the background
// inside the silhouette. Uniform levels (odd, even, fractional) and adaptive ones.
TEST_F(Render, ClosedSurfacesShowNoBackgroundInsideTheSilhouette) {
    const TriangleMesh sphere = makeIcosphere(2);
    const std::vector<std::pair<std::string, PatchTable>> tables = {
        {"g1 icosphere", test::g1Table(sphere)},
        {"pn icosphere", test::pnTable(sphere)},
        {"g1 sphere966", test::g1Table(test::loadMesh("cgal_sphere966.obj"))}};
    const CrackCase cases[] = {{1.0f, 0.0f}, {2.0f, 0.0f}, {3.5f, 0.0f}, {7.0f, 0.0f}, {0.0f, 3.0f}, {0.0f, 11.0f}, {0.0f, 40.0f}};
    for (const auto& [name, table] : tables)
        for (const CrackCase& c : cases) {
            RenderOptions o = test::smallOptions();
            o.cullBackFaces = true;
            o.level = c.level;
            o.adaptivePixels = c.adaptivePixels;
            o.yawDegrees = 17.0;
            o.pitchDegrees = 29.0;
            const std::vector<uint8_t> covered = test::coverageMask(*ctx, table, o);
            ASSERT_FALSE(covered.empty());
            const size_t inside = test::countCovered(covered);
            EXPECT_GT(inside, covered.size() / 10) << name;
            EXPECT_EQ(test::enclosedBackgroundPixels(covered, o.width, o.height), 0u)
                << name << " level " << c.level << " adaptive " << c.adaptivePixels << " (" << inside << " covered)";
        }
}

// The crack detector itself: patches shrunk towards their centres leave visible gaps.
TEST_F(Render, CrackDetectorFindsGapsBetweenShrunkPatches) {
    const PatchTable table = test::g1Table(makeIcosphere(1));
    PatchTable shrunk = table;
    shrunk.controlPoints.clear();
    shrunk.controlIndices.clear();
    shrunk.edges.clear();
    for (uint32_t p = 0; p < table.patchCount(); ++p) {
        glm::dvec4 centre(0.0);
        for (uint32_t i = 0; i < 21; ++i) centre += table.point(p, i) / 21.0;
        for (uint32_t i = 0; i < 21; ++i) {
            shrunk.controlIndices.push_back(uint32_t(shrunk.controlPoints.size()));
            shrunk.controlPoints.push_back(centre + 0.97 * (table.point(p, i) - centre));
        }
    }
    RenderOptions o = test::smallOptions();
    o.cullBackFaces = true;
    o.level = 8.0f;
    const std::vector<uint8_t> covered = test::coverageMask(*ctx, shrunk, o);
    ASSERT_FALSE(covered.empty());
    EXPECT_GT(test::enclosedBackgroundPixels(covered, o.width, o.height), 100u);
}

TEST_F(Render, AdaptiveLevelsFollowThePixelSize) {
    // Wireframe density: more line pixels with finer adaptive tessellation.
    const PatchTable table = test::g1Table(makeIcosphere(1));
    auto linePixels = [&](float pixels) {
        RenderOptions o = test::smallOptions();
        o.adaptivePixels = pixels;
        o.wireframe = true;
        Result<Image> im = renderPatchesToImage(*ctx, table, o);
        EXPECT_TRUE(im.ok());
        size_t n = 0;
        for (size_t i = 0; im.ok() && i < im->rgba.size(); i += 4)
            n += im->rgba[i] < 40 && im->rgba[i + 1] < 40 && im->rgba[i + 2] > 50 && im->rgba[i + 2] < 110;
        return n;
    };
    const size_t coarse = linePixels(40.0f), fine = linePixels(5.0f);
    EXPECT_GT(fine, coarse * 2) << "coarse " << coarse << " fine " << fine;
}

// Each mode by its values: the normals mode's colours decode to unit vectors, and every pair of
// modes differs on a good part of the surface (at least a sixth of the covered pixels; the least
// different pair measured 0.48).
TEST_F(Render, ShadingModesDiffer) {
    const PatchTable table = test::g1Table(test::loadMesh("loop_toroidal_tet.obj"));
    std::vector<Image> images;
    for (uint32_t m = 0; m <= uint32_t(RenderShading::PatchId); ++m) {
        RenderOptions o = test::smallOptions();
        o.shading = RenderShading(m);
        Result<Image> im = renderPatchesToImage(*ctx, table, o);
        ASSERT_TRUE(im.ok()) << renderShadingName(RenderShading(m)) << ": " << im.error().message;
        images.push_back(*im);
    }
    // The background is white (smallOptions), which no unit normal encodes to.
    const Image& normals = images[size_t(RenderShading::Normals)];
    size_t covered = 0;
    double worstLength = 0.0;
    for (size_t i = 0; i < normals.rgba.size(); i += 4) {
        const uint8_t* c = &normals.rgba[i];
        if (c[0] == 255 && c[1] == 255 && c[2] == 255) continue;
        ++covered;
        const glm::dvec3 n = glm::dvec3(c[0], c[1], c[2]) / 127.5 - 1.0;
        worstLength = std::max(worstLength, std::abs(glm::length(n) - 1.0));
    }
    size_t leastPair = covered;
    for (size_t a = 0; a < images.size(); ++a)
        for (size_t b = a + 1; b < images.size(); ++b) {
            const size_t bad = diffImages(images[a], images[b], {8, 0}).badPixels;
            leastPair = std::min(leastPair, bad);
            EXPECT_GT(bad, covered / 6) << renderShadingName(RenderShading(a)) << " vs "
                                         << renderShadingName(RenderShading(b));
        }
    std::printf("[ figures  ] %zu pixels covered; normals: worst | |n| - 1 | %.4f; least pair of modes "
                "differs on %zu pixels (%.3f of the covered)\n", covered, worstLength, leastPair,
                double(leastPair) / double(covered));
    EXPECT_GT(covered, normals.rgba.size() / 4 / 10);
    EXPECT_LE(worstLength, 0.02); // measured 0.0065 (8-bit quantisation)
}

TEST_F(Render, BadOptionsAreErrors) {
    const PatchTable table = test::g1Table(makeIcosahedron());
    RenderOptions o = test::smallOptions();
    o.msaa = 3;
    Result<Image> r = renderPatchesToImage(*ctx, table, o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("MSAA 3"), std::string::npos) << r.error().message;
    o = test::smallOptions();
    o.width = 0;
    EXPECT_FALSE(renderPatchesToImage(*ctx, table, o).ok());
    o = test::smallOptions();
    o.fovDegrees = 180.0;
    EXPECT_FALSE(renderPatchesToImage(*ctx, table, o).ok());
    EXPECT_FALSE(renderPatchesToImage(*ctx, PatchTable{}, test::smallOptions()).ok());
}

// Texture mode: a 0x0 texture, one over the device's storage-buffer range or its image side,
// and a table without "uv" are errors naming the size, the limit or the attribute.
TEST_F(Render, TextureAndAttributeErrors) {
    Result<TriangleMesh> mesh = readMesh(std::string(QUINTESS_TEST_DATA_DIR) + "/attributes/octahedron_uv.obj");
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    const PatchTable table = test::g1Table(*mesh);
    RenderOptions o = test::smallOptions();
    o.shading = RenderShading::Texture;
    Image empty;
    o.texture = &empty;
    Result<Image> r = renderPatchesToImage(*ctx, table, o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("0x0 pixels"), std::string::npos) << r.error().message;
    Image small;
    small.width = small.height = 64;
    small.rgba.assign(64 * 64 * 4, 128);
    o.texture = &small;
    EXPECT_TRUE(renderPatchesToImage(*ctx, table, o).ok());
    const VkPhysicalDeviceLimits real = ctx->info.limits;
    ctx->info.limits.maxStorageBufferRange = 64 * 64 * 4 - 4;
    r = renderPatchesToImage(*ctx, table, o);
    ctx->info.limits.maxImageDimension2D = 32;
    Result<Image> r2 = renderPatchesToImage(*ctx, table, o);
    ctx->info.limits = real;
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("64x64 pixels (16384 bytes), larger than"), std::string::npos) << r.error().message;
    ASSERT_FALSE(r2.ok());
    EXPECT_NE(r2.error().message.find("(32 per side)"), std::string::npos) << r2.error().message;
    o.texture = nullptr;
    r = renderPatchesToImage(*ctx, table, o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("needs a texture"), std::string::npos) << r.error().message;
    const PatchTable plain = test::g1Table(makeIcosahedron());
    for (RenderShading m : {RenderShading::Uv, RenderShading::Color}) {
        o.shading = m;
        r = renderPatchesToImage(*ctx, plain, o);
        ASSERT_FALSE(r.ok()) << renderShadingName(m);
        EXPECT_NE(r.error().message.find("its attributes: none"), std::string::npos) << r.error().message;
    }
}

TEST(RenderCpu, EdgeJumpsAreSmallForG1AndLargeForPn) {
    const TriangleMesh sphere = makeIcosphere(1);
    auto maxJump = [](const PatchTable& t) {
        double m = 0.0;
        for (float j : render::computeEdgeJumps(t)) m = std::max(m, double(j));
        return m;
    };
    const double g1 = maxJump(test::g1Table(sphere)), pn = maxJump(test::pnTable(sphere));
    std::printf("    edge jumps: G1 %.3g, PN %.3g\n", g1, pn);
    EXPECT_LT(g1, 1e-12);  // measured 1.9e-15 (rounding)
    EXPECT_GT(pn, 0.03);   // measured 0.0446
    Result<PatchTable> flat = buildFlatPatches(sphere);
    ASSERT_TRUE(flat.ok());
    EXPECT_NEAR(maxJump(*flat), 0.36, 0.1); // icosphere(1) dihedral angle about 20.9 degrees
}

// The local construction is G1 by construction: its normal jumps are rounding.
TEST(RenderCpu, EdgeJumpsOfTheLocalConstructionAreRounding) {
    const PatchTable t = test::g1LocalTable(makeIcosphere(1));
    ASSERT_EQ(t.type, PatchType::GregoryTriangle);
    const std::vector<float> jumps = render::computeEdgeJumps(t);
    ASSERT_EQ(jumps.size(), size_t(t.patchCount()) * 3 * QUINTESS_RENDER_EDGE_SAMPLES);
    double m = 0.0;
    for (float j : jumps) m = std::max(m, double(j));
    EXPECT_GE(m, 0.0); // every edge has a neighbour: no -1
    EXPECT_LT(m, 1e-6);
}

// Every one of a Gregory patch's 24 points ends some line of its net, and the net has the
// quintic's 45 lines plus one per corner.
TEST(RenderCpu, GregoryControlNetShowsAll24Points) {
    const PatchTable t = test::randomGregoryTable(3, 8);
    const std::vector<glm::vec4> lines = render::controlNetLines(t);
    ASSERT_EQ(lines.size(), size_t(t.patchCount()) * 2 * (45 + 3));
    for (uint32_t p = 0; p < t.patchCount(); ++p)
        for (uint32_t i = 0; i < 24; ++i) {
            const glm::vec4 point(t.point(p, i));
            const auto first = lines.begin() + ptrdiff_t(p) * 96, last = first + 96;
            EXPECT_NE(std::find(first, last, point), last) << "patch " << p << " point " << i;
        }
}

TEST(RenderCpu, CurvatureRangeOfAUnitSphereContainsOne) {
    const PatchTable table = test::g1Table(makeIcosphere(3));
    double lo = 0, hi = 0;
    render::curvaturePercentiles(table, false, &lo, &hi);
    std::printf("    curvature percentiles %.6f %.6f\n", lo, hi);
    EXPECT_LT(lo, 1.0);
    EXPECT_GT(hi, 1.0);
    EXPECT_GT(lo, 0.88);  // measured 0.904
    EXPECT_LT(hi, 1.14);  // measured 1.119
}

TEST(RenderCpu, FramingPutsTheBoundingSphereInView) {
    BoundingBox box{{-1, -2, -3}, {3, 2, 1}};
    RenderOptions o;
    const RenderCamera c = frameCamera(box, o);
    const glm::dmat4 m = viewProjection(c, double(o.width) / o.height);
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 p((i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y, (i & 4) ? box.max.z : box.min.z);
        const glm::dvec4 clip = m * glm::dvec4(p, 1.0);
        EXPECT_LE(std::abs(clip.x / clip.w), 1.0);
        EXPECT_LE(std::abs(clip.y / clip.w), 1.0);
        EXPECT_GE(clip.z / clip.w, 0.0);
        EXPECT_LE(clip.z / clip.w, 1.0);
    }
}

} // namespace
} // namespace quintess::test
