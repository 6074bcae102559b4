// Golden images: a few meshes, patch types and shading modes at 256x192, compared with
// tests/data/golden/<device>/ (render_test_util.h says how to regenerate them).
#include <cmath>

#include "render_test_util.h"

#include "quintess/bb_spline.h"
#include "quintess/mesh_generators.h"

namespace quintess::test {
namespace {

/// Both overlays (tessellation lines, control nets) at level 3, MSAA 4, on a dark background.
RenderOptions overlayOptions() {
    RenderOptions o = test::smallOptions();
    o.wireframe = true;
    o.controlNet = true;
    o.level = 3.0f;
    o.msaa = 4;
    o.background = {0.1f, 0.1f, 0.12f};
    return o;
}

class Golden : public test::VulkanTest {
protected:
    void render(const std::string& name, const PatchTable& table, const RenderOptions& o) {
        ASSERT_GT(table.patchCount(), 0u);
        RenderStats stats;
        Result<Image> image = renderPatchesToImage(*ctx, table, o, &stats);
        ASSERT_TRUE(image.ok()) << image.error().message;
        std::printf("%s: %u patches, %.3f s setup + %.3f s draw on %s\n", name.c_str(), stats.patches,
                    stats.setupSeconds, stats.drawSeconds, stats.device.c_str());
        test::expectMatchesGolden(*ctx, name, *image, o.shading);
    }
};

TEST_F(Golden, ToroidalTetG1Lit) {
    render("toroidal_tet_g1_lit", test::g1Table(test::loadMesh("loop_toroidal_tet.obj")), test::smallOptions());
}

TEST_F(Golden, ToroidalTetG1Zebra) {
    RenderOptions o = test::smallOptions();
    o.shading = RenderShading::Zebra;
    render("toroidal_tet_g1_zebra", test::g1Table(test::loadMesh("loop_toroidal_tet.obj")), o);
}

TEST_F(Golden, ToroidalTetG1MeanCurvatureWithLegend) {
    RenderOptions o = test::smallOptions();
    o.shading = RenderShading::MeanCurvature;
    render("toroidal_tet_g1_mean_curvature", test::g1Table(test::loadMesh("loop_toroidal_tet.obj")), o);
}

// The local construction's Gregory triangles in the modes that show continuity and shape.
TEST_F(Golden, ToroidalTetLocalLitZebraG1ErrorMeanCurvature) {
    const PatchTable table = test::g1LocalTable(test::loadMesh("loop_toroidal_tet.obj"));
    const std::pair<RenderShading, const char*> modes[] = {{RenderShading::Lit, "lit"},
                                                           {RenderShading::Zebra, "zebra"},
                                                           {RenderShading::G1Error, "g1_error"},
                                                           {RenderShading::MeanCurvature, "mean_curvature"}};
    for (const auto& [shading, name] : modes) {
        RenderOptions o = test::smallOptions();
        o.shading = shading;
        render(std::string("toroidal_tet_local_") + name, table, o);
    }
}

// The overlays: tessellation lines and the 24-point control nets (the quintic net with mean
// twists and each corner's twist pair).
TEST_F(Golden, ToroidalTetLocalWireframeControlNetMsaa4) {
    render("toroidal_tet_local_wire_net", test::g1LocalTable(test::loadMesh("loop_toroidal_tet.obj")), overlayOptions());
}

TEST_F(Golden, IcospherePnG1ErrorWithLegend) {
    RenderOptions o = test::smallOptions();
    o.shading = RenderShading::G1Error;
    o.msaa = 4;
    render("icosphere_pn_g1_error", test::pnTable(makeIcosphere(1)), o);
}

TEST_F(Golden, ToroidalTetFlatWireframeControlNetMsaa4) {
    Result<PatchTable> flat = buildFlatPatches(test::loadMesh("loop_toroidal_tet.obj"));
    ASSERT_TRUE(flat.ok());
    render("toroidal_tet_flat_wire_net", *flat, overlayOptions());
}

TEST_F(Golden, IcosahedronG1PatchIdMeshEdges) {
    RenderOptions o = test::smallOptions();
    o.shading = RenderShading::PatchId;
    o.meshEdges = true;
    render("icosahedron_g1_patch_id_edges", test::g1Table(makeIcosahedron()), o);
}

// Quad domain: a closed BB torus (rational weights on one ring), isophotes.
TEST_F(Golden, BBTorusIsophotes) {
    const uint32_t rows = 8, cols = 12;
    std::vector<glm::dvec3> points;
    std::vector<double> weights;
    for (uint32_t r = 0; r < rows; ++r)
        for (uint32_t c = 0; c < cols; ++c) {
            const double a = 2.0 * M_PI * c / cols, b = 2.0 * M_PI * r / rows;
            points.push_back({(1.0 + 0.4 * std::cos(b)) * std::cos(a), 0.4 * std::sin(b), (1.0 + 0.4 * std::cos(b)) * std::sin(a)});
            weights.push_back(r == 2 ? 1.5 : 1.0);
        }
    Result<BBSpline> s = buildBBSplineSurface(rows, cols, points, weights, EndCondition::Closed, EndCondition::Closed);
    ASSERT_TRUE(s.ok()) << s.error().message;
    RenderOptions o = test::smallOptions();
    o.shading = RenderShading::Isophotes;
    o.pitchDegrees = 40.0;
    render("bb_torus_isophotes", s->table, o);
}

// The attribute modes on the octahedron of the attribute tests (a UV seam at its equator,
// vertex colours): the uv checker, the colours, and a texture of four coloured quadrants with
// a grid (through uv, lit). The checker's many edges get a looser bound (goldenTolerance).
TEST_F(Golden, OctahedronUvColorTexture) {
    Result<TriangleMesh> mesh = readMesh(std::string(QUINTESS_TEST_DATA_DIR) + "/attributes/octahedron_uv.obj");
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    const PatchTable table = test::g1Table(*mesh);
    Result<Image> texture = readPng(std::string(QUINTESS_TEST_DATA_DIR) + "/attributes/texture_quadrants.png");
    ASSERT_TRUE(texture.ok()) << texture.error().message;
    const std::pair<RenderShading, const char*> modes[] = {
        {RenderShading::Uv, "uv"}, {RenderShading::Color, "color"}, {RenderShading::Texture, "texture"}};
    for (const auto& [shading, name] : modes) {
        RenderOptions o = test::smallOptions();
        o.shading = shading;
        o.texture = &*texture;
        o.msaa = 4;
        render(std::string("octahedron_uv_") + name, table, o);
    }
}

// Displacement mapping: a checker height map (4 x 4 squares of 0 and 1) on the octahedron,
// lit, level 21 (the checker's steps show as walls).
TEST_F(Golden, OctahedronDisplacedChecker) {
    Result<TriangleMesh> mesh = readMesh(std::string(QUINTESS_TEST_DATA_DIR) + "/attributes/octahedron_uv.obj");
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    const PatchTable table = test::g1Table(*mesh);
    Image checker;
    checker.width = checker.height = 16;
    for (uint32_t y = 0; y < 16; ++y)
        for (uint32_t x = 0; x < 16; ++x) {
            const uint8_t g = ((x / 4 + y / 4) % 2) ? 255 : 0;
            checker.rgba.insert(checker.rgba.end(), {g, g, g, 255});
        }
    const Displacement d{&checker, 0.08, 0.5};
    RenderOptions o = test::smallOptions();
    o.level = 21.0f;
    o.msaa = 4;
    o.displacement = &d;
    render("octahedron_displaced_checker", table, o);
}

// Isolines: a BB helix curve.
TEST_F(Golden, BBCurveHelix) {
    std::vector<glm::dvec3> points;
    for (int i = 0; i < 16; ++i) points.push_back({std::cos(0.8 * i), 0.15 * i, std::sin(0.8 * i)});
    Result<BBSpline> s = buildBBSplineCurve(points, {}, EndCondition::Natural);
    ASSERT_TRUE(s.ok()) << s.error().message;
    RenderOptions o = test::smallOptions();
    o.level = 16.0f;
    render("bb_curve_helix", s->table, o);
}

TEST_F(Golden, ToroidalTetPnNormalsAdaptive) {
    RenderOptions o = test::smallOptions();
    o.shading = RenderShading::Normals;
    o.adaptivePixels = 20.0f;
    o.wireframe = true;
    render("toroidal_tet_pn_normals_adaptive", test::pnTable(test::loadMesh("loop_toroidal_tet.obj")), o);
}

} // namespace
} // namespace quintess::test
