// quintess-viewer, run as a subprocess under `xvfb-run -a` (a private X server per run):
//  - `--frames N --screenshot` of a view equals `quintess render` of the same view, within the
//    budget below (both on the same Vulkan device; the swapchain is B8G8R8A8_UNORM, the
//    headless target R8G8B8A8_UNORM: the same bytes after the viewer's BGRA -> RGBA swap);
//  - a different view does not pass that comparison (the test can fail);
//  - validation on: no validation message, exit 0, "clean shutdown";
//  - no display: exit 2 with a message that says so, never a signal.
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "cli/cli_runner.h"
#include "quintess/image.h"

namespace quintess::test {

namespace {

namespace fs = std::filesystem;

// The budget: a channel may differ by at most kThreshold; at most kMaxBad pixels over it.
// Measured on lavapipe: 0 bad pixels, max difference 0 (identical images); the budget only
// allows for a driver whose rasterization differs by pipeline colour format.
constexpr int kThreshold = 2;
constexpr size_t kMaxBad = 0;

std::string data(const std::string& rel) { return std::string(QUINTESS_TEST_DATA_DIR) + "/" + rel; }

CliResult runCommand(const std::string& command) {
    static int counter = 0;
    const fs::path dir = fs::temp_directory_path();
    const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
    const std::string outPath = (dir / ("qt_viewer_out_" + tag)).string();
    const std::string errPath = (dir / ("qt_viewer_err_" + tag)).string();
    const int status = std::system((command + " >" + outPath + " 2>" + errPath).c_str());
    CliResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = readTextFile(outPath);
    r.err = readTextFile(errPath);
    fs::remove(outPath);
    fs::remove(errPath);
    return r;
}

/// The viewer in a fresh Xvfb (xvfb-run -a picks a free display number).
CliResult runViewer(const std::string& args) {
    return runCommand(std::string(QUINTESS_XVFB_RUN) + " -a " + QUINTESS_VIEWER + " " + args);
}

CliResult runCli(const std::string& args) { return runCommand(std::string(QUINTESS_CLI) + " " + args); }

/// Asserts a validation-clean run that shut down cleanly.
void expectClean(const CliResult& r) {
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_EQ(r.out.find("VUID"), std::string::npos) << r.out;
    EXPECT_EQ(r.err.find("VUID"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("alidation"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("quintess-viewer: clean shutdown"), std::string::npos) << r.out;
}

struct DiffFigures {
    int exitCode = -1;
    size_t bad = 0;
    int maxDifference = -1;
};

/// `quintess diff A B --threshold T --max-bad N`, its figures parsed from the summary line.
DiffFigures diff(const std::string& a, const std::string& b) {
    CliResult r = runCli("diff " + a + " " + b + " --threshold " + std::to_string(kThreshold) + " --max-bad " +
                         std::to_string(kMaxBad));
    DiffFigures f;
    f.exitCode = r.exitCode;
    std::smatch m;
    if (std::regex_search(r.out, m, std::regex(R"((\d+) of \d+ pixels differ by more than \d+ \(max difference (\d+))"))) {
        f.bad = std::stoul(m[1]);
        f.maxDifference = std::stoi(m[2]);
    }
    std::printf("diff %s %s: %s", fs::path(a).filename().c_str(), fs::path(b).filename().c_str(), r.out.c_str());
    return f;
}

class Viewer : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("qt_viewer_" + std::to_string(::getpid()) + "_" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string file(const std::string& name) const { return (dir / name).string(); }

    /// Viewer screenshot and headless render of INPUT with the same view options; returns the
    /// diff figures and checks both runs.
    DiffFigures compare(const std::string& input, const std::string& view, const std::string& renderView = "") {
        const std::string shot = file("viewer.png"), ref = file("render.png");
        CliResult v = runViewer(input + " " + view + " --frames 4 --screenshot " + shot + " --validation");
        expectClean(v);
        std::printf("%s", v.out.c_str());
        CliResult r = runCli("render " + input + " -o " + ref + " " + (renderView.empty() ? view : renderView) +
                             " --validation");
        EXPECT_EQ(r.exitCode, 0) << r.err;
        quintess::Result<quintess::Image> a = quintess::readPng(shot), b = quintess::readPng(ref);
        EXPECT_TRUE(a.ok() && b.ok());
        if (!a.ok() || !b.ok()) return {};
        EXPECT_EQ(a->width, b->width);
        EXPECT_EQ(a->height, b->height);
        return diff(shot, ref);
    }
    fs::path dir;
};

TEST_F(Viewer, BBTorusZebraScreenshotMatchesHeadlessRender) {
    const DiffFigures f = compare(data("bb/torus.json"),
                                  "--size 320x240 --yaw 40 --pitch 25 --shading zebra --level 8");
    EXPECT_EQ(f.exitCode, 0);
    EXPECT_LE(f.bad, kMaxBad);
    EXPECT_LE(f.maxDifference, kThreshold);
}

TEST_F(Viewer, G1MeshLitAdaptiveWithWireframeMatchesHeadlessRender) {
    const DiffFigures f = compare(data("meshes/loop_toroidal_tet.obj"),
                                  "--size 256x200 --yaw -60 --pitch 30 --fov 40 --wireframe");
    EXPECT_EQ(f.exitCode, 0);
    EXPECT_LE(f.bad, kMaxBad);
    EXPECT_LE(f.maxDifference, kThreshold);
}

TEST_F(Viewer, PatchFileScreenshotMatchesHeadlessRender) {
    const std::string patches = file("cylinder.qtp");
    CliResult b = runCli("bb " + data("bb/cylinder.json") + " -o " + patches);
    ASSERT_EQ(b.exitCode, 0) << b.err;
    const DiffFigures f = compare(patches, "--size 240x240 --yaw 10 --pitch 50 --shading patch-id --level 5");
    EXPECT_EQ(f.exitCode, 0);
    EXPECT_LE(f.bad, kMaxBad);
}

// The attribute modes: --texture and --shading uv as `quintess render` draws them, and uv
// shading of a mesh without texture coordinates is an error naming the attribute.
TEST_F(Viewer, TextureAndUvScreenshotsMatchHeadlessRender) {
    const std::string mesh = data("attributes/octahedron_uv.obj");
    for (const std::string& view : {"--texture " + data("attributes/texture_quadrants.png"), std::string("--shading uv")}) {
        const DiffFigures f = compare(mesh, "--size 240x180 --yaw 20 --pitch 30 --level 6 " + view);
        EXPECT_EQ(f.exitCode, 0) << view;
        EXPECT_LE(f.bad, kMaxBad) << view;
    }
    CliResult bad = runViewer(data("meshes/loop_toroidal_tet.obj") + " --size 160x120 --frames 1 --shading uv");
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("needs the attribute 'uv'"), std::string::npos) << bad.err;
}

// Gregory triangles (the local construction) with both overlays: the control net shows the
// 24-point nets.
TEST_F(Viewer, GregoryPatchFileScreenshotMatchesHeadlessRender) {
    const std::string patches = file("tet_local.qtp");
    CliResult b = runCli("g1 " + data("meshes/loop_toroidal_tet.obj") + " --construction local -o " + patches);
    ASSERT_EQ(b.exitCode, 0) << b.err;
    const DiffFigures f = compare(patches, "--size 240x200 --yaw 30 --pitch 20 --shading zebra --level 4 --wireframe "
                                           "--control-net");
    EXPECT_EQ(f.exitCode, 0);
    EXPECT_LE(f.bad, kMaxBad);
    EXPECT_LE(f.maxDifference, kThreshold);
}

TEST_F(Viewer, ResizedWindowRecreatesTheSwapchainAndMatchesAtTheNewSize) {
    // 200x150 for the first frame, then --resize-to: the last frame is presented at 300x220.
    const std::string shot = file("viewer.png"), ref = file("render.png");
    CliResult v = runViewer(data("bb/torus.json") + " --size 200x150 --resize-to 300x220 --yaw 40 --pitch 25 --level 8"
                            " --frames 8 --screenshot " + shot + " --validation");
    expectClean(v);
    // At least one recreation (the X server may deliver the resize in more than one step).
    EXPECT_TRUE(std::regex_search(v.out, std::regex(R"(swapchain 300x220, recreated [1-9]\d* times)"))) << v.out;
    CliResult r = runCli("render " + data("bb/torus.json") + " -o " + ref +
                         " --size 300x220 --yaw 40 --pitch 25 --level 8 --validation");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const DiffFigures f = diff(shot, ref);
    EXPECT_EQ(f.exitCode, 0);
    EXPECT_LE(f.bad, kMaxBad);
}

TEST_F(Viewer, KeysChangeTheViewLikeTheRenderFlags) {
    // W: wireframe, 3: zebra, +: level 8 -> 9; A twice: adaptive on and off again.
    const DiffFigures f = compare(data("bb/torus.json"), "--size 240x180 --yaw 40 --pitch 25 --level 8 --keys w3+aa",
                                  "--size 240x180 --yaw 40 --pitch 25 --level 9 --wireframe --shading zebra");
    EXPECT_EQ(f.exitCode, 0);
    EXPECT_LE(f.bad, kMaxBad);
}

TEST_F(Viewer, AnotherViewDoesNotMatch) {
    // Same size and shading, the headless eye 5 degrees higher (yaw would hardly show: the
    // torus is symmetric about +y). Measured: 14984 of 76800 pixels over the threshold.
    const DiffFigures f = compare(data("bb/torus.json"), "--size 320x240 --yaw 40 --pitch 25 --level 8",
                                  "--size 320x240 --yaw 40 --pitch 30 --level 8");
    EXPECT_EQ(f.exitCode, 1);
    EXPECT_GT(f.bad, 5000u);
}

TEST_F(Viewer, SynchronizationValidationIsClean) {
    // Every overlay and the swapchain copy, with the layer's synchronization checks on.
    CliResult r = runCommand("VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT " +
                             std::string(QUINTESS_XVFB_RUN) + " -a " + QUINTESS_VIEWER + " " + data("bb/torus.json") +
                             " --size 200x150 --frames 6 --wireframe --control-net --mesh-edges --shading g1-error"
                             " --screenshot " + file("sync.png") + " --validation");
    expectClean(r);
}

TEST_F(Viewer, AValidationMessageFailsTheRun) {
    // The best-practices checks always find something in this program (small dedicated
    // allocations, the debug-utils extension, ...): proof that a recorded warning makes the
    // viewer exit 3 with the messages on stderr and no screenshot.
    const std::string shot = file("bp.png");
    CliResult r = runCommand("VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_BEST_PRACTICES_EXT " +
                             std::string(QUINTESS_XVFB_RUN) + " -a " + QUINTESS_VIEWER + " " + data("bb/torus.json") +
                             " --size 160x120 --frames 1 --screenshot " + shot + " --validation");
    EXPECT_EQ(r.exitCode, 3) << r.out << r.err;
    EXPECT_NE(r.err.find("BestPractices"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("the Vulkan validation layer reported"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(shot));
}

TEST_F(Viewer, CurvatureModeTitleNamesTheMapRange) {
    CliResult r = runViewer(data("bb/torus.json") + " --size 160x120 --frames 2 --shading mean-curvature --validation");
    expectClean(r);
    EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(mean-curvature \(H -?[0-9.e+-]+ \.\. -?[0-9.e+-]+\))"))) << r.out;
}

TEST_F(Viewer, ReportsFrameTimesAndPatchCounts) {
    CliResult r = runViewer(data("bb/torus.json") + " --size 200x150 --frames 12 --level 6 --validation");
    expectClean(r);
    EXPECT_NE(r.out.find("12 frames: first"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("FIFO"), std::string::npos) << r.out;
    // The title names the file, the patch count and kind, level, shading and frame time.
    EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(title: quintess-viewer - torus\.json - \d+ BB surface patches - level 6 - lit - [0-9.]+ ms)")))
        << r.out;
    std::printf("%s", r.out.c_str());
}

// --animate: frame N's patches built on the GPU in the frame's command buffer render as the same
// frame built on the CPU (PosePlan::update, copied in); frame 1 is the rest pose, the static
// local construction; later frames move. Measured on lavapipe: 0 pixels over the threshold
// between the GPU and CPU poses (max difference 1: float against double control points); the
// budget leaves a few pixels for drivers that round the two differently.
constexpr size_t kAnimatedMaxBad = 16;

TEST_F(Viewer, AnimatedTwistBuiltOnTheGpuMatchesTheCpuPoseAndMoves) {
    const std::string mesh = data("meshes/loop_toroidal_tet.obj"), view = " --size 256x200 --yaw 30 --pitch 20";
    const std::string rest = file("rest.png"), first = file("first.png"), gpu = file("gpu.png"), cpu = file("cpu.png");
    expectClean(runViewer(mesh + view + " --patches local --frames 1 --screenshot " + rest + " --validation"));
    expectClean(runViewer(mesh + view + " --animate twist --frames 1 --screenshot " + first + " --validation"));
    // Synchronization validation on the GPU runs: the construction, its barriers and the draw.
    CliResult g = runCommand("VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT " +
                             std::string(QUINTESS_XVFB_RUN) + " -a " + QUINTESS_VIEWER + " " + mesh + view +
                             " --animate twist --frames 12 --screenshot " + gpu + " --validation");
    expectClean(g);
    std::printf("%s", g.out.c_str());
    EXPECT_NE(g.out.find("animation: 12 frames posed"), std::string::npos) << g.out;
    EXPECT_TRUE(std::regex_search(g.out, std::regex(R"(title: .*Gregory triangle patches.*\| construction [0-9.]+ ms/frame \(vulkan\))")))
        << g.out;
    CliResult c = runViewer(mesh + view + " --animate twist --pose-device cpu --frames 12 --screenshot " + cpu +
                            " --validation");
    expectClean(c);
    EXPECT_NE(c.out.find("construction"), std::string::npos) << c.out;
    EXPECT_TRUE(std::regex_search(c.out, std::regex(R"(\(cpu\), \d+ folded corners)"))) << c.out;

    const DiffFigures atRest = diff(first, rest);
    EXPECT_LE(atRest.bad, kAnimatedMaxBad);
    EXPECT_GE(atRest.maxDifference, 0); // the summary line was parsed
    const DiffFigures posed = diff(gpu, cpu);
    EXPECT_LE(posed.bad, kAnimatedMaxBad);
    EXPECT_GE(posed.maxDifference, 0);
    // Measured: 11041 of 51200 pixels over the threshold at frame 12.
    const DiffFigures moved = diff(gpu, rest);
    EXPECT_GT(moved.bad, 3000u);
}

TEST_F(Viewer, AnimatedWaveMovesTheMesh) {
    const std::string mesh = data("meshes/loop_toroidal_tet.obj"), view = " --size 200x160 --shading zebra";
    const std::string rest = file("rest.png"), wave = file("wave.png");
    expectClean(runViewer(mesh + view + " --patches local --frames 1 --screenshot " + rest + " --validation"));
    expectClean(runViewer(mesh + view + " --animate wave --frames 8 --screenshot " + wave + " --validation"));
    EXPECT_GT(diff(wave, rest).bad, 1000u);
}

TEST_F(Viewer, AnimateNeedsAMeshAndTheLocalConstruction) {
    CliResult grid = runViewer(data("bb/torus.json") + " --animate twist --frames 1 --validation");
    EXPECT_EQ(grid.exitCode, 2) << grid.out << grid.err;
    EXPECT_NE(grid.err.find("is not a mesh"), std::string::npos) << grid.err;
    CliResult pn = runCommand(std::string(QUINTESS_VIEWER) + " " + data("meshes/loop_toroidal_tet.obj") +
                              " --animate twist --patches pn --frames 1");
    EXPECT_EQ(pn.exitCode, 2) << pn.out << pn.err;
    EXPECT_NE(pn.err.find("--patches 'pn' cannot be animated"), std::string::npos) << pn.err;
    CliResult motion = runCommand(std::string(QUINTESS_VIEWER) + " " + data("meshes/loop_toroidal_tet.obj") +
                                  " --animate spin --frames 1");
    EXPECT_EQ(motion.exitCode, 2) << motion.out << motion.err;
}

TEST_F(Viewer, WithoutADisplayFailsWithAClearError) {
    CliResult r = runCommand("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(QUINTESS_VIEWER) + " " +
                             data("bb/torus.json") + " --frames 1");
    EXPECT_EQ(r.exitCode, 2) << r.out << r.err; // not 128 + signal
    EXPECT_NE(r.err.find("cannot open a window"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("DISPLAY is unset"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("xvfb-run"), std::string::npos) << r.err;
    // A display that names no X server: the same clear failure, with GLFW's reason.
    CliResult bad = runCommand("env DISPLAY=:4711 " + std::string(QUINTESS_VIEWER) + " --frames 1");
    EXPECT_EQ(bad.exitCode, 2) << bad.out << bad.err;
    EXPECT_NE(bad.err.find("cannot open a window: glfwInit failed"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find(":4711"), std::string::npos) << bad.err;
}

TEST_F(Viewer, BadInputFailsWithItsNameAndShutsDown) {
    const std::string missing = file("no_such_mesh.obj");
    CliResult r = runViewer(missing + " --frames 1 --validation");
    EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("no_such_mesh.obj"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("VUID"), std::string::npos) << r.err;
}

TEST_F(Viewer, ScreenshotMustBePng) {
    CliResult r = runCommand(std::string(QUINTESS_VIEWER) + " --frames 1 --screenshot " + file("x.jpg"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("must be a .png"), std::string::npos) << r.err;
}

} // namespace

} // namespace quintess::test
