// STL reader, ASCII and binary (see quintess/mesh.h for the rules).
//
// Reference: 3D Systems, "StereoLithography Interface Specification" (1988), and the binary
// layout every writer uses (80-byte header, u32 facet count, then per facet 12 little-endian
// float32 values and a u16 attribute byte count). Binary files may begin with "solid" too (many
// writers put the solid's name in the header), so the format is told by the size first.
// Facets are triangle soup: corners are welded by exact position. Facet normals are ignored
// (they are often zero or stale, and a flat normal per facet would make every edge a crease).
#include <cctype>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "mesh_readers.h"
#include "mesh_text.h"

namespace quintess::mesh {
namespace {

constexpr size_t kBinaryHeaderBytes = 84;
constexpr size_t kBinaryFacetBytes = 50;

bool equalsLower(std::string_view token, std::string_view keyword) {
    if (token.size() != keyword.size()) return false;
    for (size_t i = 0; i < token.size(); ++i)
        if (char(std::tolower(static_cast<unsigned char>(token[i]))) != keyword[i]) return false;
    return true;
}

bool startsWithSolid(std::string_view bytes) {
    std::string_view rest = bytes.substr(0, 256), token;
    if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);
    while (!rest.empty() && (isSpace(rest.front()) || rest.front() == '\n')) rest.remove_prefix(1);
    return nextToken(rest, token) && equalsLower(token.substr(0, 5), "solid");
}

// The facet count of a binary file, when the size is exactly what it declares.
bool isBinary(std::string_view bytes, uint32_t& count) {
    if (bytes.size() < kBinaryHeaderBytes) return false;
    std::memcpy(&count, bytes.data() + 80, 4);  // little-endian hosts only (as the PLY reader)
    return bytes.size() == kBinaryHeaderBytes + uint64_t(count) * kBinaryFacetBytes;
}

Status checkCorner(const glm::dvec3& p, const std::string& where) {
    for (int k = 0; k < 3; ++k)
        if (auto e = checkCoordinate(p[k], "coordinate")) return Error{where + *e};
    return {};
}

Result<TriangleMesh> parseBinary(std::string_view bytes, uint32_t count, const std::string& name) {
    if (count == 0) return Error{name + ": binary STL with no facets (no triangles)"};
    std::vector<glm::dvec3> corners;
    corners.reserve(3 * size_t(count));
    for (uint32_t f = 0; f < count; ++f) {
        const size_t offset = kBinaryHeaderBytes + size_t(f) * kBinaryFacetBytes;
        float v[9];
        std::memcpy(v, bytes.data() + offset + 12, sizeof v);  // after the facet normal
        for (int c = 0; c < 3; ++c) {
            const glm::dvec3 p(v[3 * c], v[3 * c + 1], v[3 * c + 2]);
            if (Status s = checkCorner(p, name + ": byte " + std::to_string(offset + 12 + 12 * c) + ": facet " +
                                                 std::to_string(f) + ": ");
                !s)
                return s.error();
            corners.push_back(p);
        }
    }
    TriangleMesh mesh;
    mesh.sourceName = name;
    weldCorners(corners, mesh);
    mesh.sourceFace.resize(count);
    for (uint32_t f = 0; f < count; ++f) mesh.sourceFace[f] = f;
    mesh.sourceLine.assign(count, 0);
    return mesh;
}

// ASCII: a small state machine over the keywords; each keyword line is checked in turn.
class AsciiParser {
public:
    AsciiParser(std::string_view bytes, const std::string& name) : reader_(bytes), name_(name) {}

    Result<TriangleMesh> run() {
        std::string_view raw;
        while (reader_.next(raw)) {
            std::string_view rest = raw, keyword;
            if (!nextToken(rest, keyword)) continue;
            if (Status s = statement(keyword, rest); !s) return s.error();
        }
        if (inSolid_) return error("file ends inside solid (no 'endsolid'; truncated?)");
        if (facetLines_.empty()) return Error{name_ + ": no facets (no triangles)"};
        TriangleMesh mesh;
        mesh.sourceName = name_;
        weldCorners(corners_, mesh);
        mesh.sourceFace = std::move(facetIndex_);
        mesh.sourceLine = std::move(facetLines_);
        return mesh;
    }

private:
    Error error(const std::string& what) const { return lineError(name_, reader_.lineNumber(), what); }

    Status statement(std::string_view keyword, std::string_view rest) {
        if (equalsLower(keyword, "solid")) {
            if (inSolid_) return error("'solid' inside a solid (missing 'endsolid')");
            inSolid_ = true;
        } else if (equalsLower(keyword, "endsolid")) {
            if (!inSolid_ || inFacet_) return error("unexpected 'endsolid'");
            inSolid_ = false;
        } else if (equalsLower(keyword, "facet")) {
            if (!inSolid_ || inFacet_) return error("unexpected 'facet'");
            inFacet_ = true;
            loopCorners_.clear();
            facetLine_ = reader_.lineNumber();
        } else if (equalsLower(keyword, "outer")) {
            if (!inFacet_ || inLoop_) return error("unexpected 'outer loop'");
            inLoop_ = true;
        } else if (equalsLower(keyword, "vertex")) {
            if (!inLoop_) return error("'vertex' outside 'outer loop'");
            return vertex(rest);
        } else if (equalsLower(keyword, "endloop")) {
            if (!inLoop_) return error("unexpected 'endloop'");
            inLoop_ = false;
        } else if (equalsLower(keyword, "endfacet")) {
            if (!inFacet_ || inLoop_) return error("unexpected 'endfacet'");
            inFacet_ = false;
            return endFacet();
        } else {
            return error("unknown STL keyword " + quoted(keyword));
        }
        return {};
    }

    Status vertex(std::string_view rest) {
        glm::dvec3 p;
        std::string_view token;
        for (int k = 0; k < 3; ++k) {
            if (!nextToken(rest, token)) return error("vertex needs 3 coordinates, found " + std::to_string(k));
            if (auto e = parseDouble(token, p[k])) return error(*e);
        }
        if (Status s = checkCorner(p, name_ + ":" + std::to_string(reader_.lineNumber()) + ": "); !s) return s;
        loopCorners_.push_back(p);
        return {};
    }

    // A loop of n >= 3 corners is fanned from its first, as the other readers' polygons.
    Status endFacet() {
        if (loopCorners_.size() < 3)
            return error("facet has " + std::to_string(loopCorners_.size()) + " vertices (at least 3 needed)");
        if (facetCount_ >= UINT32_MAX - 1) return error("too many facets");
        for (size_t k = 1; k + 1 < loopCorners_.size(); ++k) {
            corners_.insert(corners_.end(), {loopCorners_[0], loopCorners_[k], loopCorners_[k + 1]});
            facetIndex_.push_back(facetCount_);
            facetLines_.push_back(facetLine_);
        }
        ++facetCount_;
        return {};
    }

    LineReader reader_;
    const std::string& name_;
    bool inSolid_ = false, inFacet_ = false, inLoop_ = false;
    uint32_t facetLine_ = 0, facetCount_ = 0;
    std::vector<glm::dvec3> loopCorners_, corners_;
    std::vector<uint32_t> facetIndex_, facetLines_;
};

} // namespace

Result<TriangleMesh> parseStl(std::string_view bytes, const std::string& name, const MeshReadOptions& options) {
    if (bytes.empty()) return Error{name + ": empty file"};
    uint32_t count = 0;
    if (isBinary(bytes, count)) return parseBinary(bytes, count, name);
    if (startsWithSolid(bytes)) {
        if (uint32_t nul = lineOfFirstNul(bytes))
            return lineError(name, nul, "binary data (a NUL byte) in an ASCII STL file (a binary STL's size is 84 + 50 "
                                        "bytes per facet: is it truncated?)");
        return AsciiParser(bytes, name).run();
    }
    if (bytes.size() < kBinaryHeaderBytes)
        return Error{name + ": neither ASCII STL (it does not begin with 'solid') nor binary STL (" +
                     std::to_string(bytes.size()) + " bytes, shorter than the 84-byte header)"};
    const uint64_t expected = kBinaryHeaderBytes + uint64_t(count) * kBinaryFacetBytes;
    if (bytes.size() > expected) {
        warn(options, name + ": " + std::to_string(bytes.size() - expected) + " bytes after the " +
                          std::to_string(count) + " facets of the binary STL ignored");
        return parseBinary(bytes, count, name);
    }
    return Error{name + ": binary STL of " + std::to_string(count) + " facets should have " +
                 std::to_string(kBinaryHeaderBytes + uint64_t(count) * kBinaryFacetBytes) + " bytes, the file has " +
                 std::to_string(bytes.size()) + " (truncated?)"};
}

} // namespace quintess::mesh
