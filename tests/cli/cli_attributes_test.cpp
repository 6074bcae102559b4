// `quintess eval --attributes`: a mesh's texture coordinates and colours through g1, the patch
// file and the eval columns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "quintess/image.h"

namespace quintess::test {
namespace {

std::vector<double> numbers(const std::string& line) {
    std::istringstream in(line);
    std::vector<double> v;
    for (double x; in >> x;) v.push_back(x);
    return v;
}

} // namespace

TEST(AttributesCli, EvalAppendsUvAndColourAfterTheDerivatives) {
    const std::string mesh = std::string(QUINTESS_TEST_DATA_DIR) + "/attributes/octahedron_uv.obj";
    const std::string patches = tempPath("attr", "oct.qtp").string(), coords = tempPath("attr", "coords.txt").string();
    ASSERT_EQ(runQuintess("g1 '" + mesh + "' -o '" + patches + "'").exitCode, 0);
    // Patch 0 = face 1/1 2/2 5/5: corners uv (1, 0.5), (0.5, 1), (0.5, 0.5); colours red, green, white.
    // Patch 4 corner 0 is vertex 2 on the lower side of the equator seam: uv (1.5, 1).
    std::ofstream(coords) << "0 0.25 0.5\n4 0 0\n";
    const CliResult plain = runQuintess("eval '" + patches + "' --coords '" + coords + "' --derivatives 1");
    const CliResult r = runQuintess("eval '" + patches + "' --coords '" + coords + "' --derivatives 1 --attributes");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::istringstream lines(r.out), plainLines(plain.out);
    std::string line, plainLine;
    std::getline(lines, line);
    std::getline(plainLines, plainLine);
    const std::vector<double> a = numbers(line), p = numbers(plainLine);
    ASSERT_EQ(p.size(), 9u);
    ASSERT_EQ(a.size(), 9u + 2 + 4);
    EXPECT_EQ(std::vector<double>(a.begin(), a.begin() + 9), p);  // the existing columns unchanged
    const double w = 0.25;  // 1 - 0.25 - 0.5
    EXPECT_DOUBLE_EQ(a[9], w * 1 + 0.25 * 0.5 + 0.5 * 0.5);
    EXPECT_DOUBLE_EQ(a[10], w * 0.5 + 0.25 * 1 + 0.5 * 0.5);
    EXPECT_DOUBLE_EQ(a[11], w * 1 + 0.25 * 0 + 0.5 * 1);  // red
    EXPECT_DOUBLE_EQ(a[12], w * 0 + 0.25 * 1 + 0.5 * 1);  // green
    EXPECT_DOUBLE_EQ(a[14], 1.0);                         // alpha
    std::getline(lines, line);
    const std::vector<double> seam = numbers(line);
    ASSERT_EQ(seam.size(), 15u);
    EXPECT_EQ(seam[9], 1.5);
    EXPECT_EQ(seam[10], 1.0);
}

TEST(AttributesCli, EvalOnVulkanAppendsTheSameAttributeColumns) {
    const std::string mesh = std::string(QUINTESS_TEST_DATA_DIR) + "/attributes/octahedron_uv.obj";
    const std::string patches = tempPath("attr-vk", "oct.qtp").string(), coords = tempPath("attr-vk", "coords.txt").string();
    ASSERT_EQ(runQuintess("g1 '" + mesh + "' -o '" + patches + "'").exitCode, 0);
    std::ofstream(coords) << "0 0.25 0.5\n4 0 0\n7 0.1 0.3\n";
    const CliResult cpu = runQuintess("eval '" + patches + "' --coords '" + coords + "' --derivatives 1 --attributes");
    const CliResult gpu =
        runQuintess("eval '" + patches + "' --coords '" + coords + "' --derivatives 1 --attributes --device vulkan");
    ASSERT_EQ(cpu.exitCode, 0) << cpu.err;
    ASSERT_EQ(gpu.exitCode, 0) << gpu.err;
    std::istringstream cpuLines(cpu.out), gpuLines(gpu.out);
    std::string cpuLine, gpuLine;
    int count = 0;
    while (std::getline(cpuLines, cpuLine)) {
        ASSERT_TRUE(std::getline(gpuLines, gpuLine));
        const std::vector<double> c = numbers(cpuLine), g = numbers(gpuLine);
        ASSERT_EQ(c.size(), 15u);
        ASSERT_EQ(g.size(), 15u);
        for (size_t k = 9; k < 15; ++k) EXPECT_NEAR(g[k], c[k], 1e-6) << "line " << count << " column " << k;
        ++count;
    }
    EXPECT_EQ(count, 3);
}

} // namespace quintess::test

namespace quintess::test {
namespace {

// The `v` and `vn` lines of an OBJ, and its `f` corners' position indices (1-based).
struct Obj {
    std::vector<std::vector<double>> v, vn;
    std::vector<long> corners;
};

Obj readObj(const std::string& path) {
    Obj o;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("v ", 0) == 0) o.v.push_back(numbers(line.substr(2)));
        else if (line.rfind("vn ", 0) == 0) o.vn.push_back(numbers(line.substr(3)));
        else if (line.rfind("f ", 0) == 0) {
            std::istringstream f(line.substr(2));
            for (std::string c; f >> c;) o.corners.push_back(std::stol(c.substr(0, c.find('/'))));
        }
    }
    return o;
}

size_t openEdges(const Obj& o) {
    std::map<std::pair<long, long>, int> uses;
    for (size_t f = 0; f + 2 < o.corners.size(); f += 3)
        for (int e = 0; e < 3; ++e)
            ++uses[{std::min(o.corners[f + e], o.corners[f + (e + 1) % 3]), std::max(o.corners[f + e], o.corners[f + (e + 1) % 3])}];
    size_t open = 0;
    for (const auto& [edge, n] : uses) open += n != 2;
    return open;
}

// A w x h PNG of one grey value per texel from `grey(x, y)`.
std::string greyPng(const std::string& name, uint32_t w, uint32_t h, uint8_t (*grey)(uint32_t, uint32_t)) {
    Image image;
    image.width = w;
    image.height = h;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) image.rgba.insert(image.rgba.end(), {grey(x, y), grey(x, y), grey(x, y), 255});
    const std::string path = tempPath("attr", name).string();
    EXPECT_TRUE(writePng(image, path).ok());
    return path;
}

} // namespace

// The CPU reference path with a constant grey map g: every tessellated vertex moves by exactly
// (g - M) * S along its normal, and the normals stay (the height field is flat); with a checker
// map the displaced octahedron is still closed by index (its UV seam's vertices move once).
TEST(AttributesCli, ConstantGreyDisplacesEveryVertexAlongItsNormal) {
    const std::string mesh = std::string(QUINTESS_TEST_DATA_DIR) + "/attributes/octahedron_uv.obj";
    const std::string patches = tempPath("attr", "oct_displace.qtp").string();
    ASSERT_EQ(runQuintess("g1 '" + mesh + "' -o '" + patches + "'").exitCode, 0);
    const std::string grey = greyPng("grey191.png", 4, 4, [](uint32_t, uint32_t) -> uint8_t { return 191; });
    const std::string plain = tempPath("attr", "plain.obj").string(), moved = tempPath("attr", "moved.obj").string();
    const std::string base = "tessellate '" + patches + "' --device cpu --level 6 -o ";
    CliResult r = runQuintess(base + "'" + plain + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("146 vertices, 288 triangles, device 'cpu', 170 texture coordinates"), std::string::npos) << r.out;
    r = runQuintess(base + "'" + moved + "' --displace '" + grey + "' --displace-scale 0.2 --displace-mid 0.4");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Obj a = readObj(plain), b = readObj(moved);
    ASSERT_EQ(a.v.size(), 146u);
    ASSERT_EQ(b.v.size(), a.v.size());
    ASSERT_EQ(a.vn.size(), a.v.size());
    EXPECT_EQ(a.corners, b.corners);
    EXPECT_EQ(openEdges(a), 0u);
    const double expected = (191.0 / 255.0 - 0.4) * 0.2;
    double worst = 0.0, normal = 0.0;
    for (size_t i = 0; i < a.v.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            worst = std::max(worst, std::abs(b.v[i][k] - a.v[i][k] - expected * a.vn[i][k]));
            normal = std::max(normal, std::abs(b.vn[i][k] - a.vn[i][k]));
        }
    std::printf("[ figures  ] constant grey %.6f: max |moved - plain - (g - M) S n| = %.3g, normals %.3g\n",
                191.0 / 255.0, worst, normal);
    EXPECT_LE(worst, 1e-7);
    EXPECT_LE(normal, 1e-7);

    const std::string checker = greyPng("checker.png", 16, 16, [](uint32_t x, uint32_t y) -> uint8_t {
        return ((x / 4 + y / 4) % 2) ? 255 : 0;
    });
    const std::string bumpy = tempPath("attr", "bumpy.obj").string();
    r = runQuintess(base + "'" + bumpy + "' --displace '" + checker + "' --displace-scale 0.1");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Obj c = readObj(bumpy);
    EXPECT_EQ(c.v.size(), a.v.size());
    EXPECT_EQ(openEdges(c), 0u);
    double moves = 0.0;
    for (size_t i = 0; i < a.v.size(); ++i) moves = std::max(moves, std::abs(c.v[i][0] - a.v[i][0]));
    EXPECT_GT(moves, 0.01) << "the checker moves vertices";

    const std::string tet = tempPath("attr", "tet.qtp").string();
    ASSERT_EQ(runQuintess("g1 '" + std::string(QUINTESS_TEST_DATA_DIR) + "/meshes/loop_toroidal_tet.obj' -o '" + tet + "'").exitCode, 0);
    const std::pair<std::string, std::string> bad[] = {
        {"tessellate '" + tet + "' --device cpu --level 3 --displace '" + grey + "' --displace-scale 1 -o x.obj",
         "--displace needs the attribute 'uv'"},
        {"tessellate '" + tet + "' --level 3 --displace '" + grey + "' --displace-scale 1 -o x.obj",
         "--displace needs the attribute 'uv'"},
        {"render '" + tet + "' --displace '" + grey + "' --displace-scale 1 -o x.png", "--displace needs the attribute 'uv'"},
        {"render '" + patches + "' --displace '" + tempPath("attr", "missing.png").string() + "' -o x.png", "missing.png"},
        {base + "x.obj --displace '" + tempPath("attr", "missing.png").string() + "'", "missing.png"},
        {"tessellate '" + patches + "' --device cpu --level 2.5 -o x.obj", "integer --level"},
        {"tessellate '" + patches + "' --device gpu --level 3 -o x.obj", "--device 'gpu'"},
    };
    for (const auto& [args, message] : bad) {
        const CliResult e = runQuintess(args);
        EXPECT_EQ(e.exitCode, 2) << args;
        EXPECT_NE(e.err.find(message), std::string::npos) << args << ": " << e.err;
    }
}

// The Vulkan path displaces in the evaluation stage: the checker-displaced octahedron is closed by
// index (the UV seam included: seam vertices are displaced from their owner patch), has the
// undisplaced mesh's vertices, and its vertices move.
TEST(AttributesCli, VulkanDisplacedMeshIsClosed) {
    const std::string mesh = std::string(QUINTESS_TEST_DATA_DIR) + "/attributes/octahedron_uv.obj";
    const std::string patches = tempPath("attr", "oct_displace_vk.qtp").string();
    ASSERT_EQ(runQuintess("g1 '" + mesh + "' -o '" + patches + "'").exitCode, 0);
    const std::string checker = greyPng("checker_vk.png", 16, 16, [](uint32_t x, uint32_t y) -> uint8_t {
        return ((x / 4 + y / 4) % 2) ? 255 : 0;
    });
    const std::string plain = tempPath("attr", "plain_vk.obj").string(), bumpy = tempPath("attr", "bumpy_vk.obj").string();
    for (const char* level : {"--level 9", "--adaptive 6"}) {
        const std::string base = "tessellate '" + patches + "' " + level + " -o ";
        CliResult r = runQuintess(base + "'" + plain + "'");
        ASSERT_EQ(r.exitCode, 0) << r.err;
        r = runQuintess(base + "'" + bumpy + "' --displace '" + checker + "' --displace-scale 0.1");
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_NE(r.out.find("displaced by"), std::string::npos) << r.out;
        const Obj a = readObj(plain), b = readObj(bumpy);
        std::printf("[ figures  ] tessellate %s --displace: %zu vertices (undisplaced %zu), %zu open edges\n", level,
                    b.v.size(), a.v.size(), openEdges(b));
        EXPECT_EQ(openEdges(b), 0u) << level;
        if (std::string(level) == "--level 9") {
            ASSERT_EQ(b.v.size(), a.v.size());
            double moves = 0.0;
            for (size_t i = 0; i < a.v.size(); ++i) moves = std::max(moves, std::abs(b.v[i][0] - a.v[i][0]));
            EXPECT_GT(moves, 0.01) << "the checker moves vertices";
        }
    }
}

} // namespace quintess::test
