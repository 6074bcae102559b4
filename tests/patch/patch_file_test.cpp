// Patch file round trip and rejection of damaged files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "io/file_io.h"
#include "quintess/patch_table.h"

namespace quintess::test {
namespace fs = std::filesystem;

namespace {

PatchTable twoTriangles() {
    PatchTable t;
    t.type = PatchType::QuinticTriangle;
    for (int i = 0; i < 30; ++i) t.controlPoints.push_back({i * 0.5, -i, i * i, 1.0});
    for (int p = 0; p < 2; ++p)
        for (uint32_t i = 0; i < 21; ++i) t.controlIndices.push_back(p * 9 + i);
    t.edges.resize(6);
    t.edges[0] = {1, 2, 0};
    t.edges[5] = {0, 0, 0};
    t.source.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    t.source.cornerVertices = {0, 1, 2, 1, 3, 2};
    t.source.cornerNormals.assign(6, glm::dvec3(0, 0, 1));
    return t;
}

std::string tempPath(const std::string& name) {
    return (fs::temp_directory_path() / ("quintess_test_" + name)).string();
}

} // namespace

// Every field of the table and its source, each with values that differ between its entries (a
// field read into the wrong place, or not at all, changes the result).
TEST(PatchFile, RoundTripsEveryField) {
    PatchTable t = twoTriangles();
    t.edges[1] = {UINT32_MAX, UINT32_MAX, kEdgeBoundary};
    t.edges[2] = {1, 0, kEdgeCrease};
    t.edges[3] = {0, 2, kEdgeCrease};
    t.edges[4] = {UINT32_MAX, 7, kEdgeBoundary | kEdgeCrease};
    for (size_t c = 0; c < t.source.cornerNormals.size(); ++c)
        t.source.cornerNormals[c] = glm::normalize(glm::dvec3(1.0 + c, -0.5 * c, 2.0));
    t.source.weights = {0.5, 1.0, 1.5, 2.0};
    t.source.rows = 2;
    t.source.cols = 3;
    t.source.endU = EndCondition::Given;
    t.source.endV = EndCondition::Closed;
    ASSERT_TRUE(validatePatchTable(t).ok());
    const std::string path = tempPath("roundtrip.qtp");
    ASSERT_TRUE(writePatchFile(t, path).ok());
    Result<PatchTable> r = readPatchFile(path);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->type, t.type);
    EXPECT_EQ(r->controlPoints, t.controlPoints);
    EXPECT_EQ(r->controlIndices, t.controlIndices);
    ASSERT_EQ(r->edges.size(), t.edges.size());
    for (size_t e = 0; e < t.edges.size(); ++e) {
        EXPECT_EQ(r->edges[e].neighbourPatch, t.edges[e].neighbourPatch) << "edge " << e;
        EXPECT_EQ(r->edges[e].neighbourEdge, t.edges[e].neighbourEdge) << "edge " << e;
        EXPECT_EQ(r->edges[e].flags, t.edges[e].flags) << "edge " << e;
    }
    EXPECT_EQ(r->source.points, t.source.points);
    EXPECT_EQ(r->source.weights, t.source.weights);
    EXPECT_EQ(r->source.cornerNormals, t.source.cornerNormals);
    EXPECT_EQ(r->source.cornerVertices, t.source.cornerVertices);
    EXPECT_EQ(r->source.rows, 2u);
    EXPECT_EQ(r->source.cols, 3u);
    EXPECT_EQ(r->source.endU, EndCondition::Given);
    EXPECT_EQ(r->source.endV, EndCondition::Closed);
    fs::remove(path);
}

// One patch: CIDX (84 bytes), EDGE (36) and SCVX (12) are not multiples of 8, so the sections
// after them start after padding.
TEST(PatchFile, RoundTripsSectionsThatNeedPadding) {
    PatchTable t = twoTriangles();
    t.controlIndices.resize(21);
    t.edges.assign(3, PatchEdge{});
    t.edges[1].flags = kEdgeBoundary | kEdgeCrease;
    t.source.cornerVertices = {3, 1, 2};
    t.source.cornerNormals = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    ASSERT_TRUE(validatePatchTable(t).ok());
    const std::string path = tempPath("padded.qtp");
    ASSERT_TRUE(writePatchFile(t, path).ok());
    Result<PatchTable> r = readPatchFile(path);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->controlIndices, t.controlIndices);
    ASSERT_EQ(r->edges.size(), 3u);
    EXPECT_EQ(r->edges[1].flags, t.edges[1].flags);
    EXPECT_EQ(r->source.points, t.source.points);
    EXPECT_EQ(r->source.cornerVertices, t.source.cornerVertices);
    EXPECT_EQ(r->source.cornerNormals, t.source.cornerNormals);
    fs::remove(path);
}

TEST(PatchFile, RoundTripsGregoryTriangles) {
    PatchTable t = twoTriangles();
    t.type = PatchType::GregoryTriangle;
    t.controlIndices.clear();
    for (int p = 0; p < 2; ++p)
        for (uint32_t i = 0; i < 24; ++i) t.controlIndices.push_back(p * 6 + i);
    const std::string path = tempPath("gregory.qtp");
    ASSERT_TRUE(writePatchFile(t, path).ok());
    Result<PatchTable> r = readPatchFile(path);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->type, PatchType::GregoryTriangle);
    EXPECT_EQ(r->patchCount(), 2u);
    EXPECT_EQ(r->controlIndices, t.controlIndices);
    EXPECT_EQ(r->controlPoints, t.controlPoints);
    ASSERT_EQ(r->edges.size(), 6u);
    EXPECT_EQ(r->edges[0].neighbourPatch, 1u);
    EXPECT_EQ(r->source.cornerNormals, t.source.cornerNormals);
    // 21 indices per patch are a damaged Gregory table
    t.controlIndices.resize(42);
    EXPECT_FALSE(validatePatchTable(t).ok());
    fs::remove(path);
}

TEST(PatchFile, RejectsDamagedFiles) {
    const std::string path = tempPath("damaged.qtp");
    ASSERT_TRUE(writePatchFile(twoTriangles(), path).ok());
    Result<std::string> bytes = io::readWholeFile(path);
    ASSERT_TRUE(bytes.ok());
    // Every truncation is rejected with a message naming the file.
    for (size_t len : {size_t(0), size_t(7), size_t(16), size_t(40), bytes->size() / 2, bytes->size() - 8}) {
        ASSERT_TRUE(io::writeFileAtomically(path, std::string_view(*bytes).substr(0, len)).ok());
        Result<PatchTable> r = readPatchFile(path);
        EXPECT_FALSE(r.ok()) << "truncated to " << len;
        if (!r.ok()) {
            EXPECT_NE(r.error().message.find(path), std::string::npos);
        }
    }
    // An index out of range is caught by validation.
    std::string corrupt = *bytes;
    const size_t cidx = corrupt.find("CIDX");
    ASSERT_NE(cidx, std::string::npos);
    const uint32_t huge = 1000000;
    std::memcpy(corrupt.data() + cidx + 16, &huge, 4);
    ASSERT_TRUE(io::writeFileAtomically(path, corrupt).ok());
    Result<PatchTable> r = readPatchFile(path);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("out of range"), std::string::npos) << r.error().message;
    fs::remove(path);
}

TEST(PatchFile, UnwritablePathFailsWithoutPartialFile) {
    const PatchTable t = twoTriangles();
    Status st = writePatchFile(t, "/nonexistent-dir/x.qtp");
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("/nonexistent-dir/x.qtp"), std::string::npos);
    EXPECT_FALSE(fs::exists("/nonexistent-dir/x.qtp"));
}

TEST(PatchFile, MissingFileNamesThePath) {
    Result<PatchTable> r = readPatchFile("/nonexistent/none.qtp");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("/nonexistent/none.qtp"), std::string::npos);
}

// Found by fuzz_patch_file: a section with zero payload bytes (memcpy from a null pointer).
TEST(PatchFile, EmptySectionsAreHandled) {
    std::string bytes = "QUINTESS";
    const uint32_t version = 1, sections = 2;
    bytes.append(reinterpret_cast<const char*>(&version), 4);
    bytes.append(reinterpret_cast<const char*>(&sections), 4);
    const uint32_t head[8] = {1, 0, 21, 0, 0, 0, 0, 0};
    const uint32_t zero = 0;
    const uint64_t headSize = sizeof(head), empty = 0;
    bytes.append("HEAD", 4);
    bytes.append(reinterpret_cast<const char*>(&zero), 4);
    bytes.append(reinterpret_cast<const char*>(&headSize), 8);
    bytes.append(reinterpret_cast<const char*>(head), sizeof(head));
    bytes.append("CPTS", 4);
    bytes.append(reinterpret_cast<const char*>(&zero), 4);
    bytes.append(reinterpret_cast<const char*>(&empty), 8);
    Result<PatchTable> r = parsePatchFile(bytes, "empty-sections");
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->patchCount(), 0u);
}

TEST(PatchFile, AttributesRoundTripAndOldFilesStillRead) {
    PatchTable t = twoTriangles();
    const std::string path = tempPath("attributes.qtp");
    ASSERT_TRUE(writePatchFile(t, path).ok());
    Result<std::string> withoutAttributes = io::readWholeFile(path);
    ASSERT_TRUE(withoutAttributes.ok());
    EXPECT_EQ(withoutAttributes->find("ATTR"), std::string::npos);  // unchanged for tables without
    t.attributes.push_back({"uv", 2, {0, 0, 1, 0, 0, 1, 1, 0, 1, 1, 0, 1}});
    t.attributes.push_back({"a_longer_name_past_eight", 1, {1, 2, 3, 4, 5, 6}});
    ASSERT_TRUE(writePatchFile(t, path).ok());
    Result<PatchTable> r = readPatchFile(path);
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->attributes.size(), 2u);
    EXPECT_EQ(r->attributes[0].name, "uv");
    EXPECT_EQ(r->attributes[0].components, 2u);
    EXPECT_EQ(r->attributes[0].values, t.attributes[0].values);
    EXPECT_EQ(r->attributes[1].name, "a_longer_name_past_eight");
    EXPECT_EQ(r->attributes[1].values, t.attributes[1].values);
    EXPECT_EQ(r->controlPoints, t.controlPoints);
    // Every truncation of the attribute file is an error, never a crash.
    Result<std::string> bytes = io::readWholeFile(path);
    ASSERT_TRUE(bytes.ok());
    for (size_t len = bytes->find("ATTR"); len < bytes->size(); len += 3)
        EXPECT_FALSE(parsePatchFile(std::string_view(*bytes).substr(0, len), "cut").ok()) << len;
    // A damaged component count is caught by validation, a damaged value count by the parser.
    std::string corrupt = *bytes;
    const size_t attr = corrupt.find("ATTR") + 16;
    const uint32_t components = 3;
    std::memcpy(corrupt.data() + attr + 8, &components, 4);
    Result<PatchTable> bad = parsePatchFile(corrupt, "bad");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("attribute 0 'uv': 12 values, expected 18"), std::string::npos) << bad.error().message;
    corrupt = *bytes;
    const uint64_t values = 1u << 30;
    std::memcpy(corrupt.data() + attr + 16, &values, 8);
    bad = parsePatchFile(corrupt, "bad");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("section ATTR: attribute 0 'uv': 1073741824 values run past"), std::string::npos)
        << bad.error().message;
    fs::remove(path);
}

TEST(PatchFile, AttributeValidation) {
    PatchTable t = twoTriangles();
    t.attributes = {{"uv", 2, std::vector<double>(12, 0.0)}};
    EXPECT_TRUE(validatePatchTable(t).ok());
    auto expect = [&](PatchAttribute a, const std::string& part) {
        PatchTable u = t;
        u.attributes.push_back(std::move(a));
        Status st = validatePatchTable(u);
        ASSERT_FALSE(st.ok()) << part;
        EXPECT_NE(st.error().message.find(part), std::string::npos) << st.error().message;
    };
    expect({"uv", 2, std::vector<double>(12, 0.0)}, "attribute 1 'uv': the name is used twice");
    expect({"", 1, std::vector<double>(6, 0.0)}, "name must have 1 to 255 bytes");
    expect({"w", 5, std::vector<double>(30, 0.0)}, "5 components (1 to 4 accepted)");
    expect({"w", 1, std::vector<double>(5, 0.0)}, "5 values, expected 6");
    expect({"w", 1, {0, 0, 0, 0, std::nan(""), 0}}, "attribute 1 'w': patch 1: value is not finite");
}

} // namespace quintess::test
