// Tessellation pipelines against the CPU evaluator: every vertex the TES produced is compared
// with evaluatePatch at the same (patch, u, v) (position, normal, first and second derivatives);
// edge-level order; watertight shared edges.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <array>

#include <glm/gtc/matrix_transform.hpp>

#include "quintess/g1_quintic.h"
#include "quintess/mesh.h"
#include "quintess/mesh_generators.h"
#include "quintess/vk_tessellation.h"
#include "vk_test_util.h"

namespace quintess::test {
namespace {

/// The local construction (Gregory triangles) of loop_toroidal_tet, a closed genus-3 mesh.
Result<PatchTable> localToroidalTet() {
    Result<TriangleMesh> mesh = readMesh(std::string(QUINTESS_TEST_DATA_DIR) + "/meshes/loop_toroidal_tet.obj");
    if (!mesh) return mesh.error();
    G1Options local;
    local.construction = G1Construction::Local;
    return buildG1Patches(*mesh, local);
}

struct TessFigures {
    size_t vertices = 0;
    double position = 0, normalAngle = 0;
    // Largest derivative error, of each point against the CPU, over the same patch's largest
    // CPU derivative of that order (first: du, dv; second: duu, duv, dvv) at the captured points.
    double firstDerivative = 0, secondDerivative = 0;
};

double largestLength(std::initializer_list<glm::dvec3> vs) {
    double m = 0;
    for (const glm::dvec3& v : vs) m = std::max(m, glm::length(v));
    return m;
}

glm::dvec3 xyz(const gpu::vec4& v) { return glm::dvec3(v.x, v.y, v.z); }

class TessellationTest : public test::VulkanTest {
protected:
    void SetUp() override {
        test::VulkanTest::SetUp();
        ASSERT_NE(ctx, nullptr);
        Result<OffscreenTarget> t = createOffscreenTarget(*ctx, 128, 128);
        ASSERT_TRUE(t.ok()) << t.error().message;
        target = std::move(*t);
    }
    void TearDown() override {
        if (ctx) destroyOffscreenTarget(*ctx, target);
        test::VulkanTest::TearDown();
    }

    std::vector<gpu::GpuTessVertex> run(const PatchTable& table, const TessellationParams& params) {
        Result<TessCapture> c = prepareCapture(*ctx, table);
        EXPECT_TRUE(c.ok()) << (c.ok() ? "" : c.error().message);
        if (!c) return {};
        Result<std::vector<gpu::GpuTessVertex>> v = c->capture(*ctx, target, params);
        EXPECT_TRUE(v.ok()) << (v.ok() ? "" : v.error().message);
        return v ? std::move(*v) : std::vector<gpu::GpuTessVertex>{};
    }

    TessFigures compareWithCpu(const PatchTable& table, const std::vector<gpu::GpuTessVertex>& vs, const char* what) {
        TessFigures f;
        f.vertices = vs.size();
        const double diag = boundingBox(table).diagonal();
        std::vector<PatchSample> cpu(vs.size());
        std::vector<double> first(table.patchCount(), 0.0), second(table.patchCount(), 0.0);
        for (size_t i = 0; i < vs.size(); ++i) {
            const gpu::GpuTessVertex& r = vs[i];
            EXPECT_LT(r.patchIndex, table.patchCount());
            if (r.patchIndex >= table.patchCount()) continue;
            cpu[i] = evaluatePatch(table, {r.patchIndex, double(r.u), double(r.v)}, 2);
            const PatchSample& s = cpu[i];
            first[r.patchIndex] = std::max(first[r.patchIndex], largestLength({s.du, s.dv}));
            second[r.patchIndex] = std::max(second[r.patchIndex], largestLength({s.duu, s.duv, s.dvv}));
        }
        for (size_t i = 0; i < vs.size(); ++i) {
            const gpu::GpuTessVertex& r = vs[i];
            if (r.patchIndex >= table.patchCount()) continue;
            const PatchSample& s = cpu[i];
            f.position = std::max(f.position, glm::length(s.position - glm::dvec3(glm::vec3(r.position))) / diag);
            if (table.type != PatchType::BBCurve)
                f.normalAngle = std::max(f.normalAngle, test::angleBetween(s.normal, glm::dvec3(glm::vec3(r.normal))));
            const double e1 = largestLength({s.du - xyz(r.du), s.dv - xyz(r.dv)});
            const double e2 = largestLength({s.duu - xyz(r.duu), s.duv - xyz(r.duv), s.dvv - xyz(r.dvv)});
            f.firstDerivative = std::max(f.firstDerivative, e1 / std::max(first[r.patchIndex], 1e-300));
            f.secondDerivative = std::max(f.secondDerivative, e2 / std::max(second[r.patchIndex], 1e-300));
        }
        std::printf("[ figures  ] %s: %zu TES vertices, max position error %.3g of bbox diag, max normal "
                    "angle %.3g rad, derivative errors per patch: first %.3g, second %.3g\n",
                    what, f.vertices, f.position, f.normalAngle, f.firstDerivative, f.secondDerivative);
        return f;
    }

    OffscreenTarget target;
};

TEST_F(TessellationTest, QuinticTrianglesUniformMatchCpu) {
    const PatchTable t = test::randomQuinticTable(6, 17);
    TessellationParams p;
    p.viewProjection = orthoScale(0.5f);
    p.viewport = {128, 128};
    p.uniformLevel = 9;
    const auto vs = run(t, p);
    const TessFigures f = compareWithCpu(t, vs, "quintic, uniform level 9");
    // Level 9 triangle: rings of 27, 21, 15, 9, 3 vertices = 75 per patch.
    EXPECT_EQ(f.vertices, 6u * 75u);
    EXPECT_LE(f.position, 1e-5);
    EXPECT_LE(f.normalAngle, 1e-4);
    EXPECT_LE(f.firstDerivative, 1e-6);  // measured 1.44e-7 (lavapipe)
    EXPECT_LE(f.secondDerivative, 1e-6); // measured 1.48e-7
    for (const auto& r : vs) expectParametersAtTessCoord(r);
}

// Gregory triangles on the triangle pipeline: random nets (each corner's twist copies far apart)
// and the local construction of a closed mesh, uniform and adaptive levels.
TEST_F(TessellationTest, GregoryTrianglesUniformAndAdaptiveMatchCpu) {
    const PatchTable random = test::randomGregoryTable(6, 18);
    Result<PatchTable> tet = localToroidalTet();
    ASSERT_TRUE(tet.ok()) << tet.error().message;
    TessellationParams p;
    p.viewport = {128, 128};
    p.uniformLevel = 9;
    p.viewProjection = orthoScale(0.5f);
    const auto vs = run(random, p);
    const TessFigures f = compareWithCpu(random, vs, "Gregory, uniform level 9");
    EXPECT_EQ(f.vertices, 6u * 75u); // as for quintics: 75 vertices per level-9 triangle
    EXPECT_LE(f.position, 1e-5);
    EXPECT_LE(f.normalAngle, 1e-4);
    EXPECT_LE(f.firstDerivative, 1e-6);  // measured 1.88e-7 (lavapipe)
    EXPECT_LE(f.secondDerivative, 1e-6); // measured 1.54e-7
    for (const auto& r : vs) expectParametersAtTessCoord(r);
    p.viewProjection = orthoScale(0.25f);
    p.adaptivePixels = 2.0f;
    const TessFigures a = compareWithCpu(*tet, run(*tet, p), "Gregory, local toroidal tet, adaptive 2 px");
    EXPECT_GT(a.vertices, tet->patchCount() * 3u);
    EXPECT_LE(a.position, 1e-5);
    EXPECT_LE(a.normalAngle, 1e-4);
    EXPECT_LE(a.firstDerivative, 2e-6);  // measured 3.24e-7
    EXPECT_LE(a.secondDerivative, 2e-6); // measured 4.57e-7
}

TEST_F(TessellationTest, RationalBBSurfaceUniformAndAdaptiveMatchCpu) {
    const PatchTable t = test::randomBBSurfaceTable(7, 8, 12);
    TessellationParams p;
    p.viewProjection = orthoScale(0.2f, {-0.7f, -0.6f});
    p.viewport = {128, 128};
    p.uniformLevel = 7;
    const TessFigures u = compareWithCpu(t, run(t, p), "BB surface, uniform level 7");
    EXPECT_EQ(u.vertices, t.patchCount() * 64u); // 8 x 8 grid per quad
    EXPECT_LE(u.position, 1e-5);
    EXPECT_LE(u.normalAngle, 1e-4);
    // The rational quotient in float: larger than for the polynomial triangles.
    EXPECT_LE(u.firstDerivative, 1e-5);  // measured 1.63e-6 (lavapipe)
    EXPECT_LE(u.secondDerivative, 1e-5); // measured 1.68e-6
    p.adaptivePixels = 2.0f;
    const TessFigures a = compareWithCpu(t, run(t, p), "BB surface, adaptive 2 px");
    EXPECT_GT(a.vertices, 0u);
    EXPECT_LE(a.position, 1e-5);
    EXPECT_LE(a.normalAngle, 1e-4);
    EXPECT_LE(a.firstDerivative, 1e-5);  // measured 2.0e-6
    EXPECT_LE(a.secondDerivative, 1e-5); // measured 2.57e-6
}

TEST_F(TessellationTest, RationalBBCurveIsolinesMatchCpu) {
    const PatchTable t = test::randomBBCurveTable(12, 3);
    TessellationParams p;
    p.viewProjection = orthoScale(0.15f, {-0.8f, 0.0f});
    p.viewport = {128, 128};
    p.uniformLevel = 9;
    const TessFigures f = compareWithCpu(t, run(t, p), "BB curve isolines, level 9");
    EXPECT_EQ(f.vertices, t.patchCount() * 10u);
    EXPECT_LE(f.position, 1e-5);
    EXPECT_LE(f.firstDerivative, 1e-5);  // measured 1.6e-6 (lavapipe)
    EXPECT_LE(f.secondDerivative, 1.5e-5); // measured 3.53e-6
}

/// Expected vertex count on an edge of level `level` with fractional_odd_spacing:
/// the level rounds up to the next odd integer n, giving n segments.
uint32_t oddSpacingVertices(double level) {
    int n = int(std::ceil(level - 1e-9));
    if (n % 2 == 0) ++n;
    return uint32_t(n + 1);
}

double polygonPixels(const std::vector<glm::dvec4>& pts, double pixelsPerUnit) {
    double len = 0;
    for (size_t i = 0; i + 1 < pts.size(); ++i)
        len += glm::length(glm::dvec3(pts[i + 1]) / pts[i + 1].w - glm::dvec3(pts[i]) / pts[i].w);
    return len * pixelsPerUnit;
}

// Where Vulkan's edge order bites: give each edge of one triangle a different adaptive level
// and count the vertices on our edges v = 0 (edge 0), u + v = 1 (edge 1), u = 0 (edge 2).
TEST_F(TessellationTest, TriangleEdgeLevelsLandOnOurEdges) {
    PatchTable t;
    t.type = PatchType::QuinticTriangle;
    // A flat linear net over the triangle (0,0), (2,0), (0,1): edge lengths 2, sqrt 5, 1.
    for (uint32_t k = 0; k <= 5; ++k)
        for (uint32_t j = 0; j + k <= 5; ++j) {
            t.controlPoints.push_back({0.4 * j, 0.2 * k, 0.0, 1.0});
            t.controlIndices.push_back(uint32_t(t.controlIndices.size()));
        }
    TessellationParams p;
    p.viewProjection = orthoScale(0.4f, {-0.4f, -0.2f});
    p.viewport = {100, 100};
    p.adaptivePixels = 3.7f; // levels ~10.8, 12.1, 5.4: away from the odd integers where rounding flips
    const auto vs = run(t, p);
    const double ppu = 0.4 * 50; // pixels per world unit
    auto edge = [&](auto pick) {
        std::vector<glm::dvec4> pts;
        for (int i = 0; i <= 5; ++i) pts.push_back(t.controlPoints[pick(i)]);
        return polygonPixels(pts, ppu) / p.adaptivePixels;
    };
    const double l0 = edge([](int i) { return quinticIndex(i, 0); });
    const double l1 = edge([](int i) { return quinticIndex(5 - i, i); });
    const double l2 = edge([](int i) { return quinticIndex(0, i); });
    std::map<int, std::set<float>> onEdge;
    for (const auto& r : vs) {
        if (r.v == 0.0f) onEdge[0].insert(r.u);
        if (std::abs(r.tessCoord.z) <= 1e-7f) onEdge[1].insert(r.v);
        if (r.u == 0.0f) onEdge[2].insert(r.v);
    }
    std::printf("[ figures  ] edge levels %.3f %.3f %.3f -> vertices %zu %zu %zu\n", l0, l1, l2,
                onEdge[0].size(), onEdge[1].size(), onEdge[2].size());
    EXPECT_EQ(onEdge[0].size(), oddSpacingVertices(l0));
    EXPECT_EQ(onEdge[1].size(), oddSpacingVertices(l1));
    EXPECT_EQ(onEdge[2].size(), oddSpacingVertices(l2));
    EXPECT_NE(oddSpacingVertices(l0), oddSpacingVertices(l2));
}

TEST_F(TessellationTest, QuadEdgeLevelsLandOnOurEdges) {
    // A flat BB grid whose four boundary curves (row 1, row 2, column 1, column 2) have
    // different lengths: spacing grows with the column and the row.
    PatchTable t;
    t.type = PatchType::BBSurface;
    const double xs[4] = {0.0, 1.0, 3.0, 4.0}, ys[4] = {0.0, 0.5, 2.0, 2.5};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            t.controlPoints.push_back({xs[c] * (1.0 + 0.2 * r), ys[r] * (1.0 + 0.5 * c), 0.0, 1.0});
            t.controlIndices.push_back(uint32_t(4 * r + c));
        }
    TessellationParams p;
    p.viewProjection = orthoScale(0.15f, {-0.6f, -0.5f});
    p.viewport = {100, 100};
    p.adaptivePixels = 3.0f;
    const auto vs = run(t, p);
    const double ppu = 0.15 * 50;
    auto level = [&](int a, int b, int c, int d) {
        return polygonPixels({t.controlPoints[a], t.controlPoints[b], t.controlPoints[c], t.controlPoints[d]}, ppu) /
               p.adaptivePixels;
    };
    const double u0 = level(1, 5, 9, 13), v0 = level(4, 5, 6, 7), u1 = level(2, 6, 10, 14), v1 = level(8, 9, 10, 11);
    std::map<int, std::set<float>> e;
    for (const auto& r : vs) {
        if (r.u == 0.0f) e[0].insert(r.v);
        if (r.v == 0.0f) e[1].insert(r.u);
        if (r.u == 1.0f) e[2].insert(r.v);
        if (r.v == 1.0f) e[3].insert(r.u);
    }
    std::printf("[ figures  ] quad levels u0 %.2f v0 %.2f u1 %.2f v1 %.2f -> vertices %zu %zu %zu %zu\n", u0, v0, u1,
                v1, e[0].size(), e[1].size(), e[2].size(), e[3].size());
    EXPECT_EQ(e[0].size(), oddSpacingVertices(u0));
    EXPECT_EQ(e[1].size(), oddSpacingVertices(v0));
    EXPECT_EQ(e[2].size(), oddSpacingVertices(u1));
    EXPECT_EQ(e[3].size(), oddSpacingVertices(v1));
}

/// Positions of the vertices of `patch` on the edge selected by `onEdge`, and the largest
/// distance from each to the nearest one in `other`.
double maxGap(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
    double worst = 0;
    for (const glm::dvec3& p : a) {
        double best = 1e30;
        for (const glm::dvec3& q : b) best = std::min(best, glm::length(p - q));
        worst = std::max(worst, best);
    }
    return worst;
}

// Neighbouring BB patches share an edge curve (row/column of shared control points): with
// adaptive fractional levels, every vertex on one side has a partner on the other side.
TEST_F(TessellationTest, AdaptiveBBSurfaceIsWatertight) {
    const PatchTable t = test::randomBBSurfaceTable(6, 6, 31);
    const uint32_t patchCols = 3; // (6-3) x (6-3) patches, row-major
    TessellationParams p;
    p.viewProjection = orthoScale(0.25f, {-0.6f, -0.6f});
    p.viewport = {128, 128};
    p.adaptivePixels = 1.5f;
    const auto vs = run(t, p);
    const double diag = boundingBox(t).diagonal();
    std::map<uint32_t, std::vector<glm::dvec3>> right, left, top, bottom;
    for (const auto& r : vs) {
        const glm::dvec3 pos(glm::vec3(r.position));
        if (r.u == 1.0f) right[r.patchIndex].push_back(pos);
        if (r.u == 0.0f) left[r.patchIndex].push_back(pos);
        if (r.v == 1.0f) top[r.patchIndex].push_back(pos);
        if (r.v == 0.0f) bottom[r.patchIndex].push_back(pos);
    }
    double worst = 0;
    size_t edges = 0;
    for (uint32_t patch = 0; patch < t.patchCount(); ++patch) {
        const uint32_t row = patch / patchCols, col = patch % patchCols;
        if (col + 1 < patchCols) {
            const uint32_t n = patch + 1;
            EXPECT_EQ(right[patch].size(), left[n].size()) << "patch " << patch;
            worst = std::max({worst, maxGap(right[patch], left[n]), maxGap(left[n], right[patch])});
            ++edges;
        }
        if (row + 1 < t.patchCount() / patchCols) {
            const uint32_t n = patch + patchCols;
            EXPECT_EQ(top[patch].size(), bottom[n].size()) << "patch " << patch;
            worst = std::max({worst, maxGap(top[patch], bottom[n]), maxGap(bottom[n], top[patch])});
            ++edges;
        }
    }
    std::printf("[ figures  ] %zu shared BB edges, adaptive: max gap %.3g of bbox diag\n", edges, worst / diag);
    EXPECT_EQ(edges, 12u);
    EXPECT_LE(worst, 1e-6 * diag);
}

// Two quintic patches sharing an edge's six control points (stored once): A's edge v = 0 at
// u = s is B's edge u = 0 at v = 1 - s. Adaptive levels must give coincident vertices.
TEST_F(TessellationTest, AdaptiveQuinticSharedEdgeIsWatertight) {
    PatchTable t = test::randomQuinticTable(2, 44);
    for (uint32_t k = 0; k <= 5; ++k)
        t.controlIndices[21 + quinticIndex(0, k)] = t.controlIndices[quinticIndex(5 - k, 0)];
    TessellationParams p;
    p.viewProjection = orthoScale(0.4f);
    p.viewport = {128, 128};
    p.adaptivePixels = 1.0f;
    const auto vs = run(t, p);
    std::vector<glm::dvec3> a, b;
    for (const auto& r : vs) {
        if (r.patchIndex == 0 && r.v == 0.0f) a.push_back(glm::dvec3(glm::vec3(r.position)));
        if (r.patchIndex == 1 && r.u == 0.0f) b.push_back(glm::dvec3(glm::vec3(r.position)));
    }
    const double diag = boundingBox(t).diagonal();
    const double gap = std::max(maxGap(a, b), maxGap(b, a));
    std::printf("[ figures  ] quintic shared edge: %zu / %zu vertices, max gap %.3g of bbox diag\n", a.size(),
                b.size(), gap / diag);
    EXPECT_EQ(a.size(), b.size());
    EXPECT_GT(a.size(), 3u);
    EXPECT_LE(gap, 1e-6 * diag);
}

} // namespace
} // namespace quintess::test

namespace quintess::test {
namespace {

/// A tetrahedron of four flat quintic patches whose boundary control points are stored once.
PatchTable closedQuinticTetrahedron() {
    const glm::dvec3 V[4] = {{1, 1, 1}, {-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}};
    const int faces[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    PatchTable t;
    t.type = PatchType::QuinticTriangle;
    std::map<std::array<long long, 3>, uint32_t> index;
    for (const auto& f : faces)
        for (uint32_t k = 0; k <= 5; ++k)
            for (uint32_t j = 0; j + k <= 5; ++j) {
                const uint32_t i = 5 - j - k;
                const glm::dvec3 p = (double(i) * V[f[0]] + double(j) * V[f[1]] + double(k) * V[f[2]]) / 5.0;
                const std::array<long long, 3> key = {std::llround(p.x * 1e6), std::llround(p.y * 1e6), std::llround(p.z * 1e6)};
                auto [it, inserted] = index.emplace(key, uint32_t(t.controlPoints.size()));
                if (inserted) t.controlPoints.push_back({p, 1.0});
                t.controlIndices.push_back(it->second);
            }
    return t;
}

/// Number of undirected edges used by other than exactly two triangles.
size_t openEdges(const TessellatedMesh& m) {
    // Sorted edge keys rather than a map: millions of triangles at level 16.
    std::vector<uint64_t> edges;
    edges.reserve(m.indices.size());
    for (size_t f = 0; f + 2 < m.indices.size(); f += 3)
        for (int e = 0; e < 3; ++e) {
            const uint32_t a = m.indices[f + e], b = m.indices[f + (e + 1) % 3];
            edges.push_back(uint64_t(std::min(a, b)) << 32 | std::max(a, b));
        }
    std::sort(edges.begin(), edges.end());
    size_t open = 0;
    for (size_t i = 0; i < edges.size();) {
        size_t j = i;
        while (j < edges.size() && edges[j] == edges[i]) ++j;
        open += j - i != 2;
        i = j;
    }
    return open;
}

class TessellatedMeshTest : public test::VulkanTest {
protected:
    /// Uniform `level`, the BB tori's view.
    static TessellationParams uniform(float level) {
        TessellationParams p;
        p.viewProjection = orthoScale(0.3f);
        p.uniformLevel = level;
        return p;
    }
    TessellatedMesh tessellate(const PatchTable& table, const TessellationParams& p) {
        const GpuTessellator* tess = capturePipeline(table.type);
        TessellatedMesh mesh;
        if (tess) {
            Result<TessellatedMesh> m = tessellateToMesh(*ctx, *tess, table, p, 1e-6 * boundingBox(table).diagonal());
            EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
            if (m) mesh = std::move(*m);
        }
        return mesh;
    }
    // One primitive-capture pipeline per patch type: lavapipe takes seconds to compile one, and
    // the closed-mesh tests tessellate dozens of tables.
    const GpuTessellator* capturePipeline(PatchType type) {
        auto found = pipelines.find(type);
        if (found != pipelines.end()) return &found->second;
        TessellationPipelineOptions o;
        o.type = type;
        o.capturePrimitives = true;
        Result<GpuTessellator> tess = createGpuTessellator(*ctx, o);
        EXPECT_TRUE(tess.ok()) << (tess.ok() ? "" : tess.error().message);
        if (!tess) return nullptr;
        return &pipelines.emplace(type, std::move(*tess)).first->second;
    }
    void TearDown() override {
        if (ctx)
            for (auto& [type, tess] : pipelines) destroyGpuTessellator(*ctx, tess);
        pipelines.clear();
        test::VulkanTest::TearDown();
    }
    std::map<PatchType, GpuTessellator> pipelines;
};

TEST_F(TessellatedMeshTest, ClosedBBTorusWeldsToClosedMesh) {
    const PatchTable t = closedBBTorus(8, 12);
    TessellationParams p;
    p.viewProjection = orthoScale(0.3f);
    p.viewport = {512, 512};
    p.uniformLevel = 5;
    const TessellatedMesh u = tessellate(t, p);
    EXPECT_EQ(u.indices.size() / 3, t.patchCount() * 5u * 5u * 2u);
    EXPECT_EQ(openEdges(u), 0u);
    p.viewport = {256, 256};
    p.adaptivePixels = 3.0f;
    const TessellatedMesh a = tessellate(t, p);
    std::printf("[ figures  ] BB torus: uniform 5 -> %zu triangles, %zu vertices; adaptive 3 px -> %zu "
                "triangles, %zu vertices, %zu open edges (%zu of %zu captured primitives were repeats)\n",
                u.indices.size() / 3, u.positions.size(), a.indices.size() / 3, a.positions.size(), openEdges(a),
                a.duplicatePrimitives, a.capturedPrimitives);
    EXPECT_GT(a.indices.size(), 0u);
    EXPECT_EQ(openEdges(a), 0u);
    // Euler characteristic of a torus: V - E + F = 0.
    const size_t F = a.indices.size() / 3, E = 3 * F / 2;
    EXPECT_EQ(long(a.positions.size()) - long(E) + long(F), 0);
}

// More than 65536 tessellated vertices in total: on lavapipe one draw of them all hands the
// geometry stage aliased vertices (tessellateToMesh draws in batches to avoid it).
TEST_F(TessellatedMeshTest, ManyVerticesStayClosed) {
    const PatchTable t = closedBBTorus(6, 8);
    const TessellatedMesh m = tessellate(t, uniform(41));
    std::printf("[ figures  ] BB torus level 41: %zu triangles, %zu vertices, %zu open edges\n",
                m.indices.size() / 3, m.positions.size(), openEdges(m));
    EXPECT_EQ(m.indices.size() / 3, t.patchCount() * 41u * 41u * 2u);
    EXPECT_EQ(m.positions.size(), t.patchCount() * 41u * 41u);
    EXPECT_EQ(openEdges(m), 0u);
}

// Levels past 64 (patches drawn as K x K sub-patches): the welded mesh is closed by index, with
// the topology of a sphere or torus, and has exactly K^2 times the triangles of one sub-patch
// level (K times the segments for curves): every lattice point, patch edge and interior
// sub-edge is shared.
TEST_F(TessellatedMeshTest, SplitPatchesStayClosedPastLevel64) {
    struct Case {
        const char* what;
        PatchTable table;
        long euler;
        bool k3; // also K = 3 (slow: ~0.5M triangles)
    };
    Result<PatchTable> ico = icosahedronPatches(G1Construction::Global);
    ASSERT_TRUE(ico.ok()) << ico.error().message;
    Result<PatchTable> gregory = icosahedronPatches(G1Construction::Local);
    ASSERT_TRUE(gregory.ok()) << gregory.error().message;
    const Case cases[] = {{"icosahedron quintic", *ico, 2, true}, {"icosahedron Gregory", *gregory, 2, false},
                          {"BB torus 4x6", closedBBTorus(4, 6), 0, false}};
    // K = 2 segments of level 33, K = 3 of 43 (the odd level above 129 / 3).
    const std::array<uint32_t, 3> splits[] = {{66, 2, 33}, {129, 3, 43}};
    for (const Case& c : cases) {
        for (const auto& [level, k, segmentLevel] : splits) {
            if (k == 3 && !c.k3) continue;
            const size_t oneLevel = tessellate(c.table, uniform(float(segmentLevel))).indices.size() / 3;
            TessellationParams p = uniform(float(level));
            ASSERT_EQ(tessellationSplit(p), k);
            const TessellatedMesh m = tessellate(c.table, p);
            const size_t F = m.indices.size() / 3, E = 3 * F / 2;
            std::printf("[ figures  ] %s, level %u (K = %u): %zu triangles, %zu vertices, %zu open edges\n", c.what,
                        level, k, F, m.positions.size(), openEdges(m));
            EXPECT_EQ(F, size_t(k) * k * oneLevel) << c.what << " level " << level;
            EXPECT_EQ(openEdges(m), 0u) << c.what << " level " << level;
            EXPECT_EQ(long(m.positions.size()) - long(E) + long(F), c.euler) << c.what << " level " << level;
            EXPECT_EQ(m.duplicatePrimitives, 0u);
        }
    }
    // Adaptive levels past 64 (about 100: K = 2): sub-patches of one patch with edges of
    // different levels, whose interior sub-edges must still get one level from both sides.
    for (const Case& c : cases) {
        if (c.table.type == PatchType::GregoryTriangle) continue;
        TessellationParams adaptive;
        adaptive.viewProjection = orthoScale(0.35f);
        adaptive.viewport = {1024, 1024};
        adaptive.adaptivePixels = 16.0f; // then the pixels that ask for level 100
        adaptive.adaptivePixels *= adaptiveLevelNeeded(c.table, adaptive) / 100.0f;
        adaptive.maxLevel = adaptiveLevelNeeded(c.table, adaptive);
        ASSERT_EQ(tessellationSplit(adaptive), 2u) << c.what;
        const TessellatedMesh a = tessellate(c.table, adaptive);
        const size_t F = a.indices.size() / 3, E = 3 * F / 2;
        std::printf("[ figures  ] %s, adaptive %.3g px up to level %g (K = 2): %zu triangles, %zu open edges\n", c.what,
                    adaptive.adaptivePixels, adaptive.maxLevel, F, openEdges(a));
        EXPECT_GT(F, 0u);
        EXPECT_EQ(openEdges(a), 0u) << c.what;
        EXPECT_EQ(long(a.positions.size()) - long(E) + long(F), c.euler) << c.what;
    }

    const PatchTable curve = test::randomBBCurveTable(6, 3);
    const size_t segments = tessellate(curve, uniform(60)).indices.size() / 2;
    const TessellatedMesh split = tessellate(curve, uniform(120)); // K = 2 of 60
    EXPECT_EQ(split.indices.size() / 2, 2 * segments);
    // A polyline: every vertex but the two ends in two segments.
    EXPECT_EQ(split.positions.size(), split.indices.size() / 2 + 1);
}

// What adaptive levels ask for, on the CPU: the longest projected boundary polygon / pixels, over
// the edges in view only.
TEST(TessellationSplit, AdaptiveLevelNeededCountsTheEdgesInView) {
    Result<PatchTable> ico = icosahedronPatches(G1Construction::Global);
    ASSERT_TRUE(ico.ok()) << ico.error().message;
    TessellationParams p;
    p.viewProjection = orthoScale(0.35f);
    p.viewport = {1024, 1024};
    p.adaptivePixels = 2.0f;
    const float all = adaptiveLevelNeeded(*ico, p);
    EXPECT_GT(all, 64.0f);
    p.adaptivePixels = 4.0f; // segments twice as long: half the level
    EXPECT_NEAR(adaptiveLevelNeeded(*ico, p), all / 2, 1e-3 * all);
    p.viewProjection = orthoScale(0.35f, {5.0f, 0.0f}); // every point right of the frustum
    EXPECT_EQ(adaptiveLevelNeeded(*ico, p), 1.0f);
    p.adaptivePixels = 0.0f; // uniform: the uniform level
    p.uniformLevel = 12.0f;
    EXPECT_EQ(adaptiveLevelNeeded(*ico, p), 12.0f);
}

TEST(TessellationSplit, OneUpTo64ThenSegmentsOf63) {
    TessellationParams p;
    const std::pair<float, uint32_t> uniform[] = {{1, 1}, {64, 1}, {64.5f, 2}, {126, 2}, {127, 3}, {1008, 16}, {5000, 16}};
    for (const auto& [level, k] : uniform) {
        p.uniformLevel = level;
        EXPECT_EQ(tessellationSplit(p), k) << level;
    }
    p.uniformLevel = 200; // adaptive levels go by maxLevel
    p.adaptivePixels = 4;
    EXPECT_EQ(tessellationSplit(p), 1u);
    p.maxLevel = 190;
    EXPECT_EQ(tessellationSplit(p), 4u);
    EXPECT_EQ(tessellationSubPatches(4, PatchType::QuinticTriangle), 16u);
    EXPECT_EQ(tessellationSubPatches(4, PatchType::BBSurface), 16u);
    EXPECT_EQ(tessellationSubPatches(4, PatchType::BBCurve), 4u);
    EXPECT_EQ(tessellationPushConstants(p, PatchType::QuinticTriangle).viewport.z,
              float(QUINTESS_TESS_FLAG_FRUSTUM | (3u << QUINTESS_TESS_SPLIT_SHIFT)));
}

// A device whose maxStorageBufferRange holds fewer primitives than the tessellation produces
// (lavapipe's 128 MiB at level 16 on a 5k-face mesh): tessellateToMesh captures the patches in
// groups, one submission each, and gets the same closed mesh.
TEST_F(TessellatedMeshTest, CapturesInGroupsWithinTheStorageBufferRange) {
    const PatchTable t = closedBBTorus(8, 12);
    const TessellationParams p = uniform(5);
    const TessellatedMesh whole = tessellate(t, p);
    const VkPhysicalDeviceLimits real = ctx->info.limits;
    // 1000 primitives per binding, 4800 in all: 14 groups of 7 patches at the estimate.
    ctx->info.limits.maxStorageBufferRange = uint32_t(16 + 1000 * sizeof(gpu::GpuTessPrimitive));
    const TessellatedMesh grouped = tessellate(t, p);
    ctx->info.limits = real;
    EXPECT_EQ(grouped.capturedPrimitives, t.patchCount() * 5u * 5u * 2u);
    EXPECT_EQ(grouped.indices.size(), whole.indices.size());
    EXPECT_EQ(grouped.positions.size(), whole.positions.size());
    EXPECT_EQ(openEdges(grouped), 0u);
}

// Every closed input tessellates to a mesh closed by index (each edge in exactly two
// triangles) at uniform levels 1, 2, 5, 16 and adaptive 40, 8, 3 px: the shared meshes and CGAL
// scans (fandisk, welded by distance, left 12 open edges at adaptive 8), quintic (global
// construction), Gregory (local construction) and BB patches. Fandisk at level 16 is its own
// test (FandiskAtLevel16IsClosedByIndex), for its size.
TEST_F(TessellatedMeshTest, ClosedMeshesStayClosedByIndexAtEveryLevel) {
    struct Input {
        std::string name;
        PatchTable table;
        long euler;
        bool level16 = true;
        float viewport = 256; // pixels, for the adaptive levels
    };
    std::vector<Input> inputs;
    auto g1 = [&](const char* file, G1Construction c, long euler, bool level16 = true) {
        Result<TriangleMesh> mesh = readMesh(std::string(QUINTESS_TEST_DATA_DIR) + "/meshes/" + file);
        ASSERT_TRUE(mesh.ok()) << mesh.error().message;
        G1Options o;
        o.construction = c;
        Result<PatchTable> t = buildG1Patches(*mesh, o);
        ASSERT_TRUE(t.ok()) << t.error().message;
        inputs.push_back({std::string(file) + (c == G1Construction::Local ? " (local)" : ""), *t, euler, level16});
    };
    g1("loop_toroidal_tet.obj", G1Construction::Global, -4);
    g1("loop_toroidal_tet.obj", G1Construction::Local, -4);
    g1("cgal_sphere966.obj", G1Construction::Global, 2);
    g1("cgal_joint.off", G1Construction::Global, -2);
    g1("cgal_anchor.off", G1Construction::Local, -6);
    g1("cgal_fandisk.off", G1Construction::Local, 2, false);
    inputs.push_back({"BB torus", closedBBTorus(8, 12), 0, true, 256});
    struct Setting {
        float level, adaptive;
    };
    const Setting settings[] = {{1, 0}, {2, 0}, {5, 0}, {16, 0}, {0, 40}, {0, 8}, {0, 3}};
    for (const Input& in : inputs) {
        const BoundingBox box = boundingBox(in.table);
        const float scale = float(1.8 / box.diagonal());
        const glm::vec3 centre = glm::vec3((box.min + box.max) * 0.5);
        for (const Setting& s : settings) {
            if (s.level == 16 && !in.level16) continue;
            TessellationParams p;
            p.viewProjection = orthoScale(scale) * glm::translate(glm::mat4(1.0f), -centre);
            p.viewport = {in.viewport, in.viewport};
            p.uniformLevel = s.level > 0 ? s.level : 1.0f;
            p.adaptivePixels = s.adaptive;
            const TessellatedMesh m = tessellate(in.table, p);
            const size_t open = openEdges(m), F = m.indices.size() / 3;
            std::printf("[ figures  ] %s, %s %g: %zu triangles, %zu vertices, %zu open or overused edges\n",
                        in.name.c_str(), s.level > 0 ? "level" : "adaptive px", s.level > 0 ? s.level : s.adaptive, F,
                        m.positions.size(), open);
            EXPECT_GT(F, 0u);
            EXPECT_EQ(open, 0u) << in.name << " level " << s.level << " adaptive " << s.adaptive;
            EXPECT_EQ(long(m.positions.size()) - long(3 * F / 2) + long(F), in.euler) << in.name;
        }
    }
}

// Fandisk (12,946 faces, local construction) at uniform level 16: 5.6M triangles through
// captures in groups within lavapipe's storage-buffer range, closed by index, Euler
// characteristic 2, and exactly the triangles of level 17 (odd) per patch.
TEST_F(TessellatedMeshTest, FandiskAtLevel16IsClosedByIndex) {
    Result<TriangleMesh> mesh = readMesh(std::string(QUINTESS_TEST_DATA_DIR) + "/meshes/cgal_fandisk.off");
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    G1Options o;
    o.construction = G1Construction::Local;
    Result<PatchTable> t = buildG1Patches(*mesh, o);
    ASSERT_TRUE(t.ok()) << t.error().message;
    const BoundingBox box = boundingBox(*t);
    TessellationParams p;
    p.viewProjection = orthoScale(float(1.8 / box.diagonal())) *
                       glm::translate(glm::mat4(1.0f), -glm::vec3((box.min + box.max) * 0.5));
    p.viewport = {256, 256};
    p.uniformLevel = 16;
    const TessellatedMesh m = tessellate(*t, p);
    const size_t F = m.indices.size() / 3, open = openEdges(m);
    std::printf("[ figures  ] fandisk (local), level 16: %zu triangles, %zu vertices, %zu open or overused edges\n", F,
                m.positions.size(), open);
    EXPECT_EQ(F, size_t(t->patchCount()) * 433u); // 1.5 (17^2 - 1) + 1 triangles per patch
    EXPECT_EQ(open, 0u);
    EXPECT_EQ(long(m.positions.size()) - long(3 * F / 2) + long(F), 2);
}

// The BB torus at adaptive levels just above 1 (40 px in 256 px): where a quad patch's inner
// level in one direction came out 1 and the other above 1, the tessellator (treating 1 as
// 1 + eps) put an inner ring on the boundary in float, extra points along an edge that its
// neighbour did not have: 144 open edges, before the control stage raised such inner levels to 3.
TEST_F(TessellatedMeshTest, BBTorusAtLevelsJustAboveOneStaysClosed) {
    const PatchTable t = closedBBTorus(8, 12);
    const BoundingBox box = boundingBox(t);
    TessellationParams p;
    p.viewProjection = orthoScale(float(1.8 / box.diagonal())) *
                       glm::translate(glm::mat4(1.0f), -glm::vec3((box.min + box.max) * 0.5));
    p.viewport = {256, 256};
    p.adaptivePixels = 40;
    EXPECT_EQ(openEdges(tessellate(t, p)), 0u);
}

// The local construction's Gregory triangles share their boundary curves like quintics: the
// welded tessellation of a closed genus-3 mesh is closed (V - E + F = -4).
TEST_F(TessellatedMeshTest, LocalConstructionOfAClosedMeshWeldsToClosedMesh) {
    Result<PatchTable> t = localToroidalTet();
    ASSERT_TRUE(t.ok()) << t.error().message;
    ASSERT_EQ(t->type, PatchType::GregoryTriangle);
    TessellationParams p;
    p.viewProjection = orthoScale(0.2f);
    p.viewport = {512, 512};
    p.adaptivePixels = 4.0f;
    const TessellatedMesh m = tessellate(*t, p);
    std::printf("[ figures  ] local toroidal tet adaptive 4 px: %zu triangles, %zu vertices, %zu open edges\n",
                m.indices.size() / 3, m.positions.size(), openEdges(m));
    EXPECT_GT(m.indices.size() / 3, size_t(t->patchCount()) * 4);
    EXPECT_EQ(openEdges(m), 0u);
    const size_t F = m.indices.size() / 3, E = 3 * F / 2;
    EXPECT_EQ(long(m.positions.size()) - long(E) + long(F), -4);
}

TEST_F(TessellatedMeshTest, ClosedQuinticTetrahedronWeldsToClosedMesh) {
    const PatchTable t = closedQuinticTetrahedron();
    ASSERT_EQ(t.controlPoints.size(), 4u + 6u * 4u + 4u * 6u); // corners, edge interiors, face interiors
    TessellationParams p;
    p.viewProjection = orthoScale(0.3f, {0.05f, -0.02f});
    p.viewport = {512, 512};
    p.adaptivePixels = 4.0f;
    const TessellatedMesh m = tessellate(t, p);
    std::printf("[ figures  ] quintic tetrahedron adaptive 4 px: %zu triangles, %zu vertices, %zu open edges\n",
                m.indices.size() / 3, m.positions.size(), openEdges(m));
    EXPECT_GT(m.indices.size(), 12u);
    EXPECT_EQ(openEdges(m), 0u);
    const size_t F = m.indices.size() / 3, E = 3 * F / 2;
    EXPECT_EQ(long(m.positions.size()) - long(E) + long(F), 2); // a sphere
}

// The octahedron of the attribute tests (its equator is a UV seam: the lower half's u is the
// upper half's + 1) at uniform levels 3 and 5: the tessellated mesh stays closed by index, every
// corner's texture coordinate is the CPU's attribute at the corner's patch coordinate, and only
// the 4n vertices of the equator get a second texture coordinate, 1 further in u.
TEST_F(TessellatedMeshTest, UvSeamSplitsOnlyTheSeamVertices) {
    Result<TriangleMesh> mesh = readMesh(std::string(QUINTESS_TEST_DATA_DIR) + "/attributes/octahedron_uv.obj");
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    Result<PatchTable> t = buildG1Patches(*mesh);
    ASSERT_TRUE(t.ok()) << t.error().message;
    ASSERT_EQ(t->attributes.size(), 2u); // uv, color
    for (const float level : {3.0f, 5.0f}) {
        const size_t n = size_t(level);
        const TessellatedMesh m = tessellate(*t, uniform(level));
        ASSERT_EQ(m.cornerCoords.size(), m.indices.size());
        EXPECT_EQ(openEdges(m), 0u);
        // Corners, edge interiors and the inner rings' points (3 at level 3, 3 + 9 at level 5).
        const size_t inner = n == 3 ? 3 : 12;
        EXPECT_EQ(m.positions.size(), 6 + 12 * (n - 1) + 8 * inner);
        const std::vector<TessellatedAttribute> attrs = tessellatedAttributes(m, *t);
        ASSERT_EQ(attrs.size(), 2u);
        const TessellatedAttribute& uv = attrs[0];
        ASSERT_EQ(uv.name, "uv");
        ASSERT_EQ(uv.indices.size(), m.indices.size());
        EXPECT_EQ(uv.values.size() / 2, m.positions.size() + 4 * n) << "level " << level;
        EXPECT_EQ(attrs[1].values.size() / 4, m.positions.size()) << "colours have no seam";
        double worst = 0.0;
        std::vector<std::set<uint32_t>> entries(m.positions.size());
        for (size_t i = 0; i < m.indices.size(); ++i) {
            double expected[2];
            evaluateAttribute(*t, 0, m.cornerCoords[i], expected);
            for (int k = 0; k < 2; ++k) worst = std::max(worst, std::abs(uv.values[2 * size_t(uv.indices[i]) + k] - expected[k]));
            entries[m.indices[i]].insert(uv.indices[i]);
        }
        EXPECT_LE(worst, 1e-6);
        size_t split = 0;
        double seamZ = 0.0, seamShift = 0.0;
        for (size_t v = 0; v < entries.size(); ++v) {
            ASSERT_LE(entries[v].size(), 2u);
            if (entries[v].size() < 2) continue;
            ++split;
            seamZ = std::max(seamZ, std::abs(m.positions[v].z));
            const uint32_t a = *entries[v].begin(), b = *entries[v].rbegin();
            const double du = std::abs(uv.values[2 * size_t(a)] - uv.values[2 * size_t(b)]);
            seamShift = std::max({seamShift, std::abs(du - 1.0), std::abs(uv.values[2 * size_t(a) + 1] - uv.values[2 * size_t(b) + 1])});
        }
        std::printf("[ figures  ] octahedron uv level %zu: %zu vertices, %zu texture coordinates, %zu split, "
                    "|tex - CPU| <= %.2g\n", n, m.positions.size(), uv.values.size() / 2, split, worst);
        EXPECT_EQ(split, 4 * n);
        EXPECT_LE(seamZ, 1e-6) << "a split vertex off the equator";
        EXPECT_LE(seamShift, 1e-6);
    }
}

} // namespace
} // namespace quintess::test
