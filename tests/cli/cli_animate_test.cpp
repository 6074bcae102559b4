// `quintess g1 --construction local` and `quintess animate`: the construction named on the output
// line, exact G1 through `quintess check --json`, one patch file per pose (the pattern's numbering,
// the per-pose lines), and bad input (exit 2, nothing written for a pose that failed).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "quintess/mesh.h"
#include "quintess/patch_table.h"

namespace quintess::test {

namespace fs = std::filesystem;

namespace {

std::string data(const std::string& name) { return std::string(QUINTESS_TEST_DATA_DIR) + "/" + name; }

fs::path tmpDir() {
    const fs::path d = fs::temp_directory_path() / ("qt_cli_animate_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

// Writes `mesh` with `positions` as an OBJ file.
void writeObj(const fs::path& path, const TriangleMesh& mesh, const std::vector<glm::dvec3>& positions) {
    std::ofstream out(path);
    out.precision(17);
    for (const glm::dvec3& p : positions) out << "v " << p.x << " " << p.y << " " << p.z << "\n";
    for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
}

std::vector<glm::dvec3> twisted(const TriangleMesh& mesh, double angle) {
    std::vector<glm::dvec3> p = mesh.positions;
    for (glm::dvec3& v : p) {
        const double a = angle * v.z / 1.7, x = v.x, z = v.z;
        v.x = std::cos(a) * x - std::sin(a) * z;
        v.z = std::sin(a) * x + std::cos(a) * z;
    }
    return p;
}

nlohmann::json checkJson(const fs::path& patches) {
    const CliResult c = runQuintess("check '" + patches.string() + "' --json");
    EXPECT_EQ(c.exitCode, 0) << c.err;
    return nlohmann::json::parse(c.out, nullptr, false);
}

TEST(CliLocal, G1ConstructionLocalIsExactlyG1AndNamed) {
    const fs::path out = tmpDir() / "cow_local.qtp";
    const CliResult g1 = runQuintess("g1 " + data("meshes/cgal_cow.off") + " --construction local -o " + out.string());
    ASSERT_EQ(g1.exitCode, 0) << g1.err;
    EXPECT_NE(g1.out.find("wrote 5804 patches to "), std::string::npos) << g1.out;
    EXPECT_NE(g1.out.find(", local construction"), std::string::npos) << g1.out;
    Result<PatchTable> table = readPatchFile(out.string());
    ASSERT_TRUE(table.ok()) << table.error().message;
    EXPECT_EQ(table->type, PatchType::GregoryTriangle);
    const nlohmann::json j = checkJson(out);
    ASSERT_TRUE(j.is_object());
    EXPECT_LE(j["g1_max_angle_rad"].get<double>(), 1e-9);
    EXPECT_LE(j["c0_max_gap"].get<double>(), 1e-12);
    EXPECT_LE(j["interp_max_error"].get<double>(), 1e-12);
    EXPECT_LE(j["normal_max_angle_rad"].get<double>(), 1e-9);
    EXPECT_LE(j["g1_residual"].get<double>(), 1e-9);
    EXPECT_LE(j["surface_excursion"].get<double>(), 0.35);  // measured 0.337

    const CliResult global = runQuintess("g1 " + data("meshes/cgal_cow.off") + " -o " + (tmpDir() / "cow.qtp").string());
    ASSERT_EQ(global.exitCode, 0) << global.err;
    EXPECT_NE(global.out.find(", global construction"), std::string::npos) << global.out;

    const CliResult bad = runQuintess("g1 " + data("meshes/cgal_cow.off") + " --construction sideways -o " + out.string());
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("'sideways'"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("global or local"), std::string::npos) << bad.err;
}

TEST(CliAnimate, OnePatchFilePerPoseNumberedFromZero) {
    Result<TriangleMesh> rest = readMesh(data("meshes/loop_xord_interior.obj"));
    ASSERT_TRUE(rest.ok());
    const fs::path dir = tmpDir() / "twist";
    fs::create_directories(dir);
    std::string poses;
    std::vector<std::vector<glm::dvec3>> positions;
    for (int i = 0; i < 4; ++i) {
        positions.push_back(twisted(*rest, 0.3 * i));
        const fs::path pose = dir / ("pose" + std::to_string(i) + ".obj");
        writeObj(pose, *rest, positions.back());
        poses += " " + pose.string();
    }
    for (const char* construction : {"local", "global"}) {
        SCOPED_TRACE(construction);
        const std::string pattern = (dir / (std::string(construction) + "_f%03d.qtp")).string();
        const CliResult c = runQuintess("animate " + data("meshes/loop_xord_interior.obj") + poses + " -o " + pattern +
                                        " --construction " + construction);
        ASSERT_EQ(c.exitCode, 0) << c.err;
        EXPECT_NE(c.out.find(std::string("planned ") + construction + " construction of 69 triangles"), std::string::npos)
            << c.out;
        const std::regex line(R"(pose (\d): .* -> .*_f00(\d)\.qtp: update [0-9.]+ us \([0-9.]+ us per face\))");
        int lines = 0;
        for (std::sregex_iterator it(c.out.begin(), c.out.end(), line), end; it != end; ++it, ++lines)
            EXPECT_EQ((*it)[1], (*it)[2]);
        EXPECT_EQ(lines, 4) << c.out;
        for (int i = 0; i < 4; ++i) {
            char name[64];
            std::snprintf(name, sizeof name, "%s_f%03d.qtp", construction, i);
            Result<PatchTable> table = readPatchFile((dir / name).string());
            ASSERT_TRUE(table.ok()) << table.error().message;
            // the patches interpolate this pose's vertices, and are exactly G1
            ASSERT_EQ(table->source.points.size(), positions[size_t(i)].size());
            for (size_t v = 0; v < positions[size_t(i)].size(); ++v)
                EXPECT_LE(glm::length(table->source.points[v] - positions[size_t(i)][v]), 1e-12);
            const nlohmann::json j = checkJson(dir / name);
            EXPECT_LE(j["g1_max_angle_rad"].get<double>(), 1e-9) << name;
            EXPECT_LE(j["interp_max_error"].get<double>(), 1e-12) << name;
        }
    }
}

TEST(CliAnimate, BadPosesExitTwoAndWriteNothingForThem) {
    Result<TriangleMesh> rest = readMesh(data("meshes/loop_toroidal_tet.obj"));
    ASSERT_TRUE(rest.ok());
    const fs::path dir = tmpDir() / "bad";
    fs::create_directories(dir);
    const fs::path good = dir / "good.obj", fewer = dir / "fewer.obj", nan = dir / "nan.obj";
    writeObj(good, *rest, rest->positions);
    TriangleMesh small = *rest;
    small.triangles.pop_back();
    writeObj(fewer, small, rest->positions);
    {
        std::ofstream out(nan);
        out << "v nan 0 0\n";
    }
    const std::string pattern = (dir / "p%d.qtp").string();
    const CliResult c = runQuintess("animate " + good.string() + " " + good.string() + " " + fewer.string() + " " +
                                    nan.string() + " " + good.string() + " -o " + pattern);
    EXPECT_EQ(c.exitCode, 2);
    EXPECT_NE(c.err.find("pose 1 ("), std::string::npos) << c.err;
    EXPECT_NE(c.err.find("71 triangles, the rest mesh has 72"), std::string::npos) << c.err;
    EXPECT_NE(c.err.find("pose 2 ("), std::string::npos) << c.err;
    EXPECT_TRUE(fs::exists(dir / "p0.qtp"));
    EXPECT_FALSE(fs::exists(dir / "p1.qtp"));
    EXPECT_FALSE(fs::exists(dir / "p2.qtp"));
    EXPECT_TRUE(fs::exists(dir / "p3.qtp"));

    for (const char* badPattern : {"p.qtp", "p%d_%d.qtp", "p%s.qtp"}) {
        const CliResult p = runQuintess("animate " + good.string() + " " + good.string() + " -o " +
                                        (dir / badPattern).string());
        EXPECT_EQ(p.exitCode, 2) << badPattern;
        EXPECT_NE(p.err.find("integer conversion"), std::string::npos) << p.err;
    }
}

} // namespace
} // namespace quintess::test
