// Displacement mapping on the GPU (quintess_displace.glsl through tessellateToMesh) against the
// CPU reference (displacement.h): positions and normals at every tessellated vertex, a constant
// height, and a closed displaced mesh.
#include <algorithm>
#include <cmath>
#include <map>

#include "quintess/displacement.h"
#include "quintess/g1_quintic.h"
#include "quintess/mesh.h"
#include "quintess/vk_tessellation.h"
#include "vk_test_util.h"

namespace quintess::test {
namespace {

Image greyImage(uint32_t w, uint32_t h, uint8_t (*grey)(uint32_t, uint32_t)) {
    Image image;
    image.width = w;
    image.height = h;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) image.rgba.insert(image.rgba.end(), {grey(x, y), grey(x, y), grey(x, y), 255});
    return image;
}

PatchTable octahedron() {
    Result<TriangleMesh> mesh = readMesh(std::string(QUINTESS_TEST_DATA_DIR) + "/attributes/octahedron_uv.obj");
    EXPECT_TRUE(mesh.ok());
    Result<PatchTable> t = buildG1Patches(*mesh, {});
    EXPECT_TRUE(t.ok());
    return *t;
}

// Edges of the triangles used once (0 on a closed mesh).
size_t openEdges(const TessellatedMesh& m) {
    std::map<std::pair<uint32_t, uint32_t>, int> uses;
    for (size_t f = 0; f + 2 < m.indices.size(); f += 3)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = m.indices[f + k], b = m.indices[f + (k + 1) % 3];
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    size_t open = 0;
    for (const auto& [e, n] : uses) open += n == 1 ? 1 : 0;
    return open;
}

class DisplacementTest : public VulkanTest {
protected:
    Result<TessellatedMesh> tessellate(const PatchTable& table, float level, const Displacement* d) {
        TessellationPipelineOptions o;
        o.type = table.type;
        o.capturePrimitives = true;
        Result<GpuTessellator> tess = createGpuTessellator(*ctx, o);
        if (!tess) return tess.error();
        TessellationParams p;
        p.uniformLevel = level;
        Result<TessellatedMesh> mesh = tessellateToMesh(*ctx, *tess, table, p, d);
        destroyGpuTessellator(*ctx, *tess);
        return mesh;
    }
};

// Every vertex against displacePoint at its patch coordinate: positions within 1e-5 of the
// bounding-box diagonal, normals within 2e-4 (measured 5e-5: float uv, heights and derivatives;
// a vertex whose uv rounded across a texel-centre line would see the next bilinear cell's slope).
TEST_F(DisplacementTest, GpuMatchesTheCpuReference) {
    const PatchTable t = octahedron();
    const Image height = greyImage(16, 16, [](uint32_t x, uint32_t y) -> uint8_t {
        return uint8_t(127.5 + 120 * std::sin(0.9 * x) * std::cos(0.7 * y + 0.3 * x));
    });
    const Displacement d{&height, 0.15, 0.4};
    Result<uint32_t> uv = displacementAttribute(t, d);
    ASSERT_TRUE(uv.ok()) << uv.error().message;
    Result<TessellatedMesh> m = tessellate(t, 9, &d);
    ASSERT_TRUE(m.ok()) << m.error().message;
    const double diag = boundingBox(t).diagonal();
    // A shared vertex is displaced from its owner (the patch of lowest index that has it, on
    // this smooth surface), whose uv chart decides the height gradient at the seam.
    std::vector<size_t> owner(m->positions.size(), SIZE_MAX);
    for (size_t k = 0; k < m->indices.size(); ++k) {
        size_t& o = owner[m->indices[k]];
        if (o == SIZE_MAX || m->cornerCoords[k].patch < m->cornerCoords[o].patch) o = k;
    }
    double worst = 0, worstNormal = 0, moved = 0;
    for (uint32_t v = 0; v < m->positions.size(); ++v) {
        ASSERT_NE(owner[v], SIZE_MAX);
        const PatchCoord& c = m->cornerCoords[owner[v]];
        const PatchSample s = evaluatePatch(t, c, 1);
        const DisplacedPoint cpu = displacePoint(t, *uv, c, s, d);
        worst = std::max(worst, glm::length(m->positions[v] - cpu.position));
        worstNormal = std::max(worstNormal, glm::length(m->normals[v] - cpu.normal));
        moved = std::max(moved, glm::length(cpu.position - s.position));
    }
    std::printf("[ figures  ] octahedron level 9 displaced (S 0.15): %zu vertices, max |GPU - CPU| = %.3g (%.3g of "
                "the diagonal), normals %.3g, largest move %.3g\n",
                m->positions.size(), worst, worst / diag, worstNormal, moved);
    EXPECT_GT(moved, 0.05) << "the height map moves the surface";
    EXPECT_LE(worst, 1e-5 * diag);
    EXPECT_LE(worstNormal, 2e-4);
    EXPECT_EQ(openEdges(*m), 0u);
}

// A constant grey g: every vertex moves by (g - M) S along its undisplaced normal, and the
// normals stay (float: 1e-6).
TEST_F(DisplacementTest, ConstantGreyMovesEveryVertexAlongItsNormal) {
    const PatchTable t = octahedron();
    const Image grey = greyImage(4, 4, [](uint32_t, uint32_t) -> uint8_t { return 191; });
    const Displacement d{&grey, 0.2, 0.4};
    Result<TessellatedMesh> plain = tessellate(t, 7, nullptr), moved = tessellate(t, 7, &d);
    ASSERT_TRUE(plain.ok() && moved.ok());
    ASSERT_EQ(plain->indices.size(), moved->indices.size());
    const double expected = (191.0 / 255.0 - 0.4) * 0.2;
    double worst = 0, normal = 0;
    for (size_t k = 0; k < plain->indices.size(); ++k) {
        const uint32_t a = plain->indices[k], b = moved->indices[k];
        worst = std::max(worst, glm::length(moved->positions[b] - plain->positions[a] - expected * plain->normals[a]));
        normal = std::max(normal, glm::length(moved->normals[b] - plain->normals[a]));
    }
    std::printf("[ figures  ] constant grey on the GPU: max |moved - plain - (g - M) S n| = %.3g, normals %.3g\n", worst,
                normal);
    EXPECT_LE(worst, 1e-6);
    EXPECT_LE(normal, 1e-6);
    EXPECT_EQ(openEdges(*moved), 0u);
}

} // namespace
} // namespace quintess::test
