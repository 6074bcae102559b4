// OFF reader (Geomview "Object File Format"; see quintess/mesh.h for the subset).
//
// Reference: Geomview manual, section 4.2.1 "OFF Files". Deviation: each vertex and each face
// must be on its own line (the format is token-based, but colours after a face's indices can only
// be told apart from the next face by the line break, and every writer we know does this).
#include <cmath>
#include <string>
#include <vector>

#include "mesh_readers.h"
#include "mesh_text.h"

namespace quintess::mesh {
namespace {

// Smallest possible vertex line "0 0 0\n" and face line (a count and a line break; a face that
// short is an error later, with a better message): declared counts that cannot fit in the rest of
// the file are rejected before anything is allocated, so memory stays proportional to file size.
constexpr uint64_t kMinVertexBytes = 6;
constexpr uint64_t kMinFaceBytes = 2;

// Next line with content (comments stripped), false at the end of the file.
bool nextContentLine(LineReader& reader, std::string_view& content) {
    std::string_view raw;
    while (reader.next(raw)) {
        content = stripComment(raw);
        if (!isBlank(content)) return true;
    }
    return false;
}

// An optional colour after a vertex's or face's numbers: r g b [a], integers in 0..255 or
// numbers in [0, 1] (Geomview's two forms, told apart by whether every token is an integer).
// Returns whether there was one; an error text for a malformed one.
std::optional<std::string> parseColor(std::string_view rest, bool& found, glm::dvec4& rgba) {
    double c[4] = {1, 1, 1, 1};
    std::string_view token;
    int count = 0;
    bool integers = true;
    for (; nextToken(rest, token); ++count) {
        if (count == 4) return "too many values for a colour (r g b [a])";
        if (auto e = parseDouble(token, c[count])) return "colour: " + *e;
        if (!std::isfinite(c[count])) return "colour component is not finite";
        integers &= token.find_first_of(".eE") == std::string_view::npos;
    }
    found = count >= 3;
    if (count != 0 && !found) return "a colour needs 3 or 4 values (r g b [a]), found " + std::to_string(count);
    const double scale = integers ? 255.0 : 1.0;
    rgba = glm::dvec4(c[0], c[1], c[2], count == 4 ? c[3] : scale) / scale;
    return std::nullopt;
}

} // namespace

Result<TriangleMesh> parseOff(std::string_view bytes, const std::string& name, const MeshReadOptions& options) {
    if (bytes.empty()) return Error{name + ": empty file"};
    if (uint32_t nul = lineOfFirstNul(bytes)) return lineError(name, nul, "binary data (a NUL byte) in a text OFF file (binary OFF is not supported)");

    LineReader reader(bytes);
    std::string_view rest;
    if (!nextContentLine(reader, rest)) return Error{name + ": no OFF header (the file has only comments or blank lines)"};
    std::string_view token;
    std::string_view probe = rest;
    nextToken(probe, token);
    bool hasNormals = false, hasVertexColors = false;
    if (token.size() >= 3 && token.substr(token.size() - 3) == "OFF") {
        const std::string_view prefix = token.substr(0, token.size() - 3);
        for (char c : prefix) {
            if (c == 'N') hasNormals = true;
            else if (c == 'C') hasVertexColors = true;
            else if (c == '4' || c == 'n') return lineError(name, reader.lineNumber(), "only 3-dimensional OFF is supported, found " + quoted(token));
            else if (c != 'C' && c != 'S' && c != 'T') return lineError(name, reader.lineNumber(), "unknown OFF keyword " + quoted(token));
        }
        rest = probe;
        if (isBlank(rest) && !nextContentLine(reader, rest)) return Error{name + ": file ends after the OFF keyword (no counts)"};
    }
    const uint32_t countLine = reader.lineNumber();
    int64_t counts[3] = {0, 0, 0};
    for (int k = 0; k < 2; ++k) {
        if (!nextToken(rest, token)) return lineError(name, countLine, "expected the vertex and face counts 'V F [E]'");
        if (auto e = parseInt(token, counts[k])) return lineError(name, countLine, (k ? "face count: " : "vertex count: ") + *e);
        if (counts[k] < 0) return lineError(name, countLine, "negative count " + quoted(token));
    }
    const uint64_t vertexCount = uint64_t(counts[0]), faceCount = uint64_t(counts[1]);
    const uint64_t remaining = bytes.size() - reader.offset();
    if (vertexCount > remaining / kMinVertexBytes || faceCount > remaining / kMinFaceBytes ||
        vertexCount * kMinVertexBytes + faceCount * kMinFaceBytes > remaining)
        return lineError(name, countLine, "declared counts (" + std::to_string(vertexCount) + " vertices, " +
                                              std::to_string(faceCount) + " faces) cannot fit in the " +
                                              std::to_string(remaining) + " bytes that follow");
    if (faceCount == 0) return lineError(name, countLine, "the file declares no faces");

    TriangleMesh mesh;
    mesh.sourceName = name;
    mesh.positions.reserve(vertexCount);
    std::vector<glm::dvec3> vertexNormals;
    std::vector<glm::dvec4> vertexColors;
    for (uint64_t v = 0; v < vertexCount; ++v) {
        if (!nextContentLine(reader, rest))
            return lineError(name, reader.lineNumber(), "file ends after " + std::to_string(v) + " of " +
                                                            std::to_string(vertexCount) + " vertices (truncated?)");
        const uint32_t line = reader.lineNumber();
        double x[6];
        for (int k = 0; k < (hasNormals ? 6 : 3); ++k) {
            if (!nextToken(rest, token))
                return lineError(name, line, std::string("vertex ") + std::to_string(v) + " needs " + (hasNormals ? "6" : "3") +
                                                 " numbers (x y z" + (hasNormals ? " nx ny nz" : "") + "), found " + std::to_string(k));
            if (auto e = parseDouble(token, x[k])) return lineError(name, line, *e);
            if (k >= 3 && !options.strict) continue;  // checkNormal keeps a bad normal for repairMesh
            if (auto e = checkCoordinate(x[k], k < 3 ? "coordinate" : "normal component")) return lineError(name, line, *e);
        }
        mesh.positions.push_back({x[0], x[1], x[2]});
        if (hasNormals) {
            glm::dvec3 n(x[3], x[4], x[5]);
            if (auto e = checkNormal(n, !options.strict)) return lineError(name, line, *e);
            vertexNormals.push_back(n);
        }
        if (hasVertexColors) {
            bool found = false;
            glm::dvec4 c;
            if (auto e = parseColor(rest, found, c)) return lineError(name, line, *e);
            if (!found) return lineError(name, line, "vertex " + std::to_string(v) + " has no colour (COFF: x y z r g b [a])");
            vertexColors.push_back(c);
        }
    }
    reserveTriangles(mesh, faceCount, hasNormals);  // exact for triangle meshes; bounded by the file size
    std::vector<uint32_t> corners;
    std::vector<std::array<uint32_t, 3>> local;
    std::vector<double> rgba;
    bool faceColors = !hasVertexColors;  // every face so far has a colour
    for (uint64_t f = 0; f < faceCount; ++f) {
        if (!nextContentLine(reader, rest))
            return lineError(name, reader.lineNumber(), "file ends after " + std::to_string(f) + " of " +
                                                            std::to_string(faceCount) + " faces (truncated?)");
        const uint32_t line = reader.lineNumber();
        int64_t n = 0;
        nextToken(rest, token);
        if (auto e = parseInt(token, n)) return lineError(name, line, "face vertex count: " + *e);
        if (n < 3) {
            if (auto e = shortFace(options, name + ":" + std::to_string(line) + ": ", n)) return *e;
            continue;
        }
        if (uint64_t(n) > rest.size() / 2 + 1)
            return lineError(name, line, "face declares " + std::to_string(n) + " vertices but its line is too short for them");
        corners.clear();
        for (int64_t k = 0; k < n; ++k) {
            int64_t i = 0;
            if (!nextToken(rest, token))
                return lineError(name, line, "face declares " + std::to_string(n) + " vertices but lists " + std::to_string(k));
            if (auto e = parseInt(token, i)) return lineError(name, line, "vertex index: " + *e);
            if (i < 0 || uint64_t(i) >= vertexCount)
                return lineError(name, line, "vertex index " + std::to_string(i) + " out of range (the file has " +
                                                 std::to_string(vertexCount) + " vertices, indexed from 0)");
            corners.push_back(uint32_t(i));
        }
        // Anything after the indices is the face's colour, used when every face has one.
        bool found = false;
        glm::dvec4 faceColor;
        if (auto e = parseColor(rest, found, faceColor)) return lineError(name, line, *e);
        faceColors &= found;
        const size_t first = mesh.triangles.size();
        appendPolygon(mesh, corners.data(), corners.size(), uint32_t(f), line, options,
                      name + ":" + std::to_string(line) + ": ", local);
        if (hasNormals)
            for (size_t t = first; t < mesh.triangles.size(); ++t)
                for (uint32_t v : mesh.triangles[t]) mesh.cornerNormals.push_back(vertexNormals[v]);
        for (size_t t = first; t < mesh.triangles.size() && (hasVertexColors || faceColors); ++t)
            for (uint32_t v : mesh.triangles[t]) {
                const glm::dvec4 c = hasVertexColors ? vertexColors[v] : faceColor;
                rgba.insert(rgba.end(), {c.r, c.g, c.b, c.a});
            }
    }
    if (hasVertexColors || faceColors) mesh.attributes.push_back({"color", 4, std::move(rgba)});
    return mesh;
}

} // namespace quintess::mesh
