// Meshes from the wild on the command line: glTF and STL input, the repair summary line and the
// warnings, --strict (today's errors) and --weld, and animate's rest-and-pose repair.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace quintess::test {

namespace fs = std::filesystem;

namespace {

std::string wild(const std::string& name) { return std::string(QUINTESS_TEST_DATA_DIR) + "/wild/" + name; }

fs::path tmpFile(const std::string& name) { return tempPath("cli_repair", name); }

double g1Angle(const fs::path& patches) {
    const CliResult c = runQuintess("check '" + patches.string() + "' --json");
    EXPECT_EQ(c.exitCode, 0) << c.err;
    const nlohmann::json j = nlohmann::json::parse(c.out, nullptr, false);
    return j.is_object() ? j["g1_max_angle_rad"].get<double>() : 1.0;
}

} // namespace

TEST(RepairCli, G1RepairsByDefaultAndSummarisesOnOneLine) {
    const fs::path out = tmpFile("wuson.qtp");
    const CliResult r = runQuintess("g1 '" + wild("assimp/Wuson.off") + "' -o '" + out.string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out.rfind("wrote 3732 patches to ", 0), 0u) << r.out;  // the first line is as before
    EXPECT_NE(r.out.find("\nrepaired: 1080 vertices welded, 1 bowtie vertex split\n"), std::string::npos) << r.out;
    EXPECT_LE(g1Angle(out), 1e-9);
}

TEST(RepairCli, StrictGivesTodaysErrors) {
    const fs::path out = tmpFile("strict.qtp");
    fs::remove(out);
    const CliResult bowtie = runQuintess("g1 '" + wild("assimp/Wuson.off") + "' -o '" + out.string() + "' --strict");
    EXPECT_EQ(bowtie.exitCode, 2);
    EXPECT_NE(bowtie.err.find("non-manifold (bowtie) vertex"), std::string::npos) << bowtie.err;
    EXPECT_FALSE(fs::exists(out));
    const CliResult ply = runQuintess("g1 '" + wild("assimp/Wuson.ply") + "' -o '" + out.string() + "' --strict");
    EXPECT_EQ(ply.exitCode, 2);
    EXPECT_NE(ply.err.find("Wuson.ply:3: unknown PLY header keyword 'Created'"), std::string::npos) << ply.err;
    const CliResult normal = runQuintess("g1 '" + wild("assimp/spider.obj") + "' -o '" + out.string() + "' --strict");
    EXPECT_EQ(normal.exitCode, 2);
    EXPECT_NE(normal.err.find("zero-length normal"), std::string::npos) << normal.err;
}

TEST(RepairCli, WarningsNameTheLineOrVertex) {
    const fs::path out = tmpFile("ply.qtp");
    const CliResult r = runQuintess("g1 '" + wild("repair/created_by_header.ply") + "' -o '" + out.string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("quintess g1: warning: " + wild("repair/created_by_header.ply") +
                         ":3: header line 'Created by Blender3D 247"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.out.find("repaired:"), std::string::npos) << r.out;  // a skipped line is no repair
    const CliResult n = runQuintess("g1 '" + wild("repair/zero_normal.obj") + "' -o '" + out.string() + "'");
    ASSERT_EQ(n.exitCode, 0) << n.err;
    EXPECT_NE(n.err.find("vertex 4: zero-length file normal (at triangle 0 (face 0, line 13)) replaced"), std::string::npos)
        << n.err;
    EXPECT_NE(n.out.find("\nrepaired: 1 zero-length or non-finite normal replaced\n"), std::string::npos) << n.out;
}

TEST(RepairCli, WeldMergesNearCoincidentVertices) {
    const fs::path out = tmpFile("weld.qtp");
    const CliResult exact = runQuintess("g1 '" + wild("repair/near_duplicate_vertices.obj") + "' -o '" + out.string() + "'");
    ASSERT_EQ(exact.exitCode, 0) << exact.err;
    EXPECT_EQ(exact.out.find("repaired:"), std::string::npos) << exact.out;
    const CliResult welded =
        runQuintess("g1 '" + wild("repair/near_duplicate_vertices.obj") + "' -o '" + out.string() + "' --weld 1e-6");
    ASSERT_EQ(welded.exitCode, 0) << welded.err;
    EXPECT_NE(welded.out.find("\nrepaired: 20 vertices welded\n"), std::string::npos) << welded.out;
    const CliResult bad = runQuintess("g1 '" + wild("repair/near_duplicate_vertices.obj") + "' -o '" + out.string() + "' --weld -1");
    EXPECT_EQ(bad.exitCode, 2);
}

TEST(RepairCli, GltfAndStlInputBuildExactlyG1) {
    for (const char* file : {"gltf/sphere_smooth.glb", "gltf/node_transforms.gltf", "assimp/Spider_binary.stl",
                             "assimp/sphereWithHole.stl"}) {
        const fs::path out = tmpFile("in.qtp");
        for (const char* construction : {"global", "local"}) {
            const CliResult r = runQuintess("g1 '" + wild(file) + "' -o '" + out.string() + "' --construction " + construction);
            ASSERT_EQ(r.exitCode, 0) << file << ": " << r.err;
            EXPECT_LE(g1Angle(out), 1e-9) << file << " " << construction;
        }
    }
    const CliResult none = runQuintess("g1 '" + wild("gltf/lines_only.gltf") + "' -o '" + tmpFile("none.qtp").string() + "'");
    EXPECT_EQ(none.exitCode, 2);
    EXPECT_NE(none.err.find("quintess g1: warning: " + wild("gltf/lines_only.gltf") + ": glTF: mesh 0 primitive 0: LINES primitive skipped"),
              std::string::npos) << none.err;
    EXPECT_NE(none.err.find("glTF: no triangles"), std::string::npos) << none.err;
}

TEST(RepairCli, AnimateRepairsTheRestAndEveryPoseAlike) {
    // the bowtie mesh, and a pose of it moved up by 1: the split vertex moves with its source
    const std::string rest = wild("repair/bowtie.obj");
    const fs::path pose = tmpFile("pose.obj");
    {
        std::ifstream in(rest);
        std::ofstream posed(pose);
        std::string line;
        while (std::getline(in, line)) {
            if (line.rfind("v ", 0) == 0) {
                double x, y, z;
                std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z);
                posed << "v " << x << " " << y << " " << z + 1 << "\n";
            } else {
                posed << line << "\n";
            }
        }
    }
    const std::string pattern = (tmpFile("") / "pose%d.qtp").string();
    const CliResult r = runQuintess("animate '" + rest + "' '" + pose.string() + "' -o '" + pattern + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\nrepaired: 1 bowtie vertex split (the same for every pose)\n"), std::string::npos) << r.out;
    EXPECT_LE(g1Angle(tmpFile("") / "pose0.qtp"), 1e-9);
    const CliResult strict = runQuintess("animate '" + rest + "' '" + pose.string() + "' -o '" + pattern + "' --strict");
    EXPECT_EQ(strict.exitCode, 2);
    EXPECT_NE(strict.err.find("non-manifold (bowtie) vertex"), std::string::npos) << strict.err;
    // a pose with other triangles than the rest mesh as read
    const CliResult other = runQuintess("animate '" + rest + "' '" + wild("repair/flipped.obj") + "' -o '" + pattern + "'");
    EXPECT_EQ(other.exitCode, 2);
    EXPECT_NE(other.err.find("vertices, the rest mesh has"), std::string::npos) << other.err;
}

} // namespace quintess::test
