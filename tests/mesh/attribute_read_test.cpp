// Texture coordinates and colours in the OBJ, PLY and OFF readers (attribute "uv", "color"),
// and their bad-input errors.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "quintess/mesh.h"

namespace quintess::test {
namespace {

Result<TriangleMesh> parse(const std::string& bytes, MeshFormat format, const std::string& name, bool strict = true,
                           std::vector<std::string>* warnings = nullptr) {
    return parseMesh(bytes, format, name, MeshReadOptions{.strict = strict, .warnings = warnings});
}

const MeshAttribute* find(const TriangleMesh& m, const std::string& name) {
    for (const MeshAttribute& a : m.attributes)
        if (a.name == name) return &a;
    return nullptr;
}

void expectError(const Result<TriangleMesh>& r, const std::string& part) {
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find(part), std::string::npos) << r.error().message;
}

const std::string kQuad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

} // namespace

TEST(ReadObjAttributes, TexcoordsPerCornerThroughThePolygonFan) {
    // A quad with a UV seam: vertex 1 has two texture coordinates (corner 0 of each triangle
    // after the fan from vertex 1, and its second use through -1).
    Result<TriangleMesh> m = parse(kQuad + "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.25 7\n"
                                   "f 1/1 2/2 3/3 4/4\nf 2/5 1/-1 4/4\n",
                                   MeshFormat::Obj, "uv.obj");
    ASSERT_TRUE(m.ok()) << m.error().message;
    const MeshAttribute* uv = find(*m, "uv");
    ASSERT_NE(uv, nullptr);
    EXPECT_EQ(uv->components, 2u);
    ASSERT_EQ(m->triangles.size(), 3u);
    EXPECT_EQ(uv->values, (std::vector<double>{0, 0, 1, 0, 1, 1,  0, 0, 1, 1, 0, 1,  0.5, 0.25, 0.5, 0.25, 0, 1}));
}

TEST(ReadObjAttributes, TexcoordsMayFollowTheirFaces) {
    Result<TriangleMesh> m = parse("f 1/1 2/2 3/3\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n", MeshFormat::Obj, "fwd.obj");
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(find(*m, "uv")->values, (std::vector<double>{0, 0, 1, 0, 0, 1}));
}

TEST(ReadObjAttributes, VertexColours) {
    Result<TriangleMesh> m = parse("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n", MeshFormat::Obj, "c.obj");
    ASSERT_TRUE(m.ok()) << m.error().message;
    const MeshAttribute* c = find(*m, "color");
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->components, 4u);
    EXPECT_EQ(c->values, (std::vector<double>{1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1}));
    EXPECT_EQ(find(*m, "uv"), nullptr);
    // w is not a colour; some vertices coloured: dropped with a warning.
    std::vector<std::string> warnings;
    Result<TriangleMesh> partly = parse("v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0 1\nf 1 2 3\n", MeshFormat::Obj, "p.obj", true, &warnings);
    ASSERT_TRUE(partly.ok()) << partly.error().message;
    EXPECT_TRUE(partly->attributes.empty());
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("p.obj:2:"), std::string::npos) << warnings[0];
}

TEST(ReadObjAttributes, BadTexcoordsNameFileAndLine) {
    expectError(parse(kQuad + "vt 0 0\nf 1/1 2/2 3/1\n", MeshFormat::Obj, "range.obj"),
                "range.obj:6: texture coordinate index 2 out of range (the file has 1 texture coordinates)");
    expectError(parse(kQuad + "vt 0 0\nf 1/-2 2/1 3/1\n", MeshFormat::Obj, "rel.obj"), "rel.obj:6: relative texture coordinate index -2");
    expectError(parse(kQuad + "vt 0 0\nf 1/1 2/1 3/1\nf 1 3 4\n", MeshFormat::Obj, "mix.obj"),
                "mix.obj:7: face corner has no texture coordinate index, but other faces' corners have one");
    expectError(parse(kQuad + "vt 0 0\nf 1/1 2 3/1\n", MeshFormat::Obj, "mix1.obj"), "mix1.obj:6: face corner has no texture");
    expectError(parse(kQuad + "vt nan 0\nf 1/1 2/1 3/1\n", MeshFormat::Obj, "nan.obj"), "nan.obj:5: texture coordinate u is not finite");
    expectError(parse(kQuad + "vt 0 inf\nf 1/1 2/1 3/1\n", MeshFormat::Obj, "inf.obj"), "inf.obj:5: texture coordinate v is not finite");
    expectError(parse(kQuad + "vt\nf 1/1 2/1 3/1\n", MeshFormat::Obj, "empty.obj"), "empty.obj:5: vt statement without");
    expectError(parse(kQuad + "vt 0 0 0 0\nf 1/1 2/1 3/1\n", MeshFormat::Obj, "many.obj"), "many.obj:5: too many values");
    expectError(parse("v 0 0 0 1 nan 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", MeshFormat::Obj, "cn.obj"), "cn.obj:1: vertex colour");
    // Lenient: the mix drops the texture coordinates with a warning naming the line.
    std::vector<std::string> warnings;
    Result<TriangleMesh> lenient = parse(kQuad + "vt 0 0\nf 1/1 2/1 3/1\nf 1 3 4\n", MeshFormat::Obj, "mix.obj", false, &warnings);
    ASSERT_TRUE(lenient.ok()) << lenient.error().message;
    EXPECT_TRUE(lenient->attributes.empty());
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("mix.obj:7:"), std::string::npos);
}

TEST(ReadPlyAttributes, VertexTexcoordsAndUcharColours) {
    for (const char* names : {"s t", "u v", "texture_u texture_v"}) {
        std::string n = names, a = n.substr(0, n.find(' ')), b = n.substr(n.find(' ') + 1);
        Result<TriangleMesh> m = parse("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                       "property float z\nproperty float " + a + "\nproperty float " + b +
                                       "\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                                       "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                       "0 0 0 0 0.5 255 0 0\n1 0 0 1 0.5 0 255 0\n0 1 0 0 1 0 0 51\n3 0 1 2\n",
                                       MeshFormat::Ply, "v.ply");
        ASSERT_TRUE(m.ok()) << m.error().message;
        ASSERT_NE(find(*m, "uv"), nullptr) << names;
        EXPECT_EQ(find(*m, "uv")->values, (std::vector<double>{0, 0.5, 1, 0.5, 0, 1}));
        ASSERT_NE(find(*m, "color"), nullptr);
        EXPECT_EQ(find(*m, "color")->values, (std::vector<double>{1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 0.2, 1}));
    }
}

TEST(ReadPlyAttributes, FaceTexcoordListsAndFloatColoursBinary) {
    std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                    "property float z\nproperty float red\nproperty float green\nproperty float blue\nproperty float alpha\n"
                    "element face 1\nproperty list uchar int vertex_indices\nproperty list uchar float texcoord\nend_header\n";
    auto f32 = [&](float v) { char b[4]; std::memcpy(b, &v, 4); s.append(b, 4); };
    const float verts[4][7] = {{0, 0, 0, 0.25f, 0.5f, 1, 1}, {1, 0, 0, 1, 1, 1, 0.5f}, {1, 1, 0, 0, 0, 0, 1}, {0, 1, 0, 1, 0, 0, 1}};
    for (const auto& v : verts)
        for (float x : v) f32(x);
    s.push_back(4);
    for (int32_t i : {0, 1, 2, 3}) { char b[4]; std::memcpy(b, &i, 4); s.append(b, 4); }
    s.push_back(8);
    for (float t : {0.f, 0.f, 1.f, 0.f, 1.f, 1.f, 0.f, 1.f}) f32(t);
    Result<TriangleMesh> m = parse(s, MeshFormat::Ply, "f.ply");
    ASSERT_TRUE(m.ok()) << m.error().message;
    ASSERT_EQ(m->triangles.size(), 2u);
    EXPECT_EQ(find(*m, "uv")->values, (std::vector<double>{0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1}));
    const std::vector<double>& c = find(*m, "color")->values;
    ASSERT_EQ(c.size(), 24u);
    EXPECT_EQ(std::vector<double>(c.begin(), c.begin() + 8), (std::vector<double>{0.25, 0.5, 1, 1, 1, 1, 1, 0.5}));
}

TEST(ReadPlyAttributes, BadTexcoordsNameTheLine) {
    const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                             "element face 1\nproperty list uchar int vertex_indices\nproperty list uchar float texcoord\nend_header\n"
                             "0 0 0\n1 0 0\n0 1 0\n";
    std::vector<std::string> warnings;
    Result<TriangleMesh> shortList = parse(head + "3 0 1 2 4 0 0 1 0\n", MeshFormat::Ply, "short.ply", true, &warnings);
    ASSERT_TRUE(shortList.ok()) << shortList.error().message;
    EXPECT_TRUE(shortList->attributes.empty());
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("short.ply:14: face 0: texcoord list has 4 values for 3 corners"), std::string::npos) << warnings[0];
    expectError(parse(head + "3 0 1 2 6 0 0 1 nan 0 1\n", MeshFormat::Ply, "nan.ply"), "nan.ply:14: face 0: texture coordinate is not finite");
    expectError(parse("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                      "property float s\nproperty float t\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                      "0 0 0 0 0\n1 0 0 inf 0\n0 1 0 0 0\n3 0 1 2\n",
                      MeshFormat::Ply, "vnan.ply"),
                "vnan.ply:13: vertex 1: texture coordinate is not finite");
}

TEST(ReadOffAttributes, VertexAndFaceColours) {
    Result<TriangleMesh> coff = parse("COFF\n3 1 0\n0 0 0 255 0 0\n1 0 0 0 255 0 255\n0 1 0 0 0 0.5 0.5\n3 0 1 2\n",
                                      MeshFormat::Off, "c.off");
    ASSERT_TRUE(coff.ok()) << coff.error().message;
    EXPECT_EQ(find(*coff, "color")->values, (std::vector<double>{1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 0.5, 0.5}));
    Result<TriangleMesh> faces = parse("OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 255 0 0\n3 0 2 3 0.5 0.5 0.5\n",
                                       MeshFormat::Off, "f.off");
    ASSERT_TRUE(faces.ok()) << faces.error().message;
    EXPECT_EQ(find(*faces, "color")->values,
              (std::vector<double>{1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 0.5, 0.5, 0.5, 1, 0.5, 0.5, 0.5, 1, 0.5, 0.5, 0.5, 1}));
    Result<TriangleMesh> some = parse("OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 255 0 0\n3 0 2 3\n", MeshFormat::Off, "s.off");
    ASSERT_TRUE(some.ok());
    EXPECT_TRUE(some->attributes.empty());
    expectError(parse("COFF\n3 1 0\n0 0 0\n1 0 0 0 1 0\n0 1 0 0 0 1\n3 0 1 2\n", MeshFormat::Off, "n.off"), "n.off:3: vertex 0 has no colour");
    expectError(parse("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 1 1\n", MeshFormat::Off, "two.off"), "two.off:6: a colour needs 3 or 4 values");
}

} // namespace quintess::test
