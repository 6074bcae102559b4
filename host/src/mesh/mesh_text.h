// Internal: line splitting, tokens, numbers and error locations shared by the mesh readers.
#pragma once

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mesh_polygon.h"
#include "quintess/mesh.h"

namespace quintess::mesh {

/// Largest accepted coordinate magnitude (see readMesh in quintess/mesh.h).
constexpr double kMaxCoordinate = 1e30;

/// Splits text into lines (LF or CRLF), counting from 1, skipping a UTF-8 byte-order mark.
class LineReader {
public:
    /// Reads from byte `start`; `linesBefore` lines precede it (for line numbers).
    explicit LineReader(std::string_view text, size_t start = 0, uint32_t linesBefore = 0)
        : text_(text), pos_(start), line_(linesBefore) {
        if (start == 0 && text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
    }
    /// The next line without its terminator; false at the end of the text.
    bool next(std::string_view& line) {
        if (pos_ >= text_.size()) return false;
        const size_t end = text_.find('\n', pos_);
        const size_t stop = end == std::string_view::npos ? text_.size() : end;
        line = text_.substr(pos_, stop - pos_);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        pos_ = end == std::string_view::npos ? text_.size() : end + 1;
        ++line_;
        return true;
    }
    uint32_t lineNumber() const { return line_; }
    size_t offset() const { return pos_; }  // byte offset of the next line

private:
    std::string_view text_;
    size_t pos_;
    uint32_t line_;
};

inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

/// Removes everything from `marker` on (comments).
inline std::string_view stripComment(std::string_view line, char marker = '#') {
    const size_t p = line.find(marker);
    return p == std::string_view::npos ? line : line.substr(0, p);
}

/// Pops the next whitespace-separated token; false when none is left.
inline bool nextToken(std::string_view& rest, std::string_view& token) {
    size_t i = 0;
    while (i < rest.size() && isSpace(rest[i])) ++i;
    if (i == rest.size()) {
        rest = {};
        return false;
    }
    size_t j = i;
    while (j < rest.size() && !isSpace(rest[j])) ++j;
    token = rest.substr(i, j - i);
    rest = rest.substr(j);
    return true;
}

inline bool isBlank(std::string_view s) {
    for (char c : s)
        if (!isSpace(c)) return false;
    return true;
}

/// A token shortened for messages (long garbage lines stay readable).
inline std::string quoted(std::string_view token) {
    std::string s;
    for (char c : token.substr(0, 40)) s += (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) ? '?' : c;
    return "'" + s + (token.size() > 40 ? "...'" : "'");
}

/// Parses a whole token as a double; on failure returns a description of the problem.
inline std::optional<std::string> parseDouble(std::string_view token, double& out) {
    std::string_view t = token;
    if (!t.empty() && t[0] == '+') t.remove_prefix(1);
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
    if (ec == std::errc::result_out_of_range) return "number " + quoted(token) + " is out of range";
    if (ec != std::errc() || end != t.data() + t.size()) return "expected a number, found " + quoted(token);
    return std::nullopt;
}

/// Parses a whole token as a signed integer.
inline std::optional<std::string> parseInt(std::string_view token, int64_t& out) {
    std::string_view t = token;
    if (!t.empty() && t[0] == '+') t.remove_prefix(1);
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
    if (ec == std::errc::result_out_of_range) return "integer " + quoted(token) + " is out of range";
    if (ec != std::errc() || end != t.data() + t.size()) return "expected an integer, found " + quoted(token);
    return std::nullopt;
}

/// Checks a coordinate or normal component: finite and within kMaxCoordinate.
inline std::optional<std::string> checkCoordinate(double x, const char* what) {
    if (std::isnan(x)) return std::string(what) + " is NaN";
    if (std::isinf(x)) return std::string(what) + " is infinite";
    if (std::abs(x) > kMaxCoordinate) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", x);
        return std::string(what) + " " + buf + " exceeds the limit of 1e30 in magnitude";
    }
    return std::nullopt;
}

/// Checks a file normal and normalizes it. A lenient read (`keepBad`) keeps a zero-length or
/// non-finite normal as read, for repairMesh to replace.
inline std::optional<std::string> checkNormal(glm::dvec3& n, bool keepBad = false) {
    if (keepBad) {
        const double len = glm::length(n);
        if (std::isfinite(len) && len > 1e-30) n /= len;
        return std::nullopt;
    }
    for (int k = 0; k < 3; ++k)
        if (auto e = checkCoordinate(n[k], "normal component")) return e;
    const double len = glm::length(n);
    if (!(len > 1e-30)) return std::string("zero-length normal");
    n /= len;
    return std::nullopt;
}

/// Adds a warning line when the caller asked for them.
inline void warn(const MeshReadOptions& options, std::string line) {
    if (options.warnings) options.warnings->push_back(std::move(line));
}

/// "name:12: what"
inline Error lineError(const std::string& name, uint32_t line, const std::string& what) {
    return Error{name + ":" + std::to_string(line) + ": " + what};
}
/// "name: byte 1234: what"
inline Error byteError(const std::string& name, size_t offset, const std::string& what) {
    return Error{name + ": byte " + std::to_string(offset) + ": " + what};
}

/// The first line containing a NUL byte (0 when none): text formats reject binary data early
/// with a clear message instead of reporting nonsense tokens.
inline uint32_t lineOfFirstNul(std::string_view text) {
    const size_t p = text.find('\0');
    if (p == std::string_view::npos) return 0;
    uint32_t line = 1;
    for (size_t i = 0; i < p; ++i) line += text[i] == '\n';
    return line;
}

/// Reserves the triangle arrays of `mesh` for `count` more triangles.
inline void reserveTriangles(TriangleMesh& mesh, size_t count, bool withNormals) {
    mesh.triangles.reserve(mesh.triangles.size() + count);
    mesh.sourceFace.reserve(mesh.sourceFace.size() + count);
    mesh.sourceLine.reserve(mesh.sourceLine.size() + count);
    if (withNormals) mesh.cornerNormals.reserve(mesh.cornerNormals.size() + 3 * count);
}

/// Appends polygon `corners` (already validated indices) as the triangles of triangulatePolygon
/// (a fan from its first vertex; ear clipping for a concave polygon in a lenient read, with a
/// warning naming `where`, e.g. "name:12: "). `local` receives the local corner triples.
inline void appendPolygon(TriangleMesh& mesh, const uint32_t* corners, size_t n, uint32_t face, uint32_t line,
                          const MeshReadOptions& options, const std::string& where,
                          std::vector<std::array<uint32_t, 3>>& local) {
    if (triangulatePolygon(mesh.positions, corners, n, !options.strict, local))
        warn(options, where + "concave face of " + std::to_string(n) +
                          " vertices triangulated by ear clipping (a fan from its first vertex would fold over)");
    for (const auto& tri : local) {
        mesh.triangles.push_back({corners[tri[0]], corners[tri[1]], corners[tri[2]]});
        mesh.sourceFace.push_back(face);
        mesh.sourceLine.push_back(line);
    }
}

/// What a face of fewer than 3 vertices is: an error, or skipped with a warning (a lenient read).
/// `where` prefixes the message ("name:12: "). Returns the error, or nullopt when the face is
/// to be skipped.
inline std::optional<Error> shortFace(const MeshReadOptions& options, const std::string& where, int64_t corners) {
    const std::string what = "face has " + std::to_string(corners) + " vertices (at least 3 needed)";
    if (options.strict) return Error{where + what};
    warn(options, where + what + ": skipped (" + (corners == 2 ? "a line" : corners == 1 ? "a point" : "no geometry") + ")");
    return std::nullopt;
}

} // namespace quintess::mesh
