// Bit-exact shared edges (quintess_edges.glsl): every vertex the tessellation evaluation stage
// produces on a patch edge or corner has the same position and normal, bit for bit, from every
// patch that has it, at uniform and adaptive levels, for quintic, Gregory and BB patches.
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "quintess/displacement.h"
#include "quintess/g1_quintic.h"
#include "quintess/mesh.h"
#include "quintess/mesh_generators.h"
#include "quintess/vk_tessellation.h"
#include "vk_test_util.h"

namespace quintess::test {
namespace {

Result<PatchTable> meshPatches(const char* name, G1Options options) {
    Result<TriangleMesh> mesh = readMesh(std::string(QUINTESS_TEST_DATA_DIR) + "/meshes/" + name);
    if (!mesh) return mesh.error();
    return buildG1Patches(*mesh, options);
}

bool sameBits(const glm::vec4& a, const glm::vec4& b) { return std::memcmp(&a, &b, 3 * sizeof(float)) == 0; }

// Where a captured vertex lies (the tessellator's exact boundary coordinates; a triangle's third
// coordinate may be 1 - u - v rounded).
struct Where {
    int kind = 0; // 0 interior, 1 edge, 2 corner
    int index = 0;
    float along = 0;
};

Where classify(PatchType type, const glm::vec3& c) {
    if (type == PatchType::BBSurface) {
        const bool u0 = c.x <= 0, u1 = c.x >= 1, v0 = c.y <= 0, v1 = c.y >= 1;
        if ((u0 || u1) && (v0 || v1)) return {2, v0 ? (u0 ? 0 : 1) : (u0 ? 3 : 2), 0};
        if (v0) return {1, 0, c.x};
        if (u1) return {1, 1, c.y};
        if (v1) return {1, 2, 1 - c.x};
        if (u0) return {1, 3, 1 - c.y};
        return {};
    }
    const bool u0 = c.x <= 0, v0 = c.y <= 0, w0 = c.z <= 0 || c.x + c.y >= 1;
    if (u0 && v0) return {2, 0, 0};
    if (v0 && w0) return {2, 1, 0};
    if (w0 && u0) return {2, 2, 0};
    if (v0) return {1, 0, c.x};
    if (w0) return {1, 1, c.y};
    if (u0) return {1, 2, 1 - c.y};
    return {};
}

uint32_t cornerKey(const PatchTable& t, uint32_t patch, int c) {
    static constexpr uint32_t kTriangle[3] = {0, 5, 20};
    static constexpr uint32_t kQuad[4] = {5, 6, 10, 9};
    return t.controlIndices[size_t(patch) * pointsPerPatch(t.type) + (isTrianglePatch(t.type) ? kTriangle[c] : kQuad[c])];
}

struct SharedFigures {
    size_t edges = 0, edgePoints = 0, edgeDiffers = 0, countMismatches = 0;
    size_t maxSegments = 0; // the most segments on one shared edge
    size_t corners = 0, cornerPoints = 0, cornerDiffers = 0;
    size_t differs() const { return edgeDiffers + cornerDiffers + countMismatches; }
};

// Matches the two sides of every edge by (edge, step index from its lower corner) and every
// patch corner of a vertex, and counts the vertices whose position or normal bits differ.
// Across crease edges (and at vertices on one) only positions must agree.
SharedFigures compareSides(const PatchTable& t, const std::vector<gpu::GpuTessVertex>& vs) {
    const int corners = isTrianglePatch(t.type) ? 3 : 4;
    std::set<uint64_t> creaseEdges;
    std::set<uint32_t> creaseCorners;
    for (size_t h = 0; h < t.edges.size(); ++h)
        if (t.edges[h].flags & kEdgeCrease) {
            const uint32_t p = uint32_t(h / 3), e = uint32_t(h % 3);
            const uint32_t a = cornerKey(t, p, int(e)), b = cornerKey(t, p, int(e + 1) % 3);
            creaseEdges.insert((uint64_t(std::min(a, b)) << 32) | std::max(a, b));
            creaseCorners.insert(a);
            creaseCorners.insert(b);
        }
    // edge key -> patch -> along (from the lower corner key) -> vertex
    std::map<uint64_t, std::map<uint32_t, std::map<float, gpu::GpuTessVertex>>> edges;
    std::map<uint32_t, std::vector<gpu::GpuTessVertex>> cornerPoints;
    for (const gpu::GpuTessVertex& r : vs) {
        const Where w = classify(t.type, glm::vec3(r.tessCoord));
        if (w.kind == 2) cornerPoints[cornerKey(t, r.patchIndex, w.index)].push_back(r);
        if (w.kind != 1) continue;
        const uint32_t a = cornerKey(t, r.patchIndex, w.index), b = cornerKey(t, r.patchIndex, (w.index + 1) % corners);
        const uint64_t key = (uint64_t(std::min(a, b)) << 32) | std::max(a, b);
        edges[key][r.patchIndex].emplace(a < b ? w.along : 1.0f - w.along, r);
    }
    SharedFigures f;
    for (const auto& [key, sides] : edges) {
        if (sides.size() != 2) continue; // a boundary edge
        ++f.edges;
        const auto& A = sides.begin()->second;
        const auto& B = std::next(sides.begin())->second;
        if (A.size() != B.size()) {
            ++f.countMismatches;
            continue;
        }
        f.maxSegments = std::max(f.maxSegments, A.size() + 1);
        const bool crease = creaseEdges.count(key) != 0;
        for (auto a = A.begin(), b = B.begin(); a != A.end(); ++a, ++b) {
            ++f.edgePoints;
            const bool same = sameBits(a->second.position, b->second.position) &&
                              (crease || sameBits(a->second.normal, b->second.normal));
            if (!same) ++f.edgeDiffers;
        }
    }
    for (const auto& [key, list] : cornerPoints) {
        ++f.corners;
        const bool crease = creaseCorners.count(key) != 0;
        for (const gpu::GpuTessVertex& r : list) {
            ++f.cornerPoints;
            if (!sameBits(r.position, list[0].position) || (!crease && !sameBits(r.normal, list[0].normal)))
                ++f.cornerDiffers;
        }
    }
    return f;
}

class SharedEdgesTest : public VulkanTest {
protected:
    void SetUp() override {
        VulkanTest::SetUp();
        ASSERT_NE(ctx, nullptr);
        Result<OffscreenTarget> t = createOffscreenTarget(*ctx, 64, 64);
        ASSERT_TRUE(t.ok()) << t.error().message;
        target = std::move(*t);
    }
    void TearDown() override {
        if (ctx) destroyOffscreenTarget(*ctx, target);
        VulkanTest::TearDown();
    }

    // Captures `table` at uniform levels 1, 2, 5, 16 and adaptive 8 px (512 px viewport) and
    // expects 0 differing vertices at each.
    // With `displace`: the displaced points and normals (quintess_displace.glsl).
    void expectBitExact(const PatchTable& table, const char* what, float scale, const Displacement* displace = nullptr) {
        Result<TessCapture> c = prepareCapture(*ctx, table);
        ASSERT_TRUE(c.ok()) << c.error().message;
        Result<GpuBuffer> heights = displace ? uploadDisplacement(*ctx, table, *displace) : Result<GpuBuffer>(GpuBuffer{});
        ASSERT_TRUE(heights.ok()) << heights.error().message;
        const float levels[5] = {1, 2, 5, 16, 0};
        for (float level : levels) {
            TessellationParams p;
            p.viewProjection = orthoScale(scale);
            p.viewport = glm::vec2(512.0f);
            p.uniformLevel = level;
            p.adaptivePixels = level > 0 ? 0.0f : 8.0f;
            Result<std::vector<gpu::GpuTessVertex>> vs = c->capture(*ctx, target, p, heights->buffer);
            ASSERT_TRUE(vs.ok()) << vs.error().message;
            const SharedFigures f = compareSides(table, *vs);
            std::printf("[ figures  ] %s, %s %g: %zu shared edges, %zu edge vertices (%zu differ, %zu edges "
                        "with unequal counts); %zu corners, %zu corner vertices (%zu differ)\n",
                        what, level > 0 ? "uniform" : "adaptive px", level > 0 ? level : 8.0, f.edges, f.edgePoints,
                        f.edgeDiffers, f.countMismatches, f.corners, f.cornerPoints, f.cornerDiffers);
            EXPECT_GT(level == 1 ? f.cornerPoints : f.edgePoints, 0u); // level 1: corners only
            EXPECT_EQ(f.differs(), 0u) << what << " level " << level;
        }
    }

    OffscreenTarget target;
};

TEST_F(SharedEdgesTest, QuinticSphere966EdgesAreBitIdentical) {
    Result<PatchTable> t = meshPatches("cgal_sphere966.obj", {});
    ASSERT_TRUE(t.ok()) << t.error().message;
    ASSERT_GE(t->patchCount(), 1000u);
    expectBitExact(*t, "sphere966 quintic", 0.8f);
}

TEST_F(SharedEdgesTest, GregorySphere966EdgesAreBitIdentical) {
    G1Options local;
    local.construction = G1Construction::Local;
    Result<PatchTable> t = meshPatches("cgal_sphere966.obj", local);
    ASSERT_TRUE(t.ok()) << t.error().message;
    ASSERT_EQ(t->type, PatchType::GregoryTriangle);
    expectBitExact(*t, "sphere966 Gregory", 0.8f);
}

// Creases (CGAL's joint at 40 degrees): positions agree across them, normals only where smooth.
TEST_F(SharedEdgesTest, QuinticJointWithCreasesEdgesAreBitIdentical) {
    G1Options creased;
    creased.creaseAngleDegrees = 40.0;
    Result<PatchTable> t = meshPatches("cgal_joint.off", creased);
    ASSERT_TRUE(t.ok()) << t.error().message;
    size_t creases = 0;
    for (const PatchEdge& e : t->edges) creases += (e.flags & kEdgeCrease) ? 1 : 0;
    EXPECT_GT(creases, 0u);
    const double diag = boundingBox(*t).diagonal();
    expectBitExact(*t, "joint quintic, creases", float(1.6 / diag));
}

TEST_F(SharedEdgesTest, BBSurfaceGridEdgesAreBitIdentical) {
    expectBitExact(closedBBTorus(16, 24, 3.2), "BB torus 16x24", 0.9f);
    expectBitExact(randomBBSurfaceTable(9, 9, 7), "BB open grid 6x6", 0.2f);
}

// A "uv" attribute from each corner's position (planar: x, y), shifted by 1 in u on the patches
// whose first corner has z < 0: a UV seam between them and the others (the height texture
// repeats, so the heights agree across it, but the two sides' uv values differ).
// Levels past 64: patches drawn as K x K sub-patches (quintess_levels.glsl, qtSharedSubPoint).
// Besides the patch edges and corners (compareSides), the points on the sub-patches' shared
// edges inside a patch come from two sub-patches at the same (u, v) bits and must agree too;
// and every vertex is the CPU's evaluation of its patch at its (u, v).
struct SplitFigures {
    size_t interiorShared = 0, interiorDiffers = 0;
    // Shared interior points off the exact lattice (i / n, j / n), n = K times the segment level:
    // they would hang on the tessellator's rounding (lavapipe's coordinates are fixed point, so
    // each sub-patch's own affine map happens to agree here; a float tessellator's need not).
    size_t offLattice = 0;
    double maxError = 0; // of the bounding-box diagonal
    bool uvInDomain = true;
};

bool onLattice(float x, uint32_t n) { return float(std::round(double(x) * n)) / float(n) == x; }

// `n`: the lattice of the sub-patch edges (uniform levels), 0 not to check it.
SplitFigures compareSplit(const PatchTable& t, const std::vector<gpu::GpuTessVertex>& vs, uint32_t n) {
    SplitFigures f;
    const double diag = boundingBox(t).diagonal();
    std::map<std::array<uint32_t, 3>, std::vector<const gpu::GpuTessVertex*>> interior;
    for (const gpu::GpuTessVertex& r : vs) {
        const glm::dvec3 cpu = evaluatePatch(t, {r.patchIndex, double(r.u), double(r.v)}, 0).position;
        f.maxError = std::max(f.maxError, glm::distance(cpu, glm::dvec3(r.position)) / diag);
        f.uvInDomain = f.uvInDomain && r.u >= 0 && r.v >= 0 && r.u <= 1 && r.v <= 1 &&
                       (!isTrianglePatch(t.type) || r.u + r.v <= 1.0f + 1e-6f);
        if (classify(t.type, glm::vec3(r.tessCoord)).kind != 0) continue;
        uint32_t u, v;
        std::memcpy(&u, &r.u, 4);
        std::memcpy(&v, &r.v, 4);
        interior[{r.patchIndex, u, v}].push_back(&r);
    }
    for (const auto& [key, list] : interior) {
        if (list.size() < 2) continue;
        ++f.interiorShared;
        if (n > 0 && !(onLattice(list[0]->u, n) && onLattice(list[0]->v, n))) ++f.offLattice;
        for (const gpu::GpuTessVertex* r : list)
            if (!sameBits(r->position, list[0]->position) || !sameBits(r->normal, list[0]->normal)) ++f.interiorDiffers;
    }
    return f;
}

TEST_F(SharedEdgesTest, SplitPatchesKeepEdgesBitIdenticalPastLevel64) {
    Result<PatchTable> ico = icosahedronPatches(G1Construction::Global);
    ASSERT_TRUE(ico.ok()) << ico.error().message;
    Result<PatchTable> gregory = icosahedronPatches(G1Construction::Local);
    ASSERT_TRUE(gregory.ok()) << gregory.error().message;
    const std::pair<const char*, PatchTable> tables[] = {
        {"icosahedron quintic", *ico}, {"icosahedron Gregory", *gregory}, {"BB torus 4x6", closedBBTorus(4, 6, 3.2)}};
    for (const auto& [what, table] : tables) {
        Result<TessCapture> c = prepareCapture(*ctx, table);
        ASSERT_TRUE(c.ok()) << c.error().message;
        // Uniform 66 (K = 2), 129 (K = 3); adaptive 2 px at 1024 px, where some edge needs more than 64.
        for (float level : {66.0f, 129.0f, 0.0f}) {
            if (level == 129.0f && table.type != PatchType::QuinticTriangle) continue; // K = 3 once
            TessellationParams p;
            p.viewProjection = orthoScale(0.35f);
            p.viewport = glm::vec2(1024.0f);
            p.uniformLevel = level;
            p.adaptivePixels = level > 0 ? 0.0f : 2.0f;
            const float needed = adaptiveLevelNeeded(table, p);
            if (level <= 0) {
                ASSERT_GT(needed, 64.0f) << what;
                p.maxLevel = needed;
            }
            Result<std::vector<gpu::GpuTessVertex>> vs = c->capture(*ctx, target, p);
            ASSERT_TRUE(vs.ok()) << vs.error().message;
            const SharedFigures e = compareSides(table, *vs);
            const uint32_t k = tessellationSplit(p);
            const float segmentLevel = 2.0f * std::ceil((level / float(k) - 1.0f) / 2.0f) + 1.0f; // qtOddLevel
            const SplitFigures s = compareSplit(table, *vs, level > 0 ? k * uint32_t(segmentLevel) : 0u);
            std::printf("[ figures  ] %s, %s %g (K = %u): %zu edge vertices (%zu differ, %zu unequal counts, at most "
                        "%zu segments), %zu corner vertices (%zu differ), %zu interior points from two sub-patches (%zu "
                        "differ, %zu off the lattice), GPU vs CPU %.2e of the diagonal\n",
                        what, level > 0 ? "uniform" : "adaptive, highest level", level > 0 ? level : needed,
                        tessellationSplit(p), e.edgePoints, e.edgeDiffers, e.countMismatches, e.maxSegments,
                        e.cornerPoints, e.cornerDiffers, s.interiorShared, s.interiorDiffers, s.offLattice, s.maxError);
            EXPECT_EQ(e.differs(), 0u) << what << " level " << level;
            EXPECT_GT(s.interiorShared, 0u) << what;
            EXPECT_EQ(s.interiorDiffers, 0u) << what << " level " << level;
            EXPECT_EQ(s.offLattice, 0u) << what << " level " << level;
            EXPECT_LE(s.maxError, 1e-5) << what << " level " << level;
            EXPECT_TRUE(s.uvInDomain) << what;
            // Every edge gets at least its adaptive level, past 64 (K odd segment levels >= level / K).
            EXPECT_GE(float(e.maxSegments), (level > 0 ? level : needed) * 0.999f) << what;
        }
    }
}

void addPlanarUv(PatchTable& t) {
    PatchAttribute uv{"uv", 2, {}};
    const uint32_t n = isTrianglePatch(t.type) ? 3 : 16;
    for (uint32_t p = 0; p < t.patchCount(); ++p) {
        const glm::dvec4 first = t.controlPoints[isTrianglePatch(t.type) ? cornerKey(t, p, 0) : t.controlIndices[16 * p]];
        const double shift = first.z / first.w < 0 ? 1.0 : 0.0;
        for (uint32_t i = 0; i < n; ++i) {
            const uint32_t k = isTrianglePatch(t.type) ? cornerKey(t, p, int(i)) : t.controlIndices[16 * p + i];
            const glm::dvec3 x = glm::dvec3(t.controlPoints[k]) / t.controlPoints[k].w;
            uv.values.push_back(0.5 + 0.4 * x.x + shift);
            uv.values.push_back(0.5 + 0.4 * x.y);
        }
    }
    t.attributes.push_back(uv);
}

// A smooth bumpy 16 x 16 height texture (not constant along any texel row or column).
Image bumpyHeight() {
    Image image;
    image.width = image.height = 16;
    for (uint32_t y = 0; y < 16; ++y)
        for (uint32_t x = 0; x < 16; ++x) {
            const uint8_t g = uint8_t(127.5 + 120 * std::sin(0.9 * x) * std::cos(0.7 * y + 0.3 * x));
            image.rgba.insert(image.rgba.end(), {g, g, g, 255});
        }
    return image;
}

// Displaced edges and corners are computed from the owner patch's data (quintess_displace.glsl),
// so both sides agree bit for bit, across the UV seam too.
TEST_F(SharedEdgesTest, DisplacedEdgesAreBitIdenticalAlsoAcrossUvSeams) {
    const Image height = bumpyHeight();
    Result<PatchTable> t = meshPatches("cgal_sphere966.obj", {});
    ASSERT_TRUE(t.ok()) << t.error().message;
    addPlanarUv(*t);
    const Displacement d{&height, 0.05, 0.5};
    expectBitExact(*t, "sphere966 quintic displaced", 0.8f, &d);
    PatchTable torus = closedBBTorus(16, 24, 3.2);
    addPlanarUv(torus);
    expectBitExact(torus, "BB torus 16x24 displaced", 0.9f, &d);
}

} // namespace
} // namespace quintess::test
