// Shared helpers of the renderer tests: meshes and patch tables, golden images, coverage.
//
// Golden images live in tests/data/golden/<device key>/<name>.png, the key being "llvmpipe" for
// lavapipe (any version) and the lower-cased device name otherwise. Regenerate them with
//   QUINTESS_UPDATE_GOLDENS=1 ./build/bin/test_render --gtest_filter='Golden*'
// (writes every golden the run renders and fails each of those tests, so that the variable can
// never make a run pass; review the PNGs, then run again without it).
#pragma once

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "quintess/g1_quintic.h"
#include "quintess/image.h"
#include "quintess/mesh.h"
#include "quintess/mesh_topology.h"
#include "quintess/pn_triangles.h"
#include "quintess/render.h"
#include "vk/vk_test_util.h"

namespace quintess::test {

inline std::string meshPath(const std::string& name) {
    return std::string(QUINTESS_TEST_DATA_DIR) + "/meshes/" + name;
}

inline TriangleMesh loadMesh(const std::string& name) {
    Result<TriangleMesh> m = readMesh(meshPath(name));
    EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
    return m.ok() ? *m : TriangleMesh{};
}

inline PatchTable g1Table(const TriangleMesh& mesh) {
    Result<PatchTable> t = buildG1Patches(mesh);
    EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().message);
    return t.ok() ? *t : PatchTable{};
}

/// The local construction: Gregory triangles.
inline PatchTable g1LocalTable(const TriangleMesh& mesh) {
    G1Options o;
    o.construction = G1Construction::Local;
    Result<PatchTable> t = buildG1Patches(mesh, o);
    EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().message);
    return t.ok() ? *t : PatchTable{};
}

inline PatchTable pnTable(const TriangleMesh& mesh) {
    Result<MeshTopology> topo = buildTopology(mesh);
    EXPECT_TRUE(topo.ok());
    if (!topo) return {};
    Result<std::vector<glm::dvec3>> n = computeCornerNormals(mesh, *topo, NormalMode::Auto, {});
    EXPECT_TRUE(n.ok());
    if (!n) return {};
    return buildPNTriangles(mesh, *topo, *n);
}

inline std::string deviceKey(const VulkanContext& ctx) {
    if (ctx.info.name.find("llvmpipe") != std::string::npos) return "llvmpipe";
    std::string key;
    for (char c : ctx.info.name) key += std::isalnum(static_cast<unsigned char>(c)) ? char(std::tolower(c)) : '_';
    return key;
}

/// Small test images: fast on 2 cores with lavapipe.
inline RenderOptions smallOptions() {
    RenderOptions o;
    o.width = 256;
    o.height = 192;
    return o;
}

/// How far a render may drift from its golden: a pixel is bad when a channel differs by more
/// than `threshold` (of 255), and at most `badPixelsPerMillion` of the pixels may be bad.
struct GoldenTolerance {
    int threshold;
    size_t badPixelsPerMillion;
};

/// Per shading mode. lavapipe reproduces every golden bit for bit (docs/TESTING.md), so the
/// tolerance only absorbs rounding (2 of 255) and a few pixels that flip when a driver update
/// moves a silhouette by a fraction of a pixel: more in the modes of thin lines and steep colour
/// maps (stripes, curvature, the G1 heat map) than in the smooth ones.
inline GoldenTolerance goldenTolerance(RenderShading shading) {
    switch (shading) {
    case RenderShading::Lit:
    case RenderShading::Normals:
    case RenderShading::PatchId: return {2, 100};
    case RenderShading::Zebra:
    case RenderShading::Isophotes:
    case RenderShading::MeanCurvature:
    case RenderShading::GaussianCurvature:
    case RenderShading::G1Error:
    case RenderShading::Uv: return {2, 300}; // the uv checker: many edges
    case RenderShading::Color:
    case RenderShading::Texture: return {2, 100};
    }
    return {2, 100};
}

/// Compares `image`, rendered in `shading`, with its golden at goldenTolerance(shading) (or
/// writes it with QUINTESS_UPDATE_GOLDENS=1, and fails).
inline void expectMatchesGolden(const VulkanContext& ctx, const std::string& name, const Image& image,
                                RenderShading shading) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(QUINTESS_GOLDEN_DIR) / deviceKey(ctx);
    const fs::path golden = dir / (name + ".png");
    const char* update = std::getenv("QUINTESS_UPDATE_GOLDENS");
    if (update && std::string(update) == "1") {
        fs::create_directories(dir);
        Status s = writePng(image, golden.string());
        ASSERT_TRUE(s.ok()) << s.error().message;
        // A run that updates goldens never passes, so that the variable cannot turn a CI run green.
        ADD_FAILURE() << "wrote golden " << golden.string()
                      << " (QUINTESS_UPDATE_GOLDENS=1: review it, then run again without the variable)";
        return;
    }
    Result<Image> expected = readPng(golden.string());
    ASSERT_TRUE(expected.ok()) << "no golden image for device '" << ctx.info.name << "': "
                               << expected.error().message
                               << " (QUINTESS_UPDATE_GOLDENS=1 writes it; see render_test_util.h)";
    const GoldenTolerance tolerance = goldenTolerance(shading);
    ImageDiffOptions opt;
    opt.threshold = tolerance.threshold;
    opt.maxBadPixels = size_t(image.width) * image.height * tolerance.badPixelsPerMillion / 1000000;
    const ImageDiffResult r = diffImages(*expected, image, opt);
    const ImageDiffResult any = diffImages(*expected, image, {0, 0});
    std::printf("[ figures  ] golden %s (%s): max channel difference %d, %zu pixels differ, %zu over %d "
                "(%zu allowed)\n", name.c_str(), renderShadingName(shading), r.maxDifference, any.badPixels,
                r.badPixels, opt.threshold, opt.maxBadPixels);
    if (!r.same) {
        const fs::path out = fs::temp_directory_path() / ("quintess_render_" + name);
        (void)writePng(image, out.string() + "_actual.png");
        (void)writePng(r.diff, out.string() + "_diff.png");
    }
    EXPECT_FALSE(r.sizeMismatch);
    EXPECT_TRUE(r.same) << name << ": " << r.badPixels << " pixels differ by more than " << opt.threshold
                        << " (max difference " << r.maxDifference << ", " << opt.maxBadPixels
                        << " allowed); actual and diff written to " << fs::temp_directory_path().string();
}

/// Renders twice with two contrasting backgrounds: a pixel is covered by the surface where the
/// two images agree (with MSAA 1 a pixel shows either the surface or the background).
inline std::vector<uint8_t> coverageMask(VulkanContext& ctx, const PatchTable& table, RenderOptions o) {
    o.msaa = 1;
    o.legend = false;
    o.background = {0.0f, 0.0f, 0.0f};
    Result<Image> a = renderPatchesToImage(ctx, table, o);
    o.background = {1.0f, 0.0f, 1.0f};
    Result<Image> b = renderPatchesToImage(ctx, table, o);
    EXPECT_TRUE(a.ok() && b.ok()) << (a.ok() ? (b.ok() ? "" : b.error().message) : a.error().message);
    if (!a || !b) return {};
    std::vector<uint8_t> covered(size_t(o.width) * o.height);
    for (size_t i = 0; i < covered.size(); ++i)
        covered[i] = std::equal(a->rgba.begin() + 4 * i, a->rgba.begin() + 4 * i + 3, b->rgba.begin() + 4 * i);
    return covered;
}

/// Uncovered pixels that the background cannot reach from the image border (4-connected):
/// holes inside the silhouette. Genus-0 surfaces have none unless they crack.
inline size_t enclosedBackgroundPixels(const std::vector<uint8_t>& covered, uint32_t w, uint32_t h) {
    std::vector<uint8_t> reached(covered.size(), 0);
    std::vector<uint32_t> stack;
    auto push = [&](uint32_t x, uint32_t y) {
        const size_t i = size_t(y) * w + x;
        if (!covered[i] && !reached[i]) {
            reached[i] = 1;
            stack.push_back(uint32_t(i));
        }
    };
    for (uint32_t x = 0; x < w; ++x) push(x, 0), push(x, h - 1);
    for (uint32_t y = 0; y < h; ++y) push(0, y), push(w - 1, y);
    while (!stack.empty()) {
        const uint32_t i = stack.back();
        stack.pop_back();
        const uint32_t x = i % w, y = i / w;
        if (x > 0) push(x - 1, y);
        if (x + 1 < w) push(x + 1, y);
        if (y > 0) push(x, y - 1);
        if (y + 1 < h) push(x, y + 1);
    }
    size_t holes = 0;
    for (size_t i = 0; i < covered.size(); ++i) holes += !covered[i] && !reached[i];
    return holes;
}

inline size_t countCovered(const std::vector<uint8_t>& covered) {
    size_t n = 0;
    for (uint8_t c : covered) n += c;
    return n;
}

} // namespace quintess::test
