// Wavefront OBJ reader (geometry subset; see quintess/mesh.h for the rules).
//
// Reference: Wavefront "Object Files (.obj)", Appendix B1 of the Advanced Visualizer manual.
// Deviation: positive indices may refer to vertices defined later in the file (many exporters
// rely on it; the spec says "defined before"), so their range is checked after the whole file is
// read, while negative (relative) indices are resolved and checked when their line is read.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "mesh_readers.h"
#include "mesh_text.h"

namespace quintess::mesh {
namespace {

constexpr uint32_t kNone = UINT32_MAX;

// Statements that carry nothing a triangle mesh needs.
bool isIgnoredStatement(std::string_view k) {
    static constexpr std::string_view kIgnored[] = {
        "vp", "o", "g", "usemtl", "mtllib", "l", "p", "cstype", "deg", "bmat", "step",
        "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con", "mg", "bevel",
        "c_interp", "d_interp", "lod", "maplib", "usemap", "shadow_obj", "trace_obj", "ctech", "stech",
        "call", "csh"};
    for (std::string_view i : kIgnored)
        if (k == i) return true;
    return false;
}

struct Face {
    uint32_t firstCorner;
    uint32_t cornerCount;
    uint32_t line;
    uint32_t index;  // in file order, counting skipped faces
    uint32_t group;  // smoothing group
};

// Resolves one index of a face corner: 1-based or negative relative to `count` elements so far.
// Returns the 0-based index (possibly >= count for forward references), or an error text.
std::optional<std::string> resolveIndex(std::string_view token, const char* what, size_t count, int64_t& out) {
    int64_t i = 0;
    if (auto e = parseInt(token, i)) return std::string(what) + " index: " + *e;
    if (i == 0) return std::string(what) + " index 0 is invalid (OBJ indices start at 1)";
    if (i < 0) {
        if (-i > int64_t(count))
            return "relative " + std::string(what) + " index " + std::to_string(i) + " reaches before the first " + what +
                   " (only " + std::to_string(count) + " defined so far)";
        out = int64_t(count) + i;
    } else {
        if (i > int64_t(UINT32_MAX) - 1) return std::string(what) + " index " + std::to_string(i) + " is too large";
        out = i - 1;
    }
    return std::nullopt;
}

// What the statements define, before the deferred checks and the triangulation.
struct Statements {
    std::vector<glm::dvec3> positions, normals;
    std::vector<glm::dvec2> texcoords;
    std::vector<glm::dvec3> colors;      // per position, when `v` has r g b
    uint32_t coloredVertices = 0;        // positions with a colour
    uint32_t firstUncolored = 0;         // line of the first `v` without one (0: none)
    std::vector<Face> faces;
    std::vector<uint32_t> cornerVertex, cornerNormal, cornerTexcoord;  // normal, texcoord: kNone when absent
    uint32_t fileFaces = 0;
    uint32_t group = 0;       // the current smoothing group (`s off` = 0)
    bool hasGroups = false;   // the file has an `s` statement
};

// Reserves for the lines starting with "v " and "f ": counting them first avoids the copies of
// growing vectors. (An estimate: a wrong count only costs time; memory stays proportional to
// the file size.)
void reserveStatements(std::string_view bytes, Statements& st) {
    size_t v = 0, f = 0;
    for (size_t i = 0; i + 1 < bytes.size(); ++i) {
        if (i != 0 && bytes[i - 1] != '\n') continue;
        v += bytes[i] == 'v' && (bytes[i + 1] == ' ' || bytes[i + 1] == '\t');
        f += bytes[i] == 'f' && (bytes[i + 1] == ' ' || bytes[i + 1] == '\t');
    }
    st.positions.reserve(v);
    st.faces.reserve(f);
    st.cornerVertex.reserve(3 * f);
    st.cornerNormal.reserve(3 * f);
    st.cornerTexcoord.reserve(3 * f);
}

// "v x y z [w]" or "vn x y z" (after the keyword).
std::optional<Error> parseVertex(std::string_view rest, std::string_view keyword, const std::string& name,
                                 uint32_t line, const MeshReadOptions& options, Statements& st) {
    const bool isNormal = keyword == "vn";
    double xyz[3];
    std::string_view tok;
    for (int k = 0; k < 3; ++k) {
        if (!nextToken(rest, tok))
            return lineError(name, line, std::string(isNormal ? "normal" : "vertex") + " needs 3 coordinates, found " +
                                             std::to_string(k));
        if (auto e = parseDouble(tok, xyz[k])) return lineError(name, line, *e);
        if (isNormal && !options.strict) continue;  // checkNormal keeps a bad normal for repairMesh
        if (auto e = checkCoordinate(xyz[k], isNormal ? "normal component" : "coordinate"))
            return lineError(name, line, *e);
    }
    // Extra values: w (ignored), or the vertex colour r g b of many exporters (`v` only).
    double extra[4];
    int extraCount = 0;
    for (; nextToken(rest, tok); ++extraCount) {
        if (extraCount >= 4) return lineError(name, line, "too many values in a " + std::string(keyword) + " statement");
        if (auto e = parseDouble(tok, extra[extraCount])) return lineError(name, line, *e);
    }
    if (!isNormal) {
        const bool colored = extraCount == 3;
        if (colored) {
            for (int k = 0; k < 3; ++k)
                if (!std::isfinite(extra[k]))
                    return lineError(name, line, "vertex colour component " + std::to_string(k) + " is not finite");
            st.colors.resize(st.positions.size(), glm::dvec3(1.0));
            st.colors.push_back({extra[0], extra[1], extra[2]});
            ++st.coloredVertices;
        } else if (st.firstUncolored == 0) {
            st.firstUncolored = line;
        }
    }
    if (isNormal) {
        glm::dvec3 n(xyz[0], xyz[1], xyz[2]);
        if (auto e = checkNormal(n, !options.strict)) return lineError(name, line, *e);
        st.normals.push_back(n);
    } else {
        if (st.positions.size() >= UINT32_MAX - 1) return lineError(name, line, "too many vertices");
        st.positions.push_back({xyz[0], xyz[1], xyz[2]});
    }
    return std::nullopt;
}

// "vt u [v [w]]" (after the keyword); v defaults to 0, w is ignored.
std::optional<Error> parseTexcoord(std::string_view rest, const std::string& name, uint32_t line, Statements& st) {
    double uvw[3] = {0.0, 0.0, 0.0};
    std::string_view tok;
    int count = 0;
    for (; nextToken(rest, tok); ++count) {
        if (count >= 3) return lineError(name, line, "too many values in a vt statement (u [v [w]])");
        if (auto e = parseDouble(tok, uvw[count])) return lineError(name, line, *e);
        if (!std::isfinite(uvw[count]))
            return lineError(name, line, std::string("texture coordinate ") + "uvw"[count] + " is not finite");
    }
    if (count == 0) return lineError(name, line, "vt statement without a texture coordinate");
    if (st.texcoords.size() >= UINT32_MAX - 1) return lineError(name, line, "too many texture coordinates");
    st.texcoords.push_back({uvw[0], uvw[1]});
    return std::nullopt;
}

// One face corner: v | v/vt | v//vn | v/vt/vn.
std::optional<Error> parseCorner(std::string_view corner, const std::string& name, uint32_t line, Statements& st) {
    std::string_view parts[3];
    int partCount = 0;
    size_t start = 0;
    while (true) {
        const size_t slash = corner.find('/', start);
        if (partCount == 3) return lineError(name, line, "malformed face corner " + quoted(corner));
        parts[partCount++] = corner.substr(start, slash == std::string_view::npos ? std::string_view::npos : slash - start);
        if (slash == std::string_view::npos) break;
        start = slash + 1;
    }
    if (parts[0].empty()) return lineError(name, line, "face corner " + quoted(corner) + " has no vertex index");
    int64_t v = 0;
    if (auto e = resolveIndex(parts[0], "vertex", st.positions.size(), v)) return lineError(name, line, *e);
    uint32_t t = kNone;
    if (partCount >= 2 && !parts[1].empty()) {
        int64_t vt = 0;  // range checked at the end: vt may follow the face
        if (auto e = resolveIndex(parts[1], "texture coordinate", st.texcoords.size(), vt)) return lineError(name, line, *e);
        t = uint32_t(vt);
    }
    uint32_t n = kNone;
    if (partCount == 3) {
        if (parts[2].empty()) return lineError(name, line, "face corner " + quoted(corner) + " has an empty normal index");
        int64_t vn = 0;
        if (auto e = resolveIndex(parts[2], "normal", st.normals.size(), vn)) return lineError(name, line, *e);
        if (vn >= int64_t(st.normals.size()))
            return lineError(name, line, "normal index " + std::string(parts[2]) + " out of range (" +
                                             std::to_string(st.normals.size()) + " normals defined so far)");
        n = uint32_t(vn);
    }
    st.cornerVertex.push_back(uint32_t(v));
    st.cornerNormal.push_back(n);
    st.cornerTexcoord.push_back(t);
    return std::nullopt;
}

// "f c1 c2 c3 ..." (after the keyword).
std::optional<Error> parseFace(std::string_view rest, const std::string& name, uint32_t line,
                               const MeshReadOptions& options, Statements& st) {
    Face face{uint32_t(st.cornerVertex.size()), 0, line, st.fileFaces, st.group};
    std::string_view corner;
    while (nextToken(rest, corner)) {
        if (auto e = parseCorner(corner, name, line, st)) return e;
        ++face.cornerCount;
    }
    if (st.fileFaces >= UINT32_MAX - 1) return lineError(name, line, "too many faces");
    ++st.fileFaces;
    if (face.cornerCount < 3) {
        if (auto e = shortFace(options, name + ":" + std::to_string(line) + ": ", face.cornerCount)) return e;
        st.cornerVertex.resize(face.firstCorner);
        st.cornerNormal.resize(face.firstCorner);
        st.cornerTexcoord.resize(face.firstCorner);
        return std::nullopt;
    }
    st.faces.push_back(face);
    return std::nullopt;
}

// "s N" or "s off" (after the keyword): the smoothing group of the faces that follow.
std::optional<Error> parseSmoothingGroup(std::string_view rest, const std::string& name, uint32_t line, Statements& st) {
    std::string_view token;
    if (!nextToken(rest, token)) return lineError(name, line, "smoothing group statement without a group ('s N' or 's off')");
    int64_t group = 0;
    if (token != "off") {
        if (parseInt(token, group) || group < 0 || group > int64_t(UINT32_MAX))
            return lineError(name, line, "smoothing group: expected a non-negative integer or 'off', found " + quoted(token));
    }
    st.group = uint32_t(group);
    st.hasGroups = true;
    return std::nullopt;
}

// Forward vertex references are in range, and normals are given for all corners or none.
// Returns whether the corners have normals.
Result<bool> checkCorners(const Statements& st, const std::string& name) {
    const uint32_t vertexCount = uint32_t(st.positions.size());
    uint32_t withNormal = 0;
    for (uint32_t n : st.cornerNormal) withNormal += n != kNone;
    const bool useNormals = withNormal == st.cornerNormal.size();
    if (withNormal != 0 && !useNormals) {
        for (const Face& f : st.faces)
            for (uint32_t k = 0; k < f.cornerCount; ++k)
                if (st.cornerNormal[f.firstCorner + k] == kNone)
                    return lineError(name, f.line, "face corner has no normal index, but other faces' corners have one "
                                                   "(give every corner a normal, as v//vn or v/vt/vn, or none)");
    }
    for (const Face& f : st.faces) {
        for (uint32_t k = 0; k < f.cornerCount; ++k)
            if (st.cornerVertex[f.firstCorner + k] >= vertexCount)
                return lineError(name, f.line, "vertex index " + std::to_string(uint64_t(st.cornerVertex[f.firstCorner + k]) + 1) +
                                                   " out of range (the file has " + std::to_string(vertexCount) + " vertices)");
    }
    return useNormals;
}

// Texture coordinate indices are in range, and given for all corners or none: a mix is an error
// in a strict read, and drops the texture coordinates with a warning otherwise. Returns whether
// the corners have texture coordinates.
Result<bool> checkTexcoords(const Statements& st, const std::string& name, const MeshReadOptions& options) {
    uint32_t withTexcoord = 0;
    for (uint32_t t : st.cornerTexcoord) withTexcoord += t != kNone;
    if (withTexcoord == 0) return false;
    for (const Face& f : st.faces)
        for (uint32_t k = 0; k < f.cornerCount; ++k) {
            const uint32_t t = st.cornerTexcoord[f.firstCorner + k];
            if (t != kNone && t >= st.texcoords.size())
                return lineError(name, f.line, "texture coordinate index " + std::to_string(uint64_t(t) + 1) +
                                                   " out of range (the file has " + std::to_string(st.texcoords.size()) +
                                                   " texture coordinates)");
        }
    if (withTexcoord == st.cornerTexcoord.size()) return true;
    for (const Face& f : st.faces)
        for (uint32_t k = 0; k < f.cornerCount; ++k)
            if (st.cornerTexcoord[f.firstCorner + k] == kNone) {
                const std::string what = "face corner has no texture coordinate index, but other faces' corners have one";
                if (options.strict)
                    return lineError(name, f.line, what + " (give every corner a texture coordinate, as v/vt or v/vt/vn, or none)");
                warn(options, name + ":" + std::to_string(f.line) + ": " + what + ": texture coordinates ignored");
                return false;
            }
    return false;
}

// Appends the per-corner values of the triangles of one polygon (`local`: its corner triples).
void appendCornerValues(std::vector<double>& values, const std::vector<std::array<uint32_t, 3>>& local,
                        const auto& valueOfCorner) {
    for (const auto& tri : local)
        for (uint32_t k : tri) valueOfCorner(k, values);
}

} // namespace

Result<TriangleMesh> parseObj(std::string_view bytes, const std::string& name, const MeshReadOptions& options) {
    if (bytes.empty()) return Error{name + ": empty file"};
    if (uint32_t nul = lineOfFirstNul(bytes)) return lineError(name, nul, "binary data (a NUL byte) in a text OBJ file");

    Statements st;
    reserveStatements(bytes, st);
    LineReader reader(bytes);
    std::string_view raw;
    while (reader.next(raw)) {
        const uint32_t line = reader.lineNumber();
        std::string_view rest = stripComment(raw);
        std::string_view keyword;
        if (!nextToken(rest, keyword)) continue;
        if (keyword == "v" || keyword == "vn") {
            if (auto e = parseVertex(rest, keyword, name, line, options, st)) return *e;
        } else if (keyword == "vt") {
            if (auto e = parseTexcoord(rest, name, line, st)) return *e;
        } else if (keyword == "f" || keyword == "fo") {
            if (auto e = parseFace(rest, name, line, options, st)) return *e;
        } else if (keyword == "s") {
            if (auto e = parseSmoothingGroup(rest, name, line, st)) return *e;
        } else if (!isIgnoredStatement(keyword)) {
            return lineError(name, line, "unknown OBJ statement " + quoted(keyword));
        }
    }
    if (st.faces.empty() && st.fileFaces > 0)
        return Error{name + ": no triangles (its " + std::to_string(st.fileFaces) + " faces have fewer than 3 vertices)"};
    if (st.faces.empty()) return Error{name + ": no faces (the file has " + std::to_string(st.positions.size()) + " vertices and no 'f' lines)"};
    Result<bool> useNormals = checkCorners(st, name);
    if (!useNormals) return useNormals.error();
    Result<bool> useTexcoords = checkTexcoords(st, name, options);
    if (!useTexcoords) return useTexcoords.error();
    const bool useColors = st.coloredVertices == st.positions.size();
    if (st.coloredVertices > 0 && !useColors)
        warn(options, name + ":" + std::to_string(st.firstUncolored) +
                          ": vertex without a colour (r g b), but other vertices have one: vertex colours ignored");
    std::vector<double> uv, color;

    TriangleMesh mesh;
    mesh.sourceName = name;
    mesh.positions = std::move(st.positions);
    size_t triangleCount = 0;
    for (const Face& f : st.faces) triangleCount += f.cornerCount - 2;
    reserveTriangles(mesh, triangleCount, *useNormals);
    if (st.hasGroups) mesh.smoothingGroups.reserve(triangleCount);
    std::vector<std::array<uint32_t, 3>> local;
    for (const Face& f : st.faces) {
        appendPolygon(mesh, &st.cornerVertex[f.firstCorner], f.cornerCount, f.index, f.line, options,
                      name + ":" + std::to_string(f.line) + ": ", local);
        if (st.hasGroups) mesh.smoothingGroups.insert(mesh.smoothingGroups.end(), local.size(), f.group);
        if (*useNormals) {
            const uint32_t* n = &st.cornerNormal[f.firstCorner];
            for (const auto& tri : local)
                for (uint32_t k : tri) mesh.cornerNormals.push_back(st.normals[n[k]]);
        }
        if (*useTexcoords)
            appendCornerValues(uv, local, [&](uint32_t k, std::vector<double>& out) {
                const glm::dvec2 t = st.texcoords[st.cornerTexcoord[f.firstCorner + k]];
                out.insert(out.end(), {t.x, t.y});
            });
        if (useColors)
            appendCornerValues(color, local, [&](uint32_t k, std::vector<double>& out) {
                const glm::dvec3 c = st.colors[st.cornerVertex[f.firstCorner + k]];
                out.insert(out.end(), {c.x, c.y, c.z, 1.0});
            });
    }
    if (*useTexcoords) mesh.attributes.push_back({"uv", 2, std::move(uv)});
    if (useColors) mesh.attributes.push_back({"color", 4, std::move(color)});
    return mesh;
}

} // namespace quintess::mesh
