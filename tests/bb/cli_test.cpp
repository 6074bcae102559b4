// The `quintess bb`, `check` and `eval` commands on the sample inputs (tests/data/bb) and the bad
// inputs (tests/data/bad/bb): exit codes, messages, the check JSON keys, and that a failed build
// leaves no output file behind (and does not touch an existing one).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "quintess/evaluate.h"
#include "quintess/patch_table.h"

namespace quintess::test {

namespace fs = std::filesystem;

namespace {

struct CliRun {
    int code = -1;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

// One directory per test: ctest runs the tests of this executable in parallel.
fs::path tmpDir() {
    const fs::path d = fs::path(QUINTESS_BB_TMP_DIR) / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(d);
    return d;
}

CliRun quintess(const std::string& args) {
    const fs::path out = tmpDir() / "stdout.txt", err = tmpDir() / "stderr.txt";
    const std::string cmd = std::string("'") + QUINTESS_CLI_PATH + "' " + args + " >'" + out.string() + "' 2>'" +
                            err.string() + "'";
    const int status = std::system(cmd.c_str());
    CliRun r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

std::string data(const std::string& name) { return std::string(QUINTESS_TEST_DATA_DIR) + "/" + name; }

} // namespace

TEST(BBCli, EverySampleBuildsAndChecksClean) {
    for (const auto& entry : fs::directory_iterator(data("bb"))) {
        if (entry.path().extension() != ".json") continue;
        SCOPED_TRACE(entry.path().filename().string());
        const fs::path patches = tmpDir() / (entry.path().stem().string() + ".qtp");
        fs::remove(patches);
        CliRun b = quintess("bb '" + entry.path().string() + "' -o '" + patches.string() + "'");
        ASSERT_EQ(b.code, 0) << b.err;
        EXPECT_NE(b.out.find("min denominator"), std::string::npos) << b.out;
        ASSERT_TRUE(fs::exists(patches));
        CliRun c = quintess("check '" + patches.string() + "' --json");
        ASSERT_EQ(c.code, 0) << c.err;
        const nlohmann::json j = nlohmann::json::parse(c.out);
        ASSERT_EQ(j.size(), 5u) << c.out;
        for (const char* key : {"interp_max_error", "c0_max_jump", "c1_max_jump", "c2_max_jump", "min_denominator"})
            ASSERT_TRUE(j.contains(key) && j[key].is_number()) << key << " in " << c.out;
        EXPECT_LE(j["interp_max_error"].get<double>(), 1e-14);
        EXPECT_LE(j["c0_max_jump"].get<double>(), 1e-14);
        EXPECT_LE(j["c1_max_jump"].get<double>(), 1e-12);
        EXPECT_LE(j["c2_max_jump"].get<double>(), 1e-12);
        EXPECT_GT(j["min_denominator"].get<double>(), 0.0);
        CliRun table = quintess("check '" + patches.string() + "'");
        ASSERT_EQ(table.code, 0) << table.err;
        EXPECT_NE(table.out.find("C2 max jump"), std::string::npos) << table.out;
    }
}

TEST(BBCli, EvalAtPatchCornersGivesTheTorusGridPoints) {
    const fs::path patches = tmpDir() / "torus_eval.qtp", coords = tmpDir() / "torus_coords.txt";
    ASSERT_EQ(quintess("bb '" + data("bb/torus.json") + "' -o '" + patches.string() + "'").code, 0);
    // Patch (r, c) = r * 4 + c maps (0,0) to grid (r, c), (1,0) to (r, c+1), (0,1) to (r+1, c).
    std::ofstream(coords) << "0 0 0\n0 1 0\n0 0 1\n31 1 1\n13 0.5 0.5\n";
    CliRun e = quintess("eval '" + patches.string() + "' --coords '" + coords.string() + "' --derivatives 2");
    ASSERT_EQ(e.code, 0) << e.err;
    std::istringstream lines(e.out);
    std::vector<std::vector<double>> rows;
    for (std::string line; std::getline(lines, line);) {
        std::istringstream f(line);
        std::vector<double> v;
        for (double x; f >> x;) v.push_back(x);
        rows.push_back(v);
    }
    ASSERT_EQ(rows.size(), 5u);
    for (const auto& r : rows) ASSERT_EQ(r.size(), 18u); // x y z, du dv, duu duv dvv
    const nlohmann::json in = nlohmann::json::parse(slurp(data("bb/torus.json")));
    auto grid = [&](int r, int c) { return in["points"][(r % 8) * 4 + c % 4]; };
    const int expected[4][2] = {{0, 0}, {0, 1}, {1, 0}, {8, 4}}; // (31: r 7, c 3) at (1,1) wraps to (0, 0)
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(rows[i][k], grid(expected[i][0], expected[i][1])[k].get<double>(), 1e-15) << i;
    // Every column is the library's value at that coordinate, in the documented order.
    Result<PatchTable> table = readPatchFile(patches.string());
    ASSERT_TRUE(table.ok()) << table.error().message;
    const PatchCoord at[5] = {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}, {31, 1, 1}, {13, 0.5, 0.5}};
    for (int i = 0; i < 5; ++i) {
        const PatchSample s = evaluatePatch(*table, at[i], 2);
        const glm::dvec3 columns[6] = {s.position, s.du, s.dv, s.duu, s.duv, s.dvv};
        for (int c = 0; c < 6; ++c)
            for (int k = 0; k < 3; ++k)
                EXPECT_NEAR(rows[i][3 * c + k], columns[c][k], 1e-12 * (1.0 + std::abs(columns[c][k])))
                    << "row " << i << " column " << 3 * c + k;
    }
}

TEST(BBCli, UvArrayGoesThroughThePatchFileAndEvalReproducesIt) {
    const fs::path json = tmpDir() / "uv_surface.json", patches = tmpDir() / "uv_surface.qtp",
                   coords = tmpDir() / "uv_coords.txt";
    // 2 x 3 natural: patch c maps (0,0) to point c, (1,0) to c+1, (0,1) to c+3.
    std::ofstream(json) << R"({"kind": "surface", "rows": 2, "cols": 3,
        "points": [[0,0,0], [1,0,0], [2,0,0], [0,1,0], [1,1,1], [2,1,0]], "weights": [1, 1, 1, 1, 2, 1],
        "u": "natural", "v": "natural", "uv": [[0,0], [0.5,0], [1,0], [0,1], [0.5,1], [1,1]]})";
    ASSERT_EQ(quintess("bb '" + json.string() + "' -o '" + patches.string() + "'").code, 0);
    std::ofstream(coords) << "0 0 0\n0 1 0\n1 1 1\n1 0 1\n";
    CliRun e = quintess("eval '" + patches.string() + "' --coords '" + coords.string() + "' --attributes");
    ASSERT_EQ(e.code, 0) << e.err;
    std::istringstream lines(e.out);
    const double expected[4][2] = {{0, 0}, {0.5, 0}, {1, 1}, {0.5, 1}};
    int i = 0;
    for (std::string line; std::getline(lines, line); ++i) {
        std::istringstream f(line);
        std::vector<double> v;
        for (double x; f >> x;) v.push_back(x);
        ASSERT_EQ(v.size(), 5u) << line; // x y z u v
        ASSERT_LT(i, 4);
        EXPECT_NEAR(v[3], expected[i][0], 1e-12) << i;
        EXPECT_NEAR(v[4], expected[i][1], 1e-12) << i;
    }
    EXPECT_EQ(i, 4);
}

TEST(BBCli, BadInputsFailWithAMessageAndNoOutputFile) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"malformed.json", "malformed JSON"},
        {"empty.json", "malformed JSON"},
        {"nan_literal.json", "malformed JSON"},
        {"inf_overflow.json", "number overflow"},
        {"string_coordinate.json", "points[1][0] is not a number"},
        {"two_coordinates.json", "points[1] must be [x, y, z]"},
        {"weight_zero.json", "weights must be finite and > 0"},
        {"weight_negative.json", "weight of point 2 (row 1, column 0) is -2"},
        {"weight_inf.json", "number overflow"},
        {"count_mismatch.json", "rows x cols = 3 x 2 = 6"},
        {"weight_count.json", "3 weights for 4 points"},
        {"too_few_given_curve.json", "too few for end = given"},
        {"too_few_closed_curve.json", "too few for end = closed"},
        {"too_few_natural_curve.json", "too few for end = natural"},
        {"too_few_given_rows.json", "3 rows are too few for v = given"},
        {"bad_end.json", "\"u\" is \"periodic\""},
        {"missing_v.json", "missing \"v\""},
        {"unknown_kind.json", "\"kind\" is \"volume\""},
        {"unknown_key.json", "unknown key \"wieghts\""},
        {"rows_fraction.json", "\"rows\" must be a positive integer"},
        {"rows_zero.json", "\"rows\" must be a positive integer"},
        {"not_object.json", "expected a JSON object"},
        {"denominator_negative.json", "patch 0"},
        {"does_not_exist.json", "cannot read"},
    };
    size_t files = 0;
    for (const auto& entry : fs::directory_iterator(data("bad/bb"))) files += entry.path().extension() == ".json";
    EXPECT_EQ(files + 1, cases.size()) << "every bad input has an expected message";
    for (const auto& [name, message] : cases) {
        SCOPED_TRACE(name);
        const fs::path patches = tmpDir() / "bad.qtp";
        fs::remove(patches);
        CliRun r = quintess("bb '" + data("bad/bb/" + name) + "' -o '" + patches.string() + "'");
        EXPECT_EQ(r.code, 2);
        EXPECT_NE(r.err.find("quintess bb: "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
        EXPECT_FALSE(fs::exists(patches));
    }
    // An existing output file survives a failed build untouched.
    const fs::path existing = tmpDir() / "existing.qtp";
    std::ofstream(existing) << "previous";
    EXPECT_EQ(quintess("bb '" + data("bad/bb/weight_zero.json") + "' -o '" + existing.string() + "'").code, 2);
    EXPECT_EQ(slurp(existing), "previous");
    for (const auto& entry : fs::directory_iterator(tmpDir()))
        EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << "leftover " << entry.path();
}

TEST(BBCli, DenominatorMessageNamesWeightsAndTheOptionBuildsAnyway) {
    const fs::path patches = tmpDir() / "negative.qtp";
    fs::remove(patches);
    CliRun r = quintess("bb '" + data("bad/bb/denominator_negative.json") + "' -o '" + patches.string() + "'");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("not positive"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("weights are [["), std::string::npos) << r.err;
    CliRun ok = quintess("bb '" + data("bad/bb/denominator_negative.json") + "' -o '" + patches.string() +
                      "' --allow-nonpositive-denominator");
    ASSERT_EQ(ok.code, 0) << ok.err;
    EXPECT_NE(ok.err.find("warning"), std::string::npos);
    CliRun c = quintess("check '" + patches.string() + "' --json");
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_LT(nlohmann::json::parse(c.out)["min_denominator"].get<double>(), 0.0);
}

} // namespace quintess::test
