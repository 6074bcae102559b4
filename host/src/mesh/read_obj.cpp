// Wavefront OBJ reader (geometry subset; see quintess/mesh.h for the rules).
//
// Reference: Wavefront "Object Files (.obj)", Appendix B1 of the Advanced Visualizer manual.
// Deviation: positive indices may refer to vertices defined later in the file (many exporters
// rely on it; the spec says "defined before"), so their range is checked after the whole file is
// read, while negative (relative) indices are resolved and checked when their line is read.
#include <array>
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
        "vt", "vp", "o", "g", "s", "usemtl", "mtllib", "l", "p", "cstype", "deg", "bmat", "step",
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

} // namespace

Result<TriangleMesh> parseObj(std::string_view bytes, const std::string& name) {
    if (bytes.empty()) return Error{name + ": empty file"};
    if (uint32_t nul = lineOfFirstNul(bytes)) return lineError(name, nul, "binary data (a NUL byte) in a text OBJ file");

    TriangleMesh mesh;
    mesh.sourceName = name;
    std::vector<glm::dvec3> normals;
    std::vector<Face> faces;
    std::vector<uint32_t> cornerVertex, cornerNormal;  // cornerNormal: kNone when absent

    // Count the lines starting with "v " and "f " first: reserving avoids the copies of a growing
    // vector, which were a third of the time on a 50 MB file. (An estimate: a count too small or
    // too large only costs time; memory stays proportional to the file size.)
    {
        size_t v = 0, f = 0;
        for (size_t i = 0; i + 1 < bytes.size(); ++i) {
            if (i != 0 && bytes[i - 1] != '\n') continue;
            v += bytes[i] == 'v' && (bytes[i + 1] == ' ' || bytes[i + 1] == '\t');
            f += bytes[i] == 'f' && (bytes[i + 1] == ' ' || bytes[i + 1] == '\t');
        }
        mesh.positions.reserve(v);
        faces.reserve(f);
        cornerVertex.reserve(3 * f);
        cornerNormal.reserve(3 * f);
    }
    LineReader reader(bytes);
    std::string_view raw;
    while (reader.next(raw)) {
        const uint32_t line = reader.lineNumber();
        std::string_view rest = stripComment(raw);
        std::string_view keyword;
        if (!nextToken(rest, keyword)) continue;
        if (keyword == "v" || keyword == "vn") {
            const bool isNormal = keyword == "vn";
            double xyz[3];
            std::string_view tok;
            for (int k = 0; k < 3; ++k) {
                if (!nextToken(rest, tok))
                    return lineError(name, line, std::string(isNormal ? "normal" : "vertex") + " needs 3 coordinates, found " +
                                                     std::to_string(k));
                if (auto e = parseDouble(tok, xyz[k])) return lineError(name, line, *e);
                if (auto e = checkCoordinate(xyz[k], isNormal ? "normal component" : "coordinate"))
                    return lineError(name, line, *e);
            }
            // Extra values (w, or the r g b of some exporters) are ignored, but must be numbers.
            for (int extra = 0; nextToken(rest, tok); ++extra) {
                double ignored;
                if (auto e = parseDouble(tok, ignored)) return lineError(name, line, *e);
                if (extra >= 4) return lineError(name, line, "too many values in a " + std::string(keyword) + " statement");
            }
            if (isNormal) {
                glm::dvec3 n(xyz[0], xyz[1], xyz[2]);
                if (auto e = checkNormal(n)) return lineError(name, line, *e);
                normals.push_back(n);
            } else {
                if (mesh.positions.size() >= UINT32_MAX - 1) return lineError(name, line, "too many vertices");
                mesh.positions.push_back({xyz[0], xyz[1], xyz[2]});
            }
        } else if (keyword == "f" || keyword == "fo") {
            Face face{uint32_t(cornerVertex.size()), 0, line};
            std::string_view corner;
            while (nextToken(rest, corner)) {
                // corner = v | v/vt | v//vn | v/vt/vn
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
                if (auto e = resolveIndex(parts[0], "vertex", mesh.positions.size(), v)) return lineError(name, line, *e);
                if (partCount >= 2 && !parts[1].empty()) {
                    int64_t vt = 0;  // validated syntactically, then ignored
                    if (auto e = resolveIndex(parts[1], "texture", SIZE_MAX / 2, vt)) return lineError(name, line, *e);
                }
                uint32_t n = kNone;
                if (partCount == 3) {
                    if (parts[2].empty()) return lineError(name, line, "face corner " + quoted(corner) + " has an empty normal index");
                    int64_t vn = 0;
                    if (auto e = resolveIndex(parts[2], "normal", normals.size(), vn)) return lineError(name, line, *e);
                    if (vn >= int64_t(normals.size()))
                        return lineError(name, line, "normal index " + std::string(parts[2]) + " out of range (" +
                                                         std::to_string(normals.size()) + " normals defined so far)");
                    n = uint32_t(vn);
                }
                cornerVertex.push_back(uint32_t(v));
                cornerNormal.push_back(n);
                ++face.cornerCount;
            }
            if (face.cornerCount < 3)
                return lineError(name, line, "face has " + std::to_string(face.cornerCount) + " vertices (at least 3 needed)");
            if (faces.size() >= UINT32_MAX - 1) return lineError(name, line, "too many faces");
            faces.push_back(face);
        } else if (!isIgnoredStatement(keyword)) {
            return lineError(name, line, "unknown OBJ statement " + quoted(keyword));
        }
    }
    if (faces.empty()) return Error{name + ": no faces (the file has " + std::to_string(mesh.positions.size()) + " vertices and no 'f' lines)"};

    // Deferred checks: forward vertex references, and normals all-or-none.
    const uint32_t vertexCount = uint32_t(mesh.positions.size());
    uint32_t withNormal = 0;
    for (uint32_t n : cornerNormal) withNormal += n != kNone;
    const bool useNormals = withNormal == cornerNormal.size();
    if (withNormal != 0 && !useNormals) {
        for (const Face& f : faces)
            for (uint32_t k = 0; k < f.cornerCount; ++k)
                if (cornerNormal[f.firstCorner + k] == kNone)
                    return lineError(name, f.line, "face corner has no normal index, but other faces' corners have one "
                                                   "(give every corner a normal, as v//vn or v/vt/vn, or none)");
    }
    for (const Face& f : faces) {
        for (uint32_t k = 0; k < f.cornerCount; ++k)
            if (cornerVertex[f.firstCorner + k] >= vertexCount)
                return lineError(name, f.line, "vertex index " + std::to_string(uint64_t(cornerVertex[f.firstCorner + k]) + 1) +
                                                   " out of range (the file has " + std::to_string(vertexCount) + " vertices)");
    }
    size_t triangleCount = 0;
    for (const Face& f : faces) triangleCount += f.cornerCount - 2;
    reserveTriangles(mesh, triangleCount, useNormals);
    for (uint32_t fi = 0; fi < faces.size(); ++fi) {
        const Face& f = faces[fi];
        appendPolygon(mesh, &cornerVertex[f.firstCorner], f.cornerCount, fi, f.line);
        if (useNormals) {
            const uint32_t* n = &cornerNormal[f.firstCorner];
            for (uint32_t k = 1; k + 1 < f.cornerCount; ++k) {
                mesh.cornerNormals.push_back(normals[n[0]]);
                mesh.cornerNormals.push_back(normals[n[k]]);
                mesh.cornerNormals.push_back(normals[n[k + 1]]);
            }
        }
    }
    return mesh;
}

} // namespace quintess::mesh
