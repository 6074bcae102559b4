// `quintess g1` with every --normals mode and --crease-angle, checked through `quintess check
// --json` (the keys and bounds) and `quintess eval` (the output format and the
// (u,v) = (0,0) / (1,0) / (0,1) = first / second / third corner parameterization).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace quintess::test {

namespace fs = std::filesystem;

namespace {

std::string data(const std::string& name) { return std::string(QUINTESS_TEST_DATA_DIR) + "/" + name; }

fs::path tmpFile(const std::string& name) { return tempPath("cli_g1", name); }

nlohmann::json checkJson(const fs::path& patches) {
    const CliResult c = runQuintess("check '" + patches.string() + "' --json");
    EXPECT_EQ(c.exitCode, 0) << c.err;
    return nlohmann::json::parse(c.out, nullptr, false);
}

void expectExactG1(const nlohmann::json& j) {
    ASSERT_TRUE(j.is_object());
    for (const char* key : {"g1_max_angle_rad", "c0_max_gap", "interp_max_error", "normal_max_angle_rad",
                            "g1_residual", "x_vertices", "max_excursion", "surface_excursion"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_LE(j["g1_max_angle_rad"].get<double>(), 1e-9);
    EXPECT_LE(j["c0_max_gap"].get<double>(), 1e-12);
    EXPECT_LE(j["interp_max_error"].get<double>(), 1e-12);
    EXPECT_LE(j["normal_max_angle_rad"].get<double>(), 1e-9);
    EXPECT_LE(j["max_excursion"].get<double>(), 0.75);
    // the surface lies within its control points' excursion (to rounding, on flat meshes)
    EXPECT_LE(j["surface_excursion"].get<double>(), j["max_excursion"].get<double>() + 1e-12);
}

std::vector<std::vector<double>> evalLines(const std::string& out) {
    std::vector<std::vector<double>> lines;
    std::istringstream in(out);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        std::vector<double> v;
        double x;
        while (ls >> x) v.push_back(x);
        lines.push_back(v);
    }
    return lines;
}

// `quintess g1 MESH --OPTION value` for each value: every result exactly G1; returns the patch
// files' texts in order (fewer when a build failed, which is then a test failure already).
std::vector<std::string> buildEach(const std::string& mesh, const std::string& prefix,
                                   const std::string& option, std::initializer_list<const char*> values) {
    std::vector<std::string> files;
    for (const char* value : values) {
        SCOPED_TRACE(value);
        const fs::path out = tmpFile(prefix + value + ".qtp");
        const CliResult r = runQuintess("g1 '" + mesh + "' -o '" + out.string() + "' " + option + " " + value);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        if (r.exitCode != 0) break;
        expectExactG1(checkJson(out));
        files.push_back(readTextFile(out.string()));
    }
    return files;
}

} // namespace

TEST(G1Cli, EveryNormalModeIsExactlyG1AndTheModesDiffer) {
    const std::string mesh = data("meshes/loop_toroidal_tet.obj");
    const std::vector<std::string> files =
        buildEach(mesh, "tet_", "--normals", {"auto", "angle", "area", "loop", "sphere"});
    ASSERT_EQ(files.size(), 5u);
    EXPECT_EQ(files[0], files[1]);  // auto = angle for a mesh without vn
    EXPECT_NE(files[1], files[2]);  // angle- and area-weighted normals differ on this mesh
    EXPECT_NE(files[1], files[3]);  // and so do Loop limit normals
    EXPECT_NE(files[2], files[3]);
    EXPECT_NE(files[1], files[4]);  // Max's sphere weights differ from all of them
    EXPECT_NE(files[3], files[4]);
}

TEST(G1Cli, TangentLengthsOption) {
    // cgal_sphere966 has no vn: auto = fitted for its angle-weighted normals, and arc differs
    const std::string mesh = data("meshes/cgal_sphere966.obj");
    const std::vector<std::string> files =
        buildEach(mesh, "sphere_", "--tangent-lengths", {"auto", "fitted", "arc"});
    ASSERT_EQ(files.size(), 3u);
    EXPECT_EQ(files[0], files[1]);
    EXPECT_NE(files[1], files[2]);
    const fs::path none = tmpFile("sphere_bad.qtp");
    const CliResult bad = runQuintess("g1 '" + mesh + "' -o '" + none.string() + "' --tangent-lengths longer");
    EXPECT_NE(bad.exitCode, 0);
    EXPECT_NE(bad.err.find("longer"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(none));
}

// --part-faces and --threads: the solve in parts (docs/CONCEPTS.md), reported on the output line;
// the thread count does not change the file; the default solves this mesh at once.
TEST(G1Cli, PartFacesAndThreadsOptions) {
    const std::string mesh = data("meshes/cgal_sphere966.obj");  // 1928 triangles
    const fs::path one = tmpFile("parts_t1.qtp"), two = tmpFile("parts_t2.qtp"), whole = tmpFile("whole.qtp");
    const CliResult a = runQuintess("g1 '" + mesh + "' -o '" + one.string() + "' --part-faces 400 --threads 1");
    ASSERT_EQ(a.exitCode, 0) << a.err;
    EXPECT_NE(a.out.find(", solved in 5 parts"), std::string::npos) << a.out;
    expectExactG1(checkJson(one));
    const CliResult b = runQuintess("g1 '" + mesh + "' -o '" + two.string() + "' --part-faces 400 --threads 2");
    ASSERT_EQ(b.exitCode, 0) << b.err;
    EXPECT_EQ(readTextFile(one.string()), readTextFile(two.string()));
    const CliResult c = runQuintess("g1 '" + mesh + "' -o '" + whole.string() + "'");
    ASSERT_EQ(c.exitCode, 0) << c.err;
    EXPECT_EQ(c.out.find("solved in"), std::string::npos) << c.out;
    EXPECT_NE(readTextFile(one.string()), readTextFile(whole.string()));
    const CliResult bad = runQuintess("g1 '" + mesh + "' -o '" + tmpFile("bad.qtp").string() + "' --part-faces -3");
    EXPECT_NE(bad.exitCode, 0);
    EXPECT_NE(bad.err.find("part-faces"), std::string::npos) << bad.err;
}

TEST(G1Cli, FileNormalsAreReproducedAndRequired) {
    const fs::path out = tmpFile("skew.qtp");
    const CliResult r = runQuintess("g1 '" + data("g1/skew_octahedron.obj") + "' -o '" + out.string() +
                                    "' --normals file --x-tolerance 0.6");
    // The skew octahedron's vertices are 17-34 degrees from X: snapping them up to 0.6 rad keeps
    // the excursion at 0.5 edge lengths (3.9 with the default 0.2)
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectExactG1(checkJson(out));
    const fs::path loose = tmpFile("skew_default.qtp");
    ASSERT_EQ(runQuintess("g1 '" + data("g1/skew_octahedron.obj") + "' -o '" + loose.string() + "'").exitCode, 0);
    EXPECT_GT(checkJson(loose)["max_excursion"].get<double>(), 1.0);

    const fs::path none = tmpFile("no_vn.qtp");
    fs::remove(none);
    const CliResult e = runQuintess("g1 '" + data("meshes/loop_toroidal_tet.obj") + "' -o '" + none.string() +
                                    "' --normals file");
    EXPECT_NE(e.exitCode, 0);
    EXPECT_NE(e.err.find("normal"), std::string::npos) << e.err;
    EXPECT_FALSE(fs::exists(none));

    const CliResult bad = runQuintess("g1 '" + data("meshes/loop_toroidal_tet.obj") + "' -o '" + none.string() +
                                      "' --normals sideways");
    EXPECT_NE(bad.exitCode, 0);
    EXPECT_NE(bad.err.find("sideways"), std::string::npos) << bad.err;
}

TEST(G1Cli, FoldingFileNormalsAreRejectedAndEstimatedOnesTilted) {
    // folded_normals.obj: a grid folded over at one vertex, with its angle-weighted normals as vn
    const std::string mesh = data("g1/folded_normals.obj");
    const fs::path out = tmpFile("folded.qtp");
    fs::remove(out);
    const CliResult file = runQuintess("g1 '" + mesh + "' -o '" + out.string() + "' --strict");
    EXPECT_EQ(file.exitCode, 2);
    EXPECT_NE(file.err.find("folded_normals.obj: G1 construction: the file normal of vertex 17: the normal of "
                            "triangle 31 (face 31, line 134) is 89.2 deg from the vertex normal"),
              std::string::npos) << file.err;
    EXPECT_FALSE(fs::exists(out));
    const CliResult angle = runQuintess("g1 '" + mesh + "' -o '" + out.string() + "' --normals angle");
    ASSERT_EQ(angle.exitCode, 0) << angle.err;
    EXPECT_NE(angle.out.find(", 2 vertex normals tilted so that no triangle faces away from them"), std::string::npos)
        << angle.out;
    expectExactG1(checkJson(out));
    // without --strict the file normals are repaired: tilted the same way, with a warning
    const CliResult repaired = runQuintess("g1 '" + mesh + "' -o '" + out.string() + "'");
    ASSERT_EQ(repaired.exitCode, 0) << repaired.err;
    EXPECT_NE(repaired.err.find("quintess g1: warning: " + mesh + ": vertex 17: file normal tilted by "), std::string::npos)
        << repaired.err;
    EXPECT_NE(repaired.out.find("\nrepaired: 2 folding normals tilted\n"), std::string::npos) << repaired.out;
    expectExactG1(checkJson(out));
}

TEST(G1Cli, FoldedFansAreSpreadAndWarned) {
    // CGAL's corner_poly.off: four vertices whose fans fold over themselves, read as a fan from
    // each polygon's first vertex (--strict: without it, its two concave hexagons are ear-clipped
    // and no fan folds)
    const fs::path out = tmpFile("corner_poly.qtp");
    fs::remove(out);
    const CliResult clipped = runQuintess("g1 '" + data("meshes/cgal_corner_poly.off") + "' -o '" + out.string() + "'");
    ASSERT_EQ(clipped.exitCode, 0) << clipped.err;
    EXPECT_EQ(clipped.out.find("spread out"), std::string::npos) << clipped.out;
    EXPECT_NE(clipped.err.find("cgal_corner_poly.off:17: concave face of 6 vertices triangulated by ear clipping"),
              std::string::npos) << clipped.err;
    expectExactG1(checkJson(out));
    const CliResult r =
        runQuintess("g1 '" + data("meshes/cgal_corner_poly.off") + "' -o '" + out.string() + "' --strict");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find(", 4 vertex fans with tangents spread out"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("quintess g1: warning: 4 vertices (the first: vertex 8) have fans folded over themselves"),
              std::string::npos) << r.err;
    expectExactG1(checkJson(out));
}

TEST(G1Cli, FactorisationFallbackIsQuietAndFarPointsAreWarned) {
    // mpi_triang.off's first factorisation is not positive definite (the LU fallback takes over);
    // CHOLMOD printed a warning line per attempt (on stdout, before the one line quintess g1 prints)
    const fs::path out = tmpFile("mpi_triang.qtp");
    const CliResult r = runQuintess("g1 '" + data("meshes/cgal_mpi_triang.off") + "' -o '" + out.string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err.find("CHOLMOD"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("CHOLMOD"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.rfind("wrote 180 patches", 0), 0u) << r.out;
    // its needles (h/L down to 1e-3) still take a control point 3 edge lengths away (38.7, next to
    // them, before fairingTriangle): a warning that names the patch (the one line on stderr)
    EXPECT_EQ(r.err, "quintess g1: warning: patch 50 (vertices 32 17 39) has a control point 3.0 edge lengths "
                     "from its triangle (a fold, a cone tip, or needle or cap triangles nearby)\n");
}

TEST(G1Cli, KinkedCreasesAreReported) {
    // CGAL's tripod.off at 50 deg: three crease vertices whose sectors cannot hold a fan
    const fs::path out = tmpFile("tripod.qtp");
    const CliResult r = runQuintess("g1 '" + data("meshes/cgal_tripod.off") + "' -o '" + out.string() +
                                    "' --crease-angle 50");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find(", 3 crease vertices given one normal (kinked creases)"), std::string::npos) << r.out;
    expectExactG1(checkJson(out));
}

TEST(G1Cli, CreaseAngleSplitsNormalsAndKeepsC0) {
    // loop_pole64 is a cone-like fan: at 20 degrees some edges become creases
    const fs::path smooth = tmpFile("pole.qtp"), creased = tmpFile("pole_crease.qtp");
    ASSERT_EQ(runQuintess("g1 '" + data("meshes/loop_pole64.obj") + "' -o '" + smooth.string() + "'").exitCode, 0);
    const CliResult r = runQuintess("g1 '" + data("meshes/loop_pole64.obj") + "' -o '" + creased.string() +
                                    "' --crease-angle 20");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = checkJson(creased);
    expectExactG1(j);  // G1 across the non-crease edges, C0 everywhere
    EXPECT_NE(readTextFile(smooth.string()), readTextFile(creased.string()));
}

TEST(G1Cli, EvalFormatAndCornerParameterization) {
    const fs::path out = tmpFile("tet_eval.qtp"), coords = tmpFile("coords.txt");
    ASSERT_EQ(runQuintess("g1 '" + data("meshes/loop_toroidal_tet.obj") + "' -o '" + out.string() + "'").exitCode, 0);
    {
        std::ofstream c(coords);
        c << "0 0 0\n0 1 0\n0 0 1\n1 0.25 0.25\n";
    }
    // the first face's vertices, from the OBJ (v lines in order; f lines 1-based)
    std::vector<std::vector<double>> v;
    std::vector<int> face;
    {
        std::ifstream in(data("meshes/loop_toroidal_tet.obj"));
        std::string line;
        while (std::getline(in, line)) {
            std::istringstream ls(line);
            std::string tag;
            ls >> tag;
            if (tag == "v") {
                double x, y, z;
                ls >> x >> y >> z;
                v.push_back({x, y, z});
            } else if (tag == "f" && face.empty()) {
                std::string item;
                while (ls >> item) face.push_back(std::stoi(item.substr(0, item.find('/'))) - 1);
            }
        }
    }
    ASSERT_EQ(face.size(), 3u) << "the test expects an all-triangle OBJ";
    for (int d = 0; d <= 2; ++d) {
        const CliResult r = runQuintess("eval '" + out.string() + "' --coords '" + coords.string() +
                                        "' --derivatives " + std::to_string(d));
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const auto lines = evalLines(r.out);
        ASSERT_EQ(lines.size(), 4u);
        const size_t width = d == 0 ? 3 : d == 1 ? 9 : 18;
        for (const auto& l : lines) EXPECT_EQ(l.size(), width);
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(lines[size_t(k)][size_t(c)], v[size_t(face[size_t(k)])][size_t(c)], 1e-14);
    }
}

// `check --max KEY=VALUE` / `--min KEY=VALUE`: exit 0 within the limits, 1 (with the metric on
// stderr) beyond one, 2 for a limit that is malformed or names no metric of the patch family.
// The limits are placed around the values the same check measured.
TEST(G1Cli, CheckLimitsGateTheExitStatus) {
    const fs::path out = tmpFile("tet_limits.qtp");
    ASSERT_EQ(runQuintess("g1 '" + data("meshes/loop_toroidal_tet.obj") + "' -o '" + out.string() + "'").exitCode, 0);
    const nlohmann::json j = checkJson(out);
    ASSERT_TRUE(j.is_object());
    const double angle = j["g1_max_angle_rad"].get<double>();
    const double excursion = j["max_excursion"].get<double>();
    const std::string check = "check '" + out.string() + "' ";
    char limits[256];
    std::snprintf(limits, sizeof limits, "--max g1_max_angle_rad=%.17g --max max_excursion=%.17g --min x_vertices=0",
                  angle * 2 + 1e-300, excursion * 1.01);
    CliResult r = runQuintess(check + limits);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("g1_max_angle_rad"), std::string::npos);  // the report is printed
    std::snprintf(limits, sizeof limits, "--json --max max_excursion=%.17g", excursion * 0.99);
    r = runQuintess(check + limits);
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("max_excursion"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("above the --max"), std::string::npos) << r.err;
    EXPECT_TRUE(nlohmann::json::parse(r.out, nullptr, false).is_object());  // still the whole report
    r = runQuintess(check + "--min x_vertices=1000000");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("x_vertices"), std::string::npos) << r.err;
    r = runQuintess(check + "--max c2_max_jump=1");  // a BB metric
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("no such metric"), std::string::npos) << r.err;
    // BB patches have their own metrics
    const fs::path bb = tmpFile("torus_limits.qtp");
    ASSERT_EQ(runQuintess("bb '" + data("bb/torus.json") + "' -o '" + bb.string() + "'").exitCode, 0);
    r = runQuintess("check '" + bb.string() + "' --max c2_max_jump=1e-12 --min min_denominator=0.5");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    r = runQuintess("check '" + bb.string() + "' --min min_denominator=2");
    EXPECT_EQ(r.exitCode, 1) << r.err;
    r = runQuintess("check '" + bb.string() + "' --max g1_max_angle_rad=1");
    EXPECT_EQ(r.exitCode, 2) << r.err;
    for (const char* bad : {"--max g1_max_angle_rad", "--max g1_max_angle_rad=", "--max =1", "--min x_vertices=abc",
                            "--max g1_max_angle_rad=inf"}) {
        r = runQuintess(check + bad);
        EXPECT_EQ(r.exitCode, 2) << bad;
        EXPECT_NE(r.err.find("quintess check:"), std::string::npos) << bad << ": " << r.err;
    }
}

} // namespace quintess::test
