// `quintess animate --device vulkan` against `--device cpu`, as subprocesses: the same files and
// per-pose lines (plus the GPU time), the patch files within the tolerances of the compute
// construction's tests, validation and synchronization validation on; and the clear error for a
// construction the GPU does not run.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_runner.h"
#include "pose_test_util.h"
#include "quintess/mesh.h"

namespace quintess::test {
namespace {

std::string tempPath(const std::string& name) { return ::testing::TempDir() + "quintess_vk_animate_" + name; }

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

// Writes `mesh` at `positions` as OBJ.
void writeObj(const std::string& path, const TriangleMesh& mesh, const std::vector<glm::dvec3>& positions) {
    std::ofstream out(path);
    char buf[96];
    for (const glm::dvec3& p : positions) {
        std::snprintf(buf, sizeof(buf), "v %.17g %.17g %.17g\n", p.x, p.y, p.z);
        out << buf;
    }
    for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
}

} // namespace

TEST(VulkanCliTest, AnimateOnVulkanMatchesCpu) {
    const std::string rest = std::string(QUINTESS_TEST_DATA_DIR) + "/meshes/loop_xord_interior.obj";
    Result<TriangleMesh> mesh = readMesh(rest);
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    std::string poses;
    for (int step : {0, 8, 16, 24}) {
        const std::string path = tempPath("pose" + std::to_string(step) + ".obj");
        writeObj(path, *mesh, twisted(mesh->positions, step / 24.0));
        poses += " " + path;
    }
    const CliResult cpu = runQuintess("animate " + rest + poses + " -o " + tempPath("cpu%02d.qtp"));
    // the child inherits it: the validation layer with synchronization validation
    setenv("QUINTESS_VALIDATION", "sync", 1);
    const CliResult gpu = runQuintess("animate " + rest + poses + " -o " + tempPath("gpu%02d.qtp") + " --device vulkan");
    unsetenv("QUINTESS_VALIDATION");
    ASSERT_EQ(cpu.exitCode, 0) << cpu.err;
    ASSERT_EQ(gpu.exitCode, 0) << gpu.err;
    EXPECT_EQ(gpu.err, "");
    std::vector<std::string> cpuLines = lines(cpu.out), gpuLines = lines(gpu.out);
    ASSERT_EQ(cpuLines.size(), 5u) << cpu.out;
    ASSERT_EQ(gpuLines.size(), 6u) << gpu.out;  // and the device
    EXPECT_EQ(gpuLines[1].rfind("device: ", 0), 0u) << gpu.out;
    double worstPoint = 0.0, worstNormal = 0.0;
    for (int i = 0; i < 4; ++i) {
        // the same line up to the times, then the GPU's
        const std::string& c = cpuLines[1 + i];
        const std::string& g = gpuLines[2 + i];
        EXPECT_EQ(g.substr(0, g.find(": update")), c.substr(0, c.find(": update")).replace(c.find("cpu"), 3, "gpu"));
        EXPECT_NE(g.find(", GPU "), std::string::npos) << g;
        char name[16];
        std::snprintf(name, sizeof(name), "%02d.qtp", i);
        Result<PatchTable> a = readPatchFile(tempPath(std::string("cpu") + name));
        Result<PatchTable> b = readPatchFile(tempPath(std::string("gpu") + name));
        ASSERT_TRUE(a.ok()) << a.error().message;
        ASSERT_TRUE(b.ok()) << b.error().message;
        ASSERT_EQ(a->controlPoints.size(), b->controlPoints.size());
        EXPECT_EQ(a->controlIndices, b->controlIndices);
        const double diag = diagonal(a->source.points);
        for (size_t k = 0; k < a->controlPoints.size(); ++k)
            worstPoint = std::max(worstPoint, glm::length(glm::dvec3(a->controlPoints[k] - b->controlPoints[k])) / diag);
        for (const PatchCoord& coord : samples(a->patchCount())) {
            const PatchSample sa = evaluatePatch(*a, coord), sb = evaluatePatch(*b, coord);
            worstNormal = std::max(worstNormal, angleBetween(sa.normal, sb.normal) / normalTolerance(sa));
        }
    }
    std::printf("[ figures  ] animate --device vulkan vs cpu: control points %.2g of the diagonal, normals %.2f of "
                "the tolerance\n", worstPoint, worstNormal);
    EXPECT_LE(worstPoint, kPointTolerance);
    EXPECT_LE(worstNormal, 1.0);
}

TEST(VulkanCliTest, AnimateOnVulkanRunsTheLocalConstructionOnly) {
    const std::string rest = std::string(QUINTESS_TEST_DATA_DIR) + "/meshes/loop_xord_interior.obj";
    const CliResult r = runQuintess("animate " + rest + " " + rest + " -o " + tempPath("global%d.qtp") +
                                    " --construction global --device vulkan");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("local construction only"), std::string::npos) << r.err;
}

} // namespace quintess::test
