// The CLI's Vulkan paths, run as a subprocess: `quintess eval --device vulkan` against
// `--device cpu`, `quintess tessellate` giving a closed mesh for a closed surface, and eval
// failing cleanly when the device memory (QUINTESS_DEVICE_MEMORY_LIMIT) is exhausted.
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sys/wait.h>
#include <sstream>
#include <string>

#include <algorithm>
#include <unistd.h>

#include "cli/cli_runner.h"
#include "quintess/mesh.h"
#include "vk_test_util.h"

namespace quintess::test {
namespace {

// `env`: variable assignments put before the command ("NAME=value ...").
std::string run(const std::string& args, int& rc, const std::string& env = "") {
    const std::string cmd = (env.empty() ? "" : env + " ") + std::string(QUINTESS_CLI) + " " + args + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    std::string out;
    char buf[4096];
    size_t n;
    while (p && (n = fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
    const int status = p ? pclose(p) : -1;
    rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return out;
}

std::string tempPath(const std::string& name) {
    return ::testing::TempDir() + "quintess_vk_cli_" + name;
}

/// Vertex, normal and face counts of a triangle OBJ `quintess tessellate` wrote, and its edges
/// not used by exactly two faces (a face line it cannot read fails the test).
struct ObjCounts {
    size_t v = 0, vn = 0, f = 0, open = 0;
};

ObjCounts countObj(const std::string& path) {
    ObjCounts c;
    std::ifstream in(path);
    std::string line;
    std::map<std::pair<long, long>, int> uses;
    while (std::getline(in, line)) {
        if (line.rfind("v ", 0) == 0) ++c.v;
        else if (line.rfind("vn ", 0) == 0) ++c.vn;
        else if (line.rfind("f ", 0) == 0) {
            ++c.f;
            long idx[3];
            if (std::sscanf(line.c_str(), "f %ld//%*d %ld//%*d %ld//%*d", &idx[0], &idx[1], &idx[2]) != 3) {
                ADD_FAILURE() << path << ": " << line;
                continue;
            }
            for (int e = 0; e < 3; ++e) ++uses[{std::min(idx[e], idx[(e + 1) % 3]), std::max(idx[e], idx[(e + 1) % 3])}];
        }
    }
    for (const auto& [edge, n] : uses) c.open += n != 2;
    return c;
}

PatchTable closedTorus() {
    PatchTable t;
    t.type = PatchType::BBSurface;
    const uint32_t R = 6, C = 8;
    for (uint32_t r = 0; r < R; ++r)
        for (uint32_t c = 0; c < C; ++c) {
            const double a = 2 * M_PI * r / R, b = 2 * M_PI * c / C;
            const double w = 1.0 + 0.25 * (c % 2);
            t.controlPoints.push_back({w * (2 + std::cos(a)) * std::cos(b), w * (2 + std::cos(a)) * std::sin(b),
                                       w * std::sin(a), w});
        }
    for (uint32_t r = 0; r < R; ++r)
        for (uint32_t c = 0; c < C; ++c)
            for (uint32_t i = 0; i < 4; ++i)
                for (uint32_t j = 0; j < 4; ++j) t.controlIndices.push_back(((r + i) % R) * C + (c + j) % C);
    t.source.rows = R;
    t.source.cols = C;
    t.source.endU = t.source.endV = EndCondition::Closed;
    return t;
}

// Every column: the CPU run gives the library's values (to the 17 digits printed), the Vulkan run
// the same within the compute evaluator's tolerances (positions relative to the bounding-box
// diagonal, derivatives relative to the patch's largest CPU derivative of that order).
TEST(VulkanCliTest, EvalOnVulkanMatchesCpu) {
    const PatchTable t = test::randomQuinticTable(3, 2);
    const std::string patches = tempPath("random.qtp"), coords = tempPath("coords.txt");
    ASSERT_TRUE(writePatchFile(t, patches).ok());
    const std::vector<PatchCoord> at = test::randomCoords(t, 20, 3);
    {
        std::ofstream c(coords);
        c.precision(17);
        for (const PatchCoord& pc : at) c << pc.patch << ' ' << pc.u << ' ' << pc.v << '\n';
    }
    int rcCpu = -1, rcGpu = -1;
    const std::string cpu = run("eval " + patches + " --coords " + coords + " --derivatives 2", rcCpu);
    const std::string gpu = run("eval " + patches + " --coords " + coords + " --derivatives 2 --device vulkan", rcGpu);
    ASSERT_EQ(rcCpu, 0) << cpu;
    ASSERT_EQ(rcGpu, 0) << gpu;
    auto parse = [](const std::string& text) {
        std::vector<std::vector<double>> rows;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);) {
            std::istringstream f(line);
            rows.emplace_back();
            for (double x; f >> x;) rows.back().push_back(x);
        }
        return rows;
    };
    const auto rowsCpu = parse(cpu), rowsGpu = parse(gpu);
    ASSERT_EQ(rowsCpu.size(), at.size());
    ASSERT_EQ(rowsGpu.size(), at.size());
    std::vector<PatchSample> lib(at.size());
    std::vector<double> first(t.patchCount(), 0.0), second(t.patchCount(), 0.0);
    for (size_t i = 0; i < at.size(); ++i) {
        lib[i] = evaluatePatch(t, at[i], 2);
        first[at[i].patch] = std::max({first[at[i].patch], glm::length(lib[i].du), glm::length(lib[i].dv)});
        second[at[i].patch] = std::max({second[at[i].patch], glm::length(lib[i].duu), glm::length(lib[i].duv),
                                        glm::length(lib[i].dvv)});
    }
    const double diag = boundingBox(t).diagonal();
    double worst[3] = {0, 0, 0};  // position, d1, d2 (GPU vs library, normalised as above)
    for (size_t i = 0; i < at.size(); ++i) {
        ASSERT_EQ(rowsCpu[i].size(), 18u) << "x y z, du, dv, duu, duv, dvv";
        ASSERT_EQ(rowsGpu[i].size(), 18u);
        const glm::dvec3 columns[6] = {lib[i].position, lib[i].du, lib[i].dv, lib[i].duu, lib[i].duv, lib[i].dvv};
        const double scale[6] = {diag, first[at[i].patch], first[at[i].patch], second[at[i].patch],
                                 second[at[i].patch], second[at[i].patch]};
        for (int c = 0; c < 6; ++c) {
            const glm::dvec3 fromCpu(rowsCpu[i][3 * c], rowsCpu[i][3 * c + 1], rowsCpu[i][3 * c + 2]);
            const glm::dvec3 fromGpu(rowsGpu[i][3 * c], rowsGpu[i][3 * c + 1], rowsGpu[i][3 * c + 2]);
            EXPECT_LE(glm::length(fromCpu - columns[c]), 1e-14 * (diag + glm::length(columns[c])))
                << "line " << i << " column group " << c;
            double& w = worst[c == 0 ? 0 : c < 3 ? 1 : 2];
            w = std::max(w, glm::length(fromGpu - columns[c]) / scale[c]);
        }
    }
    std::printf("[ figures  ] eval --device vulkan vs the library: %zu lines, position %.3g of bbox diag, d1 %.3g, "
                "d2 %.3g (rel. to the patch's max)\n", at.size(), worst[0], worst[1], worst[2]);
    // measured 6.9e-8, 1.6e-7, 2.1e-7
    EXPECT_LE(worst[0], 1e-6);
    EXPECT_LE(worst[1], 1e-6);
    EXPECT_LE(worst[2], 1e-6);
}

// CGAL's 52k-face armadillo: the capture needs several submissions within lavapipe's 128 MiB
// maxStorageBufferRange and the draws many batches, and the mesh is closed by index. Level 3
// keeps the test near a minute on two cores; level 8 (6.3M triangles, about two minutes) is the
// CLI check of docs/PERFORMANCE.md. A pretended small machine is refused before the device opens.
TEST(VulkanCliTest, TessellateArmadillo52kFacesIsClosedAndChecksHostMemory) {
    const std::string patches = tempPath("armadillo.qtp"), obj = tempPath("armadillo.obj");
    int rc = -1;
    const std::string built =
        run("g1 " + std::string(QUINTESS_TEST_DATA_DIR) + "/meshes/cgal_armadillo.off -o " + patches, rc);
    ASSERT_EQ(rc, 0) << built;
    const std::string small = run("tessellate " + patches + " --level 8 -o " + obj, rc, "QUINTESS_HOST_MEMORY_LIMIT=1G");
    EXPECT_EQ(rc, 2) << small;
    EXPECT_NE(small.find("quintess tessellate: --level 8: 52000 patches (the mesh and its text) needs about "
                         "2831400000 bytes (2.64 GiB) of host memory, 1073741824 bytes (1.00 GiB) are available "
                         "(QUINTESS_HOST_MEMORY_LIMIT=1G)"),
              std::string::npos)
        << small;
    // Adaptive levels: bounded before the device is opened (every patch at its edges' highest level).
    const std::string adaptive = run("tessellate " + patches + " --adaptive 2 -o " + obj, rc, "QUINTESS_HOST_MEMORY_LIMIT=64M");
    EXPECT_EQ(rc, 2) << adaptive;
    EXPECT_NE(adaptive.find("quintess tessellate: --adaptive 2: 52000 patches (the mesh and its text) needs about "),
              std::string::npos)
        << adaptive;
    EXPECT_NE(adaptive.find("67108864 bytes (64.00 MiB) are available (QUINTESS_HOST_MEMORY_LIMIT=64M)"), std::string::npos)
        << adaptive;
    const std::string out = run("tessellate " + patches + " --level 3 -o " + obj, rc);
    ASSERT_EQ(rc, 0) << out;
    const ObjCounts m = countObj(obj);
    std::printf("[ figures  ] tessellate armadillo --level 3: %zu vertices, %zu triangles, %zu open edges\n", m.v, m.f,
                m.open);
    EXPECT_EQ(m.f, 52000u * 13u); // rings of 3 and 1 segments per side: 13 triangles per patch
    EXPECT_EQ(m.open, 0u);
    EXPECT_EQ(long(m.v) - long(m.f) / 2, 2); // Euler characteristic of a sphere
    std::remove(obj.c_str());
    std::remove(patches.c_str());
}

TEST(VulkanCliTest, TessellateClosedTorusGivesClosedObj) {
    const std::string patches = tempPath("torus.qtp"), obj = tempPath("torus.obj");
    ASSERT_TRUE(writePatchFile(closedTorus(), patches).ok());
    int rc = -1;
    const std::string out = run("tessellate " + patches + " --adaptive 6 -o " + obj, rc);
    ASSERT_EQ(rc, 0) << out;
    const ObjCounts m = countObj(obj);
    const size_t v = m.v, vn = m.vn, f = m.f, open = m.open;
    std::printf("[ figures  ] tessellate --adaptive 6: %zu vertices, %zu triangles, %zu open edges\n", v, f, open);
    EXPECT_GT(f, 1000u);
    EXPECT_EQ(v, vn);
    EXPECT_EQ(open, 0u);
    EXPECT_EQ(long(v) - long(f) / 2, 0); // Euler characteristic of a torus

    const std::string bad = run("tessellate " + patches + " --level 3 -o " + tempPath("x.stl"), rc);
    EXPECT_EQ(rc, 2);
    EXPECT_NE(bad.find("must end in .obj or .ply"), std::string::npos) << bad;
}

// A Gregory patch file from `quintess g1 --construction local`: eval --device vulkan against the
// CPU with second derivatives at the corners, edge midpoints and inside (positions relative to the
// The octahedron with a UV seam at its equator and vertex colours: `tessellate` writes OBJ
// `f v/vt/vn` closed by `v` index with 4n more `vt` than `v` (the seam's vertices, nothing else),
// and PLY vertices with `s t` and colours that readMesh reads back (a vertex of the input keeps
// its colour and both of its texture coordinates).
TEST(VulkanCliTest, TessellateWritesTextureCoordinatesAndColours) {
    const std::string patches = tempPath("octahedron_uv.qtp"), obj = tempPath("octahedron_uv.obj"),
                      ply = tempPath("octahedron_uv.ply");
    int rc = -1;
    const std::string built =
        run("g1 " + std::string(QUINTESS_TEST_DATA_DIR) + "/attributes/octahedron_uv.obj -o " + patches, rc);
    ASSERT_EQ(rc, 0) << built;
    const std::string out = run("tessellate " + patches + " --level 3 -o " + obj, rc);
    ASSERT_EQ(rc, 0) << out;
    EXPECT_NE(out.find("54 vertices, 104 triangles"), std::string::npos) << out;
    EXPECT_NE(out.find("66 texture coordinates"), std::string::npos) << out;
    std::ifstream in(obj);
    std::string line;
    size_t v = 0, vt = 0, f = 0, sameVn = 0;
    std::map<std::pair<long, long>, int> uses;
    while (std::getline(in, line)) {
        if (line.rfind("v ", 0) == 0) {
            ++v;
            double x[6];
            EXPECT_EQ(std::sscanf(line.c_str(), "v %lf %lf %lf %lf %lf %lf", &x[0], &x[1], &x[2], &x[3], &x[4], &x[5]), 6)
                << "a colour after the position: " << line;
        } else if (line.rfind("vt ", 0) == 0) {
            ++vt;
        } else if (line.rfind("f ", 0) == 0) {
            ++f;
            long p[3], t[3], n[3];
            ASSERT_EQ(std::sscanf(line.c_str(), "f %ld/%ld/%ld %ld/%ld/%ld %ld/%ld/%ld", &p[0], &t[0], &n[0], &p[1], &t[1],
                                  &n[1], &p[2], &t[2], &n[2]), 9) << line;
            for (int e = 0; e < 3; ++e) {
                sameVn += p[e] == n[e];
                ++uses[{std::min(p[e], p[(e + 1) % 3]), std::max(p[e], p[(e + 1) % 3])}];
            }
        }
    }
    size_t open = 0;
    for (const auto& [edge, k] : uses) open += k != 2;
    std::printf("[ figures  ] tessellate octahedron_uv --level 3: %zu v, %zu vt, %zu f, %zu open edges\n", v, vt, f, open);
    // Corners, edge interiors, 3 inner points per patch; a sphere: F = 2V - 4.
    EXPECT_EQ(v, 6u + 12 * 2 + 8 * 3);
    EXPECT_EQ(vt, v + 4 * 3);
    EXPECT_EQ(f, 2 * v - 4);
    EXPECT_EQ(sameVn, 3 * f);
    EXPECT_EQ(open, 0u);

    ASSERT_EQ(run("tessellate " + patches + " --level 5 -o " + ply, rc).size() > 0, true);
    ASSERT_EQ(rc, 0);
    Result<TriangleMesh> back = readMesh(ply);
    ASSERT_TRUE(back.ok()) << back.error().message;
    const size_t level5 = 6 + 12 * 4 + 8 * 12; // as above, 12 inner points per patch
    EXPECT_EQ(back->positions.size(), level5 + 4 * 5) << "split at the seam only";
    EXPECT_EQ(back->triangles.size(), 2 * level5 - 4);
    const MeshAttribute* uv = nullptr;
    const MeshAttribute* color = nullptr;
    for (const MeshAttribute& a : back->attributes) {
        if (a.name == "uv") uv = &a;
        if (a.name == "color") color = &a;
    }
    ASSERT_TRUE(uv && color);
    ASSERT_EQ(color->components, 4u);
    // Input vertex 1 at (1, 0, 0): red, uv (1, 0.5) above the equator and (2, 0.5) below.
    std::set<std::pair<double, double>> uvAtVertex1;
    size_t corners = 0;
    for (size_t tri = 0; tri < back->triangles.size(); ++tri)
        for (int c = 0; c < 3; ++c) {
            if (glm::length(back->positions[back->triangles[tri][c]] - glm::dvec3(1, 0, 0)) > 1e-6) continue;
            ++corners;
            const size_t at = 3 * tri + c;
            for (int k = 0; k < 4; ++k) EXPECT_NEAR(color->values[4 * at + k], k == 0 || k == 3 ? 1.0 : 0.0, 1e-6);
            uvAtVertex1.insert({uv->values[2 * at], uv->values[2 * at + 1]});
        }
    EXPECT_GT(corners, 0u);
    EXPECT_EQ(uvAtVertex1, (std::set<std::pair<double, double>>{{1.0, 0.5}, {2.0, 0.5}}));
}

// bounding box, derivatives to each line's largest CPU derivative), and tessellate to a closed OBJ.
TEST(VulkanCliTest, GregoryPatchFileEvalAndTessellate) {
    const std::string patches = tempPath("tet_local.qtp"), coords = tempPath("tet_local_coords.txt");
    int rc = -1;
    const std::string built = run("g1 " + std::string(QUINTESS_TEST_DATA_DIR) + "/meshes/loop_toroidal_tet.obj "
                                  "--construction local -o " + patches, rc);
    ASSERT_EQ(rc, 0) << built;
    Result<PatchTable> t = readPatchFile(patches);
    ASSERT_TRUE(t.ok()) << t.error().message;
    ASSERT_EQ(t->type, PatchType::GregoryTriangle);
    {
        std::ofstream c(coords);
        for (uint32_t p = 0; p < t->patchCount(); ++p)
            c << p << " 0 0\n" << p << " 1 0\n" << p << " 0 1\n" << p << " 0.5 0.5\n" << p << " 0.25 0.125\n";
    }
    const std::string args = "eval " + patches + " --coords " + coords + " --derivatives 2";
    const std::string cpu = run(args, rc);
    ASSERT_EQ(rc, 0) << cpu;
    const std::string gpu = run(args + " --device vulkan", rc);
    ASSERT_EQ(rc, 0) << gpu;
    std::istringstream a(cpu), b(gpu);
    std::string la, lb;
    size_t lines = 0;
    double position = 0, first = 0, second = 0;
    const double diag = boundingBox(*t).diagonal();
    while (std::getline(a, la)) {
        ASSERT_TRUE(std::getline(b, lb)) << "GPU output has fewer lines";
        std::istringstream fa(la), fb(lb);
        std::vector<double> x(18), y(18);
        for (int i = 0; i < 18; ++i) ASSERT_TRUE((fa >> x[i]) && (fb >> y[i])) << la << "\n" << lb;
        auto len = [](const std::vector<double>& v, int at) { return glm::length(glm::dvec3(v[at], v[at + 1], v[at + 2])); };
        auto diff = [&](int at) {
            return glm::length(glm::dvec3(x[at], x[at + 1], x[at + 2]) - glm::dvec3(y[at], y[at + 1], y[at + 2]));
        };
        const double d1 = std::max(len(x, 3), len(x, 6)), d2 = std::max({len(x, 9), len(x, 12), len(x, 15), d1});
        position = std::max(position, diff(0) / diag);
        first = std::max({first, diff(3) / d1, diff(6) / d1});
        second = std::max({second, diff(9) / d2, diff(12) / d2, diff(15) / d2});
        ++lines;
    }
    EXPECT_FALSE(std::getline(b, lb)) << "GPU output has more lines";
    EXPECT_EQ(lines, 5u * t->patchCount());
    std::printf("[ figures  ] Gregory eval --device vulkan vs cpu: %zu lines, position %.3g of bbox diag, d1 %.3g, "
                "d2 %.3g\n", lines, position, first, second);
    // About 3 times the figures measured: 3.3e-8, 3.2e-7, 1.3e-6.
    EXPECT_LE(position, 1e-7);
    EXPECT_LE(first, 1e-6);
    EXPECT_LE(second, 4e-6);

    const std::string obj = tempPath("tet_local.obj");
    const std::string out = run("tessellate " + patches + " --adaptive 6 -o " + obj, rc);
    ASSERT_EQ(rc, 0) << out;
    const ObjCounts m = countObj(obj);
    std::printf("[ figures  ] tessellate Gregory --adaptive 6: %zu vertices, %zu triangles, %zu open edges\n", m.v,
                m.f, m.open);
    EXPECT_GT(m.f, 1000u);
    EXPECT_EQ(m.v, m.vn);
    EXPECT_EQ(m.open, 0u);
    EXPECT_EQ(long(m.v) - long(m.f) / 2, -4); // V - E + F of a genus-3 surface
}

TEST(VulkanCliTest, EvalOverTheDeviceMemoryLimitExitsNonzeroWithTheMessage) {
    const PatchTable t = test::randomQuinticTable(3, 4);
    const std::string patches = tempPath("limit.qtp"), coords = tempPath("limit_coords.txt");
    ASSERT_TRUE(writePatchFile(t, patches).ok());
    {
        // 20000 coordinates: 320000 bytes of GpuPatchCoord on the device.
        std::ofstream c(coords);
        const std::vector<PatchCoord> pcs = test::randomCoords(t, 20, 9);
        for (size_t i = 0; i < 20000; ++i) c << pcs[i % pcs.size()].patch << ' ' << pcs[i % pcs.size()].u << ' '
                                             << pcs[i % pcs.size()].v << '\n';
    }
    const std::string args = "eval " + patches + " --coords " + coords + " --device vulkan";
    CliResult limited;
    {
        setenv("QUINTESS_DEVICE_MEMORY_LIMIT", "64K", 1);
        limited = runQuintess(args);
        unsetenv("QUINTESS_DEVICE_MEMORY_LIMIT");
    }
    EXPECT_EQ(limited.exitCode, 2) << limited.err;
    EXPECT_EQ(limited.out, "");
    EXPECT_EQ(limited.err.rfind("quintess eval: out of device memory for evaluatePatchesGpu: patch coordinates "
                                "(20000): 320000 bytes (312.50 KiB) would exceed the device memory limit of "
                                "65536 bytes (64.00 KiB) (QUINTESS_DEVICE_MEMORY_LIMIT=64K)", 0), 0u)
        << limited.err;
    EXPECT_EQ(std::count(limited.err.begin(), limited.err.end(), '\n'), 1) << limited.err;
    // The same command without the limit evaluates every coordinate.
    const CliResult free = runQuintess(args);
    ASSERT_EQ(free.exitCode, 0) << free.err;
    EXPECT_EQ(std::count(free.out.begin(), free.out.end(), '\n'), 20000);
    // A malformed limit is named.
    setenv("QUINTESS_DEVICE_MEMORY_LIMIT", "1.5M", 1);
    const CliResult bad = runQuintess(args);
    unsetenv("QUINTESS_DEVICE_MEMORY_LIMIT");
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("QUINTESS_DEVICE_MEMORY_LIMIT: '1.5M' is not a byte count"), std::string::npos) << bad.err;
}

} // namespace
} // namespace quintess::test
