// PLY reader, ASCII and binary little-endian (see quintess/mesh.h for the subset).
//
// Reference: Greg Turk, "The PLY Polygon File Format" (1994), and the type names of
// rply/Paul Bourke's description (int8..float64 as synonyms of char..double).
// Binary big-endian is rejected rather than byte-swapped: no test data, and a clear error
// is better than an untested path.
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "mesh_readers.h"
#include "mesh_text.h"

namespace quintess::mesh {
namespace {

enum class Type : uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool parseType(std::string_view s, Type& t) {
    struct Name { std::string_view a, b; Type t; };
    static constexpr Name kNames[] = {
        {"char", "int8", Type::Int8},      {"uchar", "uint8", Type::UInt8},   {"short", "int16", Type::Int16},
        {"ushort", "uint16", Type::UInt16}, {"int", "int32", Type::Int32},    {"uint", "uint32", Type::UInt32},
        {"float", "float32", Type::Float32}, {"double", "float64", Type::Float64}};
    for (const Name& n : kNames)
        if (s == n.a || s == n.b) {
            t = n.t;
            return true;
        }
    return false;
}

size_t sizeOf(Type t) {
    switch (t) {
    case Type::Int8: case Type::UInt8: return 1;
    case Type::Int16: case Type::UInt16: return 2;
    case Type::Int32: case Type::UInt32: case Type::Float32: return 4;
    case Type::Float64: return 8;
    }
    return 1;
}

bool isInteger(Type t) { return t != Type::Float32 && t != Type::Float64; }

struct Property {
    std::string name;
    Type type = Type::Float32;
    bool isList = false;
    Type countType = Type::UInt8;
};

struct Element {
    std::string name;
    uint64_t count = 0;
    uint32_t line = 0;
    std::vector<Property> properties;
};

// Reads one little-endian scalar at `p` (bounds checked by the caller) as a double.
double loadLE(const unsigned char* p, Type t) {
    uint64_t u = 0;
    const size_t n = sizeOf(t);
    for (size_t i = 0; i < n; ++i) u |= uint64_t(p[i]) << (8 * i);
    switch (t) {
    case Type::Int8: return double(int8_t(uint8_t(u)));
    case Type::UInt8: return double(uint8_t(u));
    case Type::Int16: return double(int16_t(uint16_t(u)));
    case Type::UInt16: return double(uint16_t(u));
    case Type::Int32: return double(int32_t(uint32_t(u)));
    case Type::UInt32: return double(uint32_t(u));
    case Type::Float32: { uint32_t b = uint32_t(u); float f; std::memcpy(&f, &b, 4); return double(f); }
    case Type::Float64: { double d; std::memcpy(&d, &u, 8); return d; }
    }
    return 0;
}

// The source of element values: either tokens of an ASCII line or bytes of a binary body.
class ValueReader {
public:
    ValueReader(std::string_view bytes, size_t start, uint32_t headerLines, bool binary, const std::string& name)
        : bytes_(bytes), binary_(binary), name_(name), pos_(start), lines_(bytes, start, headerLines) {}

    // Starts the next element instance (ASCII: the next non-blank line).
    std::optional<Error> beginInstance(const std::string& element, uint64_t index, uint64_t count) {
        instanceOffset_ = pos_;
        if (binary_) return std::nullopt;
        std::string_view raw;
        while (lines_.next(raw)) {
            if (!isBlank(raw)) {
                line_ = raw;
                return std::nullopt;
            }
        }
        return Error{name_ + ": file ends after " + std::to_string(index) + " of " + std::to_string(count) + " " +
                     element + " elements (truncated?)"};
    }

    std::optional<Error> read(Type t, double& out) {
        if (binary_) {
            const size_t n = sizeOf(t);
            if (bytes_.size() - pos_ < n)
                return byteError(name_, pos_, "file ends inside an element (truncated?)");
            out = loadLE(reinterpret_cast<const unsigned char*>(bytes_.data()) + pos_, t);
            pos_ += n;
            return std::nullopt;
        }
        std::string_view token;
        if (!nextToken(line_, token)) return here("line ends before all properties of the element were read");
        if (auto e = parseDouble(token, out)) return here(*e);
        if (isInteger(t) && !(out >= -2147483648.0 && out <= 4294967295.0 && out == std::floor(out)))
            return here("expected a 32-bit integer, found " + quoted(token));
        return std::nullopt;
    }

    // Remaining bytes (binary) or characters on the line (ASCII): bounds list lengths.
    size_t remaining() const { return binary_ ? bytes_.size() - pos_ : line_.size(); }
    bool binary() const { return binary_; }
    uint32_t lineNumber() const { return lines_.lineNumber(); }
    size_t instanceOffset() const { return instanceOffset_; }

    Error here(const std::string& what) const {
        return binary_ ? byteError(name_, instanceOffset_, what) : lineError(name_, lines_.lineNumber(), what);
    }

private:
    std::string_view bytes_;
    bool binary_;
    const std::string& name_;
    size_t pos_;
    size_t instanceOffset_ = 0;
    LineReader lines_;
    std::string_view line_;
};

// The header: format and the declared elements with their properties.
struct Header {
    bool binary = false;
    std::vector<Element> elements;
    size_t bodyStart = 0;     ///< byte offset of the first element
    uint32_t lineCount = 0;   ///< lines up to and including end_header
};

// "property TYPE NAME" or "property list COUNT_TYPE ITEM_TYPE NAME" after the keyword.
Result<Property> parseProperty(std::string_view rest, const std::string& name, uint32_t line) {
    Property p;
    std::string_view type, propertyName;
    if (!nextToken(rest, type)) return lineError(name, line, "expected 'property TYPE NAME'");
    if (type == "list") {
        std::string_view countType, itemType;
        if (!nextToken(rest, countType) || !nextToken(rest, itemType))
            return lineError(name, line, "expected 'property list COUNT_TYPE ITEM_TYPE NAME'");
        if (!parseType(countType, p.countType) || !isInteger(p.countType))
            return lineError(name, line, "list count type must be an integer type, found " + quoted(countType));
        if (!parseType(itemType, p.type)) return lineError(name, line, "unknown property type " + quoted(itemType));
        p.isList = true;
    } else if (!parseType(type, p.type)) {
        return lineError(name, line, "unknown property type " + quoted(type));
    }
    if (!nextToken(rest, propertyName)) return lineError(name, line, "property has no name");
    p.name = std::string(propertyName);
    return p;
}

Result<Header> parseHeader(std::string_view bytes, const std::string& name, const MeshReadOptions& options) {
    LineReader header(bytes);
    std::string_view raw, token;
    if (!header.next(raw) || raw != "ply") return lineError(name, 1, "not a PLY file (the first line is not 'ply')");

    Header h;
    bool haveFormat = false, ended = false;
    while (!ended && header.next(raw)) {
        const uint32_t line = header.lineNumber();
        if (raw.find('\0') != std::string_view::npos) return lineError(name, line, "binary data (a NUL byte) in the PLY header");
        std::string_view rest = raw;
        if (!nextToken(rest, token)) continue;
        if (token == "comment" || token == "obj_info") continue;
        if (token == "end_header") {
            ended = true;
        } else if (token == "format") {
            std::string_view fmt, version;
            nextToken(rest, fmt);
            nextToken(rest, version);
            if (fmt == "binary_big_endian")
                return lineError(name, line, "binary big-endian PLY is not supported (convert it to binary_little_endian or ascii)");
            if (fmt != "ascii" && fmt != "binary_little_endian") return lineError(name, line, "unknown PLY format " + quoted(fmt));
            if (version != "1.0") return lineError(name, line, "unsupported PLY version " + quoted(version) + " (expected 1.0)");
            h.binary = fmt == "binary_little_endian";
            haveFormat = true;
        } else if (token == "element") {
            Element e;
            std::string_view elementName, count;
            if (!nextToken(rest, elementName) || !nextToken(rest, count)) return lineError(name, line, "expected 'element NAME COUNT'");
            int64_t c = 0;
            if (auto err = parseInt(count, c)) return lineError(name, line, "element count: " + *err);
            if (c < 0) return lineError(name, line, "negative element count " + quoted(count));
            e.name = std::string(elementName);
            e.count = uint64_t(c);
            e.line = line;
            h.elements.push_back(std::move(e));
        } else if (token == "property") {
            if (h.elements.empty()) return lineError(name, line, "property before any element");
            Result<Property> p = parseProperty(rest, name, line);
            if (!p) return p.error();
            h.elements.back().properties.push_back(std::move(*p));
        } else if (options.strict) {
            return lineError(name, line, "unknown PLY header keyword " + quoted(token));
        } else {
            // Blender 2.4x wrote a "Created by ..." line without `comment`
            warn(options, name + ":" + std::to_string(line) + ": header line " + quoted(raw) +
                              " skipped (" + quoted(token) + " is no PLY keyword)");
        }
    }
    if (!ended) return Error{name + ": PLY header has no 'end_header' line (truncated?)"};
    if (!haveFormat) return Error{name + ": PLY header has no 'format' line"};
    h.bodyStart = header.offset();
    h.lineCount = header.lineNumber();
    return h;
}

// Where the mesh is in the elements: element and property indices (-1: absent).
struct Layout {
    int vertexElement = -1, faceElement = -1;
    int position[3] = {-1, -1, -1}, normal[3] = {-1, -1, -1}, indices = -1;
    int uv[2] = {-1, -1}, color[4] = {-1, -1, -1, -1}, faceTexcoords = -1;
    bool hasNormals() const { return normal[0] >= 0 && normal[1] >= 0 && normal[2] >= 0; }
    bool hasVertexUv() const { return uv[0] >= 0 && uv[1] >= 0; }
    bool hasColor() const { return color[0] >= 0 && color[1] >= 0 && color[2] >= 0; }
};

bool isIndexList(const Element& e, const Property& p) {
    return p.isList && e.name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index");
}

// Texture coordinates (s t, u v, texture_u texture_v, texture_s texture_t) and colours
// (red green blue [alpha]) among the vertex properties.
void locateVertexAttributes(const Property& p, int index, Layout& l) {
    if (p.isList) return;
    static constexpr const char* kUv[][2] = {{"s", "t"}, {"u", "v"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}};
    static constexpr const char* kRgba[] = {"red", "green", "blue", "alpha"};
    for (const auto& names : kUv)
        for (int k = 0; k < 2; ++k)
            if (p.name == names[k] && l.uv[k] < 0) l.uv[k] = index;
    for (int k = 0; k < 4; ++k)
        if (p.name == kRgba[k]) l.color[k] = index;
}

// Integer colour components are scaled by their type's largest value (uchar: 255), float
// ones are taken as they are (in [0, 1]).
double colorScale(Type t) {
    switch (t) {
    case Type::Int8: return 127.0;
    case Type::UInt8: return 255.0;
    case Type::Int16: return 32767.0;
    case Type::UInt16: return 65535.0;
    case Type::Int32: return 2147483647.0;
    case Type::UInt32: return 4294967295.0;
    default: return 1.0;
    }
}

// Locates the vertex and face properties, and rejects counts the rest of the file cannot hold.
Result<Layout> locateMesh(const Header& h, uint64_t bodyBytes, const std::string& name) {
    Layout l;
    uint64_t minBytes = 0;
    for (size_t ei = 0; ei < h.elements.size(); ++ei) {
        const Element& e = h.elements[ei];
        uint64_t perInstance = 0;
        for (const Property& p : e.properties) {
            // A face's index list needs at least 3 items; other lists may be empty.
            const bool indexList = isIndexList(e, p);
            perInstance += h.binary ? sizeOf(p.isList ? p.countType : p.type) + (indexList ? 3 * sizeOf(p.type) : 0)
                                    : (indexList ? 8 : 2);
        }
        if (perInstance == 0 && e.count > 0)
            return lineError(name, e.line, "element '" + e.name + "' has no properties");
        if (perInstance > 0 && e.count > (bodyBytes - std::min(bodyBytes, minBytes)) / perInstance)
            return lineError(name, e.line, "declared count " + std::to_string(e.count) + " of element '" + e.name +
                                               "' cannot fit in the " + std::to_string(bodyBytes) +
                                               " bytes after the header (wrong count or truncated file)");
        minBytes += e.count * perInstance;
        if (e.name == "vertex") {
            l.vertexElement = int(ei);
            for (size_t pi = 0; pi < e.properties.size(); ++pi) {
                const Property& p = e.properties[pi];
                static constexpr const char* kXyz[] = {"x", "y", "z"};
                static constexpr const char* kNxyz[] = {"nx", "ny", "nz"};
                for (int k = 0; k < 3; ++k) {
                    if (p.name == kXyz[k] && !p.isList) l.position[k] = int(pi);
                    if (p.name == kNxyz[k] && !p.isList) l.normal[k] = int(pi);
                }
                locateVertexAttributes(p, int(pi), l);
            }
        } else if (e.name == "face") {
            l.faceElement = int(ei);
            for (size_t pi = 0; pi < e.properties.size(); ++pi) {
                const Property& p = e.properties[pi];
                if ((p.name == "vertex_indices" || p.name == "vertex_index") && l.indices < 0) {
                    if (!p.isList) return lineError(name, e.line, "face property '" + p.name + "' must be a list");
                    if (!isInteger(p.type)) return lineError(name, e.line, "face vertex indices must have an integer type");
                    l.indices = int(pi);
                }
                if ((p.name == "texcoord" || p.name == "texcoords") && p.isList && l.faceTexcoords < 0) {
                    if (isInteger(p.type)) return lineError(name, e.line, "face texture coordinates must have a float type");
                    l.faceTexcoords = int(pi);
                }
            }
        }
    }
    if (l.vertexElement < 0) return Error{name + ": PLY header declares no 'vertex' element"};
    const Element& vertices = h.elements[l.vertexElement];
    if (l.position[0] < 0 || l.position[1] < 0 || l.position[2] < 0)
        return lineError(name, vertices.line, "vertex element lacks an x, y or z property");
    if (l.faceElement < 0 || h.elements[l.faceElement].count == 0) return Error{name + ": PLY file has no faces"};
    if (l.indices < 0) return lineError(name, h.elements[l.faceElement].line, "face element has no 'vertex_indices' list");
    if (vertices.count >= UINT32_MAX) return lineError(name, vertices.line, "too many vertices");
    return l;
}

// The body as read: vertices, and the faces as polygons (triangulated afterwards, once every
// index is known to be in range).
struct Body {
    std::vector<glm::dvec3> positions, vertexNormals;
    std::vector<glm::dvec2> vertexUv;
    std::vector<glm::dvec4> vertexColor;
    std::vector<double> cornerTexcoords;  // 2 per corner, from the faces' texcoord lists
    bool ignoreFaceTexcoords = false;     // a face's list is not 2 per corner
    struct Face { uint32_t first, count, line; size_t offset; uint32_t index; };
    std::vector<Face> faces;
    std::vector<uint32_t> corners;
};

// What one element instance holds of the mesh.
struct Instance {
    double xyz[3] = {0, 0, 0}, nxyz[3] = {0, 0, 0}, uv[2] = {0, 0}, rgba[4] = {1, 1, 1, 1};
    std::vector<int64_t> faceIndices;
    std::vector<double> faceTexcoords;
    // Back to the defaults, keeping the lists' capacity.
    void clear() {
        for (int k = 0; k < 3; ++k) xyz[k] = nxyz[k] = 0.0;
        uv[0] = uv[1] = 0.0;
        for (double& c : rgba) c = 1.0;
        faceIndices.clear();
        faceTexcoords.clear();
    }
};

// One element instance's properties; fills the vertex or face parts of `out`.
std::optional<Error> readInstance(ValueReader& in, const Element& e, bool isVertex, bool isFace, const Layout& l,
                                  Instance& out) {
    for (size_t pi = 0; pi < e.properties.size(); ++pi) {
        const Property& p = e.properties[pi];
        if (p.isList) {
            double count = 0;
            if (auto err = in.read(p.countType, count)) return *err;
            if (count < 0) return in.here("negative list length in element '" + e.name + "'");
            const size_t itemBytes = in.binary() ? sizeOf(p.type) : 2;
            if (count > double(in.remaining() / itemBytes + 1))
                return in.here("list of " + std::to_string(int64_t(count)) + " items in element '" + e.name +
                               "' runs past the end of the " + (in.binary() ? "file" : "line"));
            for (int64_t k = 0; k < int64_t(count); ++k) {
                double item = 0;
                if (auto err = in.read(p.type, item)) return *err;
                if (isFace && int(pi) == l.indices) out.faceIndices.push_back(int64_t(item));
                if (isFace && int(pi) == l.faceTexcoords) out.faceTexcoords.push_back(item);
            }
            continue;
        }
        double value = 0;
        if (auto err = in.read(p.type, value)) return *err;
        if (isVertex) {
            for (int k = 0; k < 3; ++k) {
                if (int(pi) == l.position[k]) out.xyz[k] = value;
                if (int(pi) == l.normal[k]) out.nxyz[k] = value;
            }
            for (int k = 0; k < 2; ++k)
                if (int(pi) == l.uv[k]) out.uv[k] = value;
            for (int k = 0; k < 4; ++k)
                if (int(pi) == l.color[k]) out.rgba[k] = value / colorScale(p.type);
        }
    }
    return std::nullopt;
}

// Keeps a vertex's texture coordinates (which must be finite) and colour, when the file has them.
std::optional<Error> keepVertexAttributes(const ValueReader& in, const Layout& l, uint64_t i, const Instance& inst, Body& body) {
    if (l.hasVertexUv()) {
        if (!std::isfinite(inst.uv[0]) || !std::isfinite(inst.uv[1]))
            return in.here("vertex " + std::to_string(i) + ": texture coordinate is not finite");
        body.vertexUv.push_back({inst.uv[0], inst.uv[1]});
    }
    if (l.hasColor()) {
        for (double c : inst.rgba)
            if (!std::isfinite(c)) return in.here("vertex " + std::to_string(i) + ": colour is not finite");
        body.vertexColor.push_back({inst.rgba[0], inst.rgba[1], inst.rgba[2], inst.rgba[3]});
    }
    return std::nullopt;
}

// Keeps a face's texcoord list: 2 finite values per corner. A list of another length is no
// per-corner texture coordinate: the file's face texcoords are ignored, with a warning.
std::optional<Error> keepFaceTexcoords(const ValueReader& in, const Layout& l, uint64_t i, const Instance& inst, Body& body,
                                       const MeshReadOptions& options) {
    if (l.faceTexcoords < 0 || body.ignoreFaceTexcoords) return std::nullopt;
    if (inst.faceTexcoords.size() != 2 * inst.faceIndices.size()) {
        warn(options, in.here("face " + std::to_string(i) + ": texcoord list has " + std::to_string(inst.faceTexcoords.size()) +
                              " values for " + std::to_string(inst.faceIndices.size()) +
                              " corners (2 per corner needed): face texture coordinates ignored").message);
        body.ignoreFaceTexcoords = true;
        return std::nullopt;
    }
    for (double t : inst.faceTexcoords)
        if (!std::isfinite(t)) return in.here("face " + std::to_string(i) + ": texture coordinate is not finite");
    body.cornerTexcoords.insert(body.cornerTexcoords.end(), inst.faceTexcoords.begin(), inst.faceTexcoords.end());
    return std::nullopt;
}

// Reads every element; keeps the vertices and faces. A face index is checked here when the
// vertex element came first, else after the body (the range is known only then).
Result<Body> readBody(std::string_view bytes, const Header& h, const Layout& l, const std::string& name,
                      const MeshReadOptions& options) {
    const uint64_t vertexCount = h.elements[l.vertexElement].count;
    const bool hasNormals = l.hasNormals();
    Body body;
    body.positions.reserve(vertexCount);
    // Counts were checked against the file size, so these reservations are bounded by it.
    body.faces.reserve(h.elements[l.faceElement].count);
    body.corners.reserve(3 * h.elements[l.faceElement].count);
    if (hasNormals) body.vertexNormals.reserve(vertexCount);
    Instance inst;

    ValueReader in(bytes, h.bodyStart, h.lineCount, h.binary, name);
    for (size_t ei = 0; ei < h.elements.size(); ++ei) {
        const Element& e = h.elements[ei];
        const bool isVertex = int(ei) == l.vertexElement, isFace = int(ei) == l.faceElement;
        for (uint64_t i = 0; i < e.count; ++i) {
            if (auto err = in.beginInstance(e.name, i, e.count)) return *err;
            inst.clear();
            if (auto err = readInstance(in, e, isVertex, isFace, l, inst)) return *err;
            const double* xyz = inst.xyz;
            const double* nxyz = inst.nxyz;
            const std::vector<int64_t>& faceIndices = inst.faceIndices;
            if (isVertex) {
                if (auto err = keepVertexAttributes(in, l, i, inst, body)) return *err;
                for (int k = 0; k < 3; ++k)
                    if (auto err = checkCoordinate(xyz[k], "coordinate")) return in.here("vertex " + std::to_string(i) + ": " + *err);
                body.positions.push_back({xyz[0], xyz[1], xyz[2]});
                if (hasNormals) {
                    glm::dvec3 n(nxyz[0], nxyz[1], nxyz[2]);
                    if (auto err = checkNormal(n, !options.strict)) return in.here("vertex " + std::to_string(i) + ": " + *err);
                    body.vertexNormals.push_back(n);
                }
            } else if (isFace) {
                if (faceIndices.size() < 3) {
                    if (options.strict)
                        return in.here("face " + std::to_string(i) + " has " + std::to_string(faceIndices.size()) +
                                       " vertices (at least 3 needed)");
                    const Error where = in.here("face " + std::to_string(i) + ": ");
                    (void)shortFace(options, where.message, int64_t(faceIndices.size()));
                    continue;
                }
                if (body.faces.size() >= UINT32_MAX - 1) return in.here("too many faces");
                body.faces.push_back({uint32_t(body.corners.size()), uint32_t(faceIndices.size()),
                                      h.binary ? 0u : in.lineNumber(), in.instanceOffset(), uint32_t(i)});
                if (auto err = keepFaceTexcoords(in, l, i, inst, body, options)) return *err;
                for (int64_t v : faceIndices) {
                    if (v < 0 || uint64_t(v) >= vertexCount) {
                        // Range is known only once the vertex element is read; it may come later.
                        if (int(ei) > l.vertexElement)
                            return in.here("face " + std::to_string(i) + ": vertex index " + std::to_string(v) +
                                           " out of range (the file has " + std::to_string(vertexCount) + " vertices)");
                        if (v < 0) return in.here("face " + std::to_string(i) + ": negative vertex index " + std::to_string(v));
                    }
                    body.corners.push_back(uint32_t(v));
                }
            }
        }
    }
    return body;
}

} // namespace

Result<TriangleMesh> parsePly(std::string_view bytes, const std::string& name, const MeshReadOptions& options) {
    if (bytes.empty()) return Error{name + ": empty file"};
    Result<Header> header = parseHeader(bytes, name, options);
    if (!header) return header.error();
    Result<Layout> layout = locateMesh(*header, bytes.size() - header->bodyStart, name);
    if (!layout) return layout.error();
    Result<Body> body = readBody(bytes, *header, *layout, name, options);
    if (!body) return body.error();
    if (body->faces.empty()) return Error{name + ": PLY file has no faces of 3 or more vertices"};

    const uint64_t vertexCount = header->elements[layout->vertexElement].count;
    const bool hasNormals = layout->hasNormals();
    TriangleMesh mesh;
    mesh.sourceName = name;
    mesh.positions = std::move(body->positions);
    reserveTriangles(mesh, body->corners.size() - 2 * body->faces.size(), hasNormals);
    std::vector<std::array<uint32_t, 3>> local;
    const bool faceUv = layout->faceTexcoords >= 0 && !body->ignoreFaceTexcoords, vertexUv = !faceUv && layout->hasVertexUv();
    const bool color = layout->hasColor();
    std::vector<double> uv, rgba;
    for (uint32_t f = 0; f < body->faces.size(); ++f) {
        const Body::Face& face = body->faces[f];
        const uint32_t* corners = &body->corners[face.first];
        for (uint32_t k = 0; k < face.count; ++k)
            if (corners[k] >= vertexCount) {
                const std::string what = "face " + std::to_string(face.index) + ": vertex index " + std::to_string(corners[k]) +
                                         " out of range (the file has " + std::to_string(vertexCount) + " vertices)";
                return header->binary ? byteError(name, face.offset, what) : lineError(name, face.line, what);
            }
        const size_t first = mesh.triangles.size();
        const std::string where = header->binary ? name + ": face " + std::to_string(face.index) + ": "
                                                 : name + ":" + std::to_string(face.line) + ": ";
        appendPolygon(mesh, corners, face.count, face.index, face.line, options, where, local);
        if (hasNormals)
            for (size_t t = first; t < mesh.triangles.size(); ++t)
                for (uint32_t v : mesh.triangles[t]) mesh.cornerNormals.push_back(body->vertexNormals[v]);
        for (const auto& tri : local)
            for (uint32_t k : tri) {
                const uint32_t v = corners[k];
                if (faceUv) uv.insert(uv.end(), {body->cornerTexcoords[2 * (face.first + k)], body->cornerTexcoords[2 * (face.first + k) + 1]});
                if (vertexUv) uv.insert(uv.end(), {body->vertexUv[v].x, body->vertexUv[v].y});
                if (color) rgba.insert(rgba.end(), {body->vertexColor[v].r, body->vertexColor[v].g, body->vertexColor[v].b, body->vertexColor[v].a});
            }
    }
    if (faceUv || vertexUv) mesh.attributes.push_back({"uv", 2, std::move(uv)});
    if (color) mesh.attributes.push_back({"color", 4, std::move(rgba)});
    return mesh;
}

} // namespace quintess::mesh
