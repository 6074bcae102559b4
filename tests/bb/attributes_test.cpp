// Per-point attributes of BB splines ("uv", "color"): interpolated with the patch's own rational
// basis, reproducing the given values at the grid points; bad arrays are errors naming them.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "bb_test_util.h"
#include "quintess/bb_spline.h"
#include "quintess/evaluate.h"

namespace quintess::test {
namespace {

constexpr EndCondition kModes[3] = {EndCondition::Natural, EndCondition::Closed, EndCondition::Given};

// A "uv" attribute equal to the points' (x, y): the phantom rule is the positions' own, so the
// interpolated attribute must equal the surface's (x, y) everywhere, not only at grid points.
BBPointAttribute xyAttribute(const std::vector<glm::dvec3>& points) {
    BBPointAttribute a{"uv", 2, {}};
    for (const glm::dvec3& p : points) {
        a.values.push_back(p.x);
        a.values.push_back(p.y);
    }
    return a;
}

} // namespace

TEST(BBAttributes, SurfaceUvReproducesTheGridValuesAndFollowsTheBasis) {
    std::mt19937 rng(22);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (EndCondition eu : kModes)
        for (EndCondition ev : kModes) {
            const uint32_t rows = 5, cols = 6;
            const std::vector<glm::dvec3> p = wavyGrid(rows, cols, rng);
            const std::vector<double> w = randomWeights(p.size(), rng);
            Result<BBSpline> s = buildBBSplineSurface(rows, cols, p, w, eu, ev);
            ASSERT_TRUE(s.ok()) << s.error().message;
            // Arbitrary values at the grid points, and the (x, y) copy.
            BBPointAttribute given{"uv", 2, {}};
            for (size_t i = 0; i < p.size(); ++i) {
                given.values.push_back(uniform(rng));
                given.values.push_back(uniform(rng));
            }
            BBPointAttribute xy = xyAttribute(p);
            xy.name = "xy";
            ASSERT_TRUE(addBBSplineAttributes(*s, std::vector<BBPointAttribute>{given, xy}).ok());
            const PatchTable& t = s->table;
            ASSERT_EQ(t.attributes.size(), 2u);
            const uint32_t patchesU = bbPatchCount(cols, eu);
            for (uint32_t patch = 0; patch < t.patchCount(); ++patch) {
                const uint32_t pu = patch % patchesU, pv = patch / patchesU;
                for (int corner = 0; corner < 4; ++corner) {
                    const int du = corner & 1, dv = corner >> 1;
                    const uint32_t c = (bbPatchStartPoint(pu, cols, eu) + du) % cols;
                    const uint32_t r = (bbPatchStartPoint(pv, rows, ev) + dv) % rows;
                    double uv[2];
                    evaluateAttribute(t, 0, {patch, double(du), double(dv)}, uv);
                    const size_t i = size_t(r) * cols + c;
                    EXPECT_NEAR(uv[0], given.values[2 * i], 1e-12) << "patch " << patch << " corner " << corner;
                    EXPECT_NEAR(uv[1], given.values[2 * i + 1], 1e-12) << "patch " << patch << " corner " << corner;
                }
                for (int k = 0; k < 4; ++k) {
                    const PatchCoord coord{patch, uniform(rng), uniform(rng)};
                    double v[2];
                    evaluateAttribute(t, 1, coord, v);
                    const glm::dvec3 pos = evaluatePatch(t, coord, 0).position;
                    EXPECT_NEAR(v[0], pos.x, 1e-12);
                    EXPECT_NEAR(v[1], pos.y, 1e-12);
                }
            }
        }
}

TEST(BBAttributes, CurveColorFromJsonGetsAlphaOneAndInterpolates) {
    const std::string doc = R"({"kind": "curve", "points": [[0,0,0], [1,1,0], [2,0.5,1], [3.5,1,0], [4,0,0]],
        "weights": [1, 1.5, 1, 0.8, 1], "end": "natural",
        "color": [[1,0,0], [0,1,0], [0,0,1,0.5], [1,1,0], [0.2,0.3,0.4]],
        "uv": [[0,0], [0.25,0], [0.5,0], [0.75,0], [1,0]]})";
    Result<BBSplineInput> in = parseBBSplineJson(doc, "doc");
    ASSERT_TRUE(in.ok()) << in.error().message;
    Result<BBSpline> s = buildBBSpline(*in);
    ASSERT_TRUE(s.ok()) << s.error().message;
    const PatchTable& t = s->table;
    ASSERT_EQ(t.attributes.size(), 2u);
    EXPECT_EQ(t.attributes[0].name, "uv");
    EXPECT_EQ(t.attributes[1].name, "color");
    EXPECT_EQ(t.attributes[1].components, 4u);
    const double expected[5][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 0.5}, {1, 1, 0, 1}, {0.2, 0.3, 0.4, 1}};
    for (uint32_t patch = 0; patch < t.patchCount(); ++patch)
        for (int end = 0; end < 2; ++end) {
            double c[4];
            evaluateAttribute(t, 1, {patch, double(end), 0.0}, c);
            for (int k = 0; k < 4; ++k) EXPECT_NEAR(c[k], expected[patch + end][k], 1e-12);
        }
}

TEST(BBAttributes, WrongLengthsAreErrorsNamingTheArray) {
    const std::string surface = R"({"kind": "surface", "rows": 2, "cols": 3,
        "points": [[0,0,0], [1,0,0], [2,0,0], [0,1,0], [1,1,1], [2,1,0]], "u": "natural", "v": "natural", )";
    Result<BBSplineInput> shortUv = parseBBSplineJson(surface + R"("uv": [[0,0], [1,0], [2,0], [0,1], [1,1]]})", "s.json");
    ASSERT_FALSE(shortUv.ok());
    EXPECT_NE(shortUv.error().message.find("\"uv\" has 5 entries; expected 6"), std::string::npos)
        << shortUv.error().message;
    EXPECT_NE(shortUv.error().message.find("s.json"), std::string::npos);
    Result<BBSplineInput> badEntry =
        parseBBSplineJson(surface + R"("color": [[0,0,0], [1,0,0], [2,0], [0,1,0], [1,1,1], [2,1,0]]})", "s.json");
    ASSERT_FALSE(badEntry.ok());
    EXPECT_NE(badEntry.error().message.find("color[2] must be an array of 3 or 4 numbers"), std::string::npos)
        << badEntry.error().message;
    Result<BBSplineInput> notArray = parseBBSplineJson(surface + R"("uv": 3})", "s.json");
    ASSERT_FALSE(notArray.ok());
    EXPECT_NE(notArray.error().message.find("\"uv\" must be an array"), std::string::npos);

    // The library entry point checks the count too.
    std::mt19937 rng(1);
    const std::vector<glm::dvec3> p = wavyGrid(3, 3, rng);
    Result<BBSpline> s = buildBBSplineSurface(3, 3, p, {}, EndCondition::Natural, EndCondition::Natural);
    ASSERT_TRUE(s.ok());
    const BBPointAttribute bad{"uv", 2, std::vector<double>(17, 0.0)};
    const Status st = addBBSplineAttributes(*s, std::span<const BBPointAttribute>(&bad, 1));
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("attribute \"uv\": 17 values given, expected 18"), std::string::npos)
        << st.error().message;
    EXPECT_TRUE(s->table.attributes.empty());
}

} // namespace quintess::test
