// glTF 2.0 reader (.gltf and .glb; see quintess/mesh.h for what it takes and ignores).
//
// Reference: The Khronos Group, "glTF 2.0 Specification": section 3.5 (node hierarchy and
// transforms), 3.7.2 (primitive modes: strip triangle i is {v_i, v_i+(1+i%2), v_i+(2-i%2)}, fan
// triangle i is {v_i+1, v_i+2, v_0}; a node whose matrix has a negative determinant reverses
// the winding), 3.6 (accessors, gltf_accessor.cpp) and 4.4 (the GLB container). tinygltf
// (Debian's libtinygltf) parses the JSON and decodes the buffers; the buffers' URIs and sizes are
// checked here first, so that errors name the buffer, and no other file is read (images are not).
#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "gltf_accessor.h"
#include "io/file_io.h"
#include "mesh_readers.h"
#include "mesh_text.h"

namespace quintess::mesh {
namespace {

namespace fs = std::filesystem;

// Required extensions that change no geometry (materials, textures, lights) are accepted.
bool isHarmlessExtension(const std::string& name) {
    for (const char* prefix : {"KHR_materials_", "KHR_texture_", "KHR_lights_", "EXT_texture_", "KHR_xmp"})
        if (name.rfind(prefix, 0) == 0) return true;
    return false;
}

// tinygltf's percent-decoding of URIs ('+' is a space), so that the paths checked here are the
// ones it opens.
std::string decodeUri(const std::string& uri) {
    std::string out;
    const auto hex = [](char c) {
        return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : 0;
    };
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '+') out += ' ';
        else if (uri[i] == '%' && i + 2 < uri.size()) out += char(hex(uri[i + 1]) << 4 | hex(uri[i + 2])), i += 2;
        else out += uri[i];
    }
    return out;
}

std::string joinPath(const std::string& dir, const std::string& file) {
    if (dir.empty()) return file;
    return dir.back() == '/' ? dir + file : dir + "/" + file;
}

// The JSON chunk of a .glb (section 4.4), for the buffer checks; tinygltf parses the container
// itself.
Result<std::string_view> glbJson(std::string_view bytes, const std::string& name, bool& hasBin) {
    const auto u32 = [&](size_t at) {
        uint32_t v;
        std::memcpy(&v, bytes.data() + at, 4);
        return v;
    };
    if (bytes.size() < 20 || bytes.substr(0, 4) != "glTF") return Error{name + ": not a binary glTF file (no 'glTF' magic)"};
    if (u32(4) != 2) return Error{name + ": binary glTF version " + std::to_string(u32(4)) + " (expected 2)"};
    if (u32(8) > bytes.size()) return Error{name + ": binary glTF declares " + std::to_string(u32(8)) + " bytes, the file has " + std::to_string(bytes.size()) + " (truncated?)"};
    const uint32_t jsonLength = u32(12);
    if (u32(16) != 0x4E4F534Au) return Error{name + ": binary glTF: the first chunk is not JSON"};
    if (jsonLength > bytes.size() - 20) return Error{name + ": binary glTF: the JSON chunk runs past the end of the file"};
    const size_t binAt = 20 + size_t(jsonLength);
    hasBin = bytes.size() >= binAt + 8 && u32(binAt + 4) == 0x004E4942u;
    return bytes.substr(20, jsonLength);
}

// Checks every buffer's URI (section 3.6.1) and, for files, its size; returns the paths of the
// buffer files (the only files tinygltf may then open).
Result<std::set<std::string>> checkBuffers(const nlohmann::json& doc, bool glb, bool hasBin, const std::string& baseDir,
                                           const std::string& name) {
    std::set<std::string> files;
    const auto buffers = doc.find("buffers");
    if (buffers == doc.end() || !buffers->is_array()) return files;
    for (size_t i = 0; i < buffers->size(); ++i) {
        const nlohmann::json& b = (*buffers)[i];
        const std::string where = name + ": glTF: buffer " + std::to_string(i);
        if (!b.is_object()) return Error{where + " is not an object"};
        const auto length = b.find("byteLength");
        if (length == b.end() || !length->is_number_unsigned() || length->get<uint64_t>() == 0)
            return Error{where + ": byteLength must be a positive integer"};
        const auto uri = b.find("uri");
        if (uri == b.end()) {
            if (glb && i == 0 && hasBin) continue;
            return Error{where + " has no uri" + (glb ? " (only the first buffer of a .glb may be its BIN chunk" +
                                                            std::string(hasBin ? ")" : ", and this one has none)")
                                                      : "")};
        }
        if (!uri->is_string()) return Error{where + ": uri is not a string"};
        const std::string text = uri->get<std::string>();
        if (text.rfind("data:", 0) == 0) {
            if (text.find(";base64,") == std::string::npos) return Error{where + ": data URI is not base64 ('data:...;base64,...')"};
            continue;
        }
        const size_t colon = text.find(':'), slash = text.find('/');
        if (colon != std::string::npos && (slash == std::string::npos || colon < slash))
            return Error{where + ": URI " + mesh::quoted(text) + " is not supported (only data: URIs and paths relative to the file)"};
        if (text.empty() || text[0] == '/') return Error{where + ": URI " + mesh::quoted(text) + " is not a path relative to the file"};
        const std::string path = joinPath(baseDir, decodeUri(text));
        std::error_code ec;
        if (!fs::is_regular_file(path, ec)) return Error{where + ": file '" + path + "' not found"};
        const uint64_t size = fs::file_size(path, ec);
        if (ec || size < length->get<uint64_t>())
            return Error{where + ": file '" + path + "' has " + std::to_string(size) + " bytes, its byteLength says " +
                         std::to_string(length->get<uint64_t>())};
        files.insert(path);
    }
    return files;
}

Status checkRequiredExtensions(const nlohmann::json& doc, const std::string& name) {
    const auto required = doc.find("extensionsRequired");
    if (required == doc.end() || !required->is_array()) return {};
    for (const nlohmann::json& e : *required)
        if (e.is_string() && !isHarmlessExtension(e.get<std::string>()))
            return Error{name + ": glTF: required extension '" + e.get<std::string>() + "' is not supported"};
    return {};
}

// tinygltf's file access: only the checked buffer files; no images, no path expansion.
bool fileExists(const std::string& path, void* allowed) {
    return static_cast<const std::set<std::string>*>(allowed)->count(path) != 0;
}
std::string expandPath(const std::string& path, void*) { return path; }
bool readFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* allowed) {
    if (!fileExists(path, allowed)) return false;
    Result<std::string> bytes = io::readWholeFile(path);
    if (!bytes) {
        if (err) *err = bytes.error().message;
        return false;
    }
    out->assign(bytes->begin(), bytes->end());
    return true;
}
bool writeFile(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;
}

// The first line of tinygltf's error text.
std::string firstLine(const std::string& text) {
    std::string line = text.substr(0, text.find('\n'));
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    return line.empty() ? "malformed glTF" : line;
}

Result<tinygltf::Model> loadModel(std::string_view bytes, bool glb, const std::string& name) {
    bool hasBin = false;
    std::string_view json = bytes;
    if (glb) {
        Result<std::string_view> chunk = glbJson(bytes, name, hasBin);
        if (!chunk) return chunk.error();
        json = *chunk;
    }
    const nlohmann::json doc = nlohmann::json::parse(json.begin(), json.end(), nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) return Error{name + ": glTF: malformed JSON (not a JSON object)"};
    if (Status s = checkRequiredExtensions(doc, name); !s) return s.error();
    const std::string baseDir = fs::path(name).parent_path().string();
    Result<std::set<std::string>> files = checkBuffers(doc, glb, hasBin, baseDir, name);
    if (!files) return files.error();

    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(skipImage, nullptr);
    loader.SetFsCallbacks({fileExists, expandPath, readFile, writeFile, &*files});
    tinygltf::Model model;
    std::string err, warnings;
    bool ok = false;
    try {
        const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
        ok = glb ? loader.LoadBinaryFromMemory(&model, &err, &warnings, data, unsigned(bytes.size()), baseDir)
                 : loader.LoadASCIIFromString(&model, &err, &warnings, bytes.data(), unsigned(bytes.size()), baseDir);
    } catch (const std::exception& e) {
        err = e.what();  // tinygltf's JSON library may throw on malformed input
    }
    if (!ok) return Error{name + ": glTF: " + firstLine(err)};
    return model;
}

// ---- geometry ----

std::string primitiveName(const tinygltf::Model& model, size_t mesh, size_t primitive) {
    const std::string& meshName = model.meshes[mesh].name;
    return "mesh " + std::to_string(mesh) + (meshName.empty() ? "" : " (" + mesh::quoted(meshName) + ")") + " primitive " +
           std::to_string(primitive);
}

Result<glm::dmat4> localMatrix(const tinygltf::Node& node, size_t index, const std::string& name) {
    const std::string where = name + ": glTF: node " + std::to_string(index);
    glm::dmat4 m(1.0);
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16) return Error{where + ": matrix has " + std::to_string(node.matrix.size()) + " numbers (16 needed)"};
        m = glm::make_mat4(node.matrix.data());  // column-major, as glm
    } else {
        if ((!node.translation.empty() && node.translation.size() != 3) || (!node.scale.empty() && node.scale.size() != 3) ||
            (!node.rotation.empty() && node.rotation.size() != 4))
            return Error{where + ": translation, rotation or scale of the wrong length"};
        if (!node.translation.empty()) m = glm::translate(m, glm::make_vec3(node.translation.data()));
        if (!node.rotation.empty()) {
            const auto& r = node.rotation;  // x, y, z, w
            const glm::dquat q(r[3], r[0], r[1], r[2]);
            if (!(glm::length(q) > 0.0)) return Error{where + ": zero rotation quaternion"};
            m = m * glm::mat4_cast(glm::normalize(q));
        }
        if (!node.scale.empty()) m = glm::scale(m, glm::make_vec3(node.scale.data()));
    }
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return Error{where + ": non-finite transform"};
    return m;
}

// What the primitives give, corner by corner, before welding.
struct Corners {
    std::vector<glm::dvec3> positions, normals;
    std::vector<double> uv, color;   // 2 and 4 per corner
    std::vector<uint8_t> hasNormal, hasUv, hasColor;  // per triangle
    std::vector<uint32_t> triangleOfFile;             // sourceFace
    uint32_t fileTriangles = 0;
    uint32_t skippedPrimitives = 0;
};

// The vertex triples of a primitive's triangles (section 3.7.2.1); strip joints dropped.
Result<std::vector<std::array<uint32_t, 3>>> assemble(int mode, const std::vector<uint32_t>& v, const std::string& what) {
    std::vector<std::array<uint32_t, 3>> tris;
    const size_t n = v.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (n % 3 != 0) return Error{what + ": TRIANGLES with " + std::to_string(n) + " vertices (not a multiple of 3)"};
        for (size_t i = 0; i + 2 < n; i += 3) tris.push_back({v[i], v[i + 1], v[i + 2]});
        return tris;
    }
    for (size_t i = 0; i + 2 < n; ++i) {
        const std::array<uint32_t, 3> t = mode == TINYGLTF_MODE_TRIANGLE_STRIP
                                              ? std::array<uint32_t, 3>{v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]}
                                              : std::array<uint32_t, 3>{v[i + 1], v[i + 2], v[0]};
        if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0]) tris.push_back(t);
    }
    return tris;
}

bool repeatsPosition(const AccessorValues& positions, const std::array<uint32_t, 3>& tri) {
    const auto at = [&](uint32_t v) { return glm::make_vec3(&positions.values[3 * size_t(v)]); };
    return at(tri[0]) == at(tri[1]) || at(tri[1]) == at(tri[2]) || at(tri[2]) == at(tri[0]);
}

struct NodeContext {
    glm::dmat4 world;
    glm::dmat3 normalMatrix;  // inverse transpose of the upper 3x3 (times |det|: defined when singular)
    bool mirrored;
};

NodeContext nodeContext(const glm::dmat4& world) {
    const glm::dmat3 m(world);
    const double det = glm::determinant(m);
    glm::dmat3 cofactor;  // det * inverse(m)^T
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) cofactor[c][r] = glm::cross(m[(c + 1) % 3], m[(c + 2) % 3])[r];
    return {world, det < 0 ? -cofactor : cofactor, det < 0};
}

struct Reader {
    const tinygltf::Model& model;
    const std::string& name;
    const MeshReadOptions& options;
    size_t sizeBound;  // elements an accessor without a buffer view may have
    Corners out;

    Result<AccessorValues> attribute(const tinygltf::Primitive& p, const char* key, const AccessorRule& rule,
                                     const std::string& what, size_t vertexCount) {
        const int index = p.attributes.at(key);
        Result<AccessorValues> values = decodeAccessor(model, index, rule, std::string(key) + " of " + what, sizeBound);
        if (!values) return Error{name + ": glTF: " + values.error().message};
        if (vertexCount != SIZE_MAX && values->count != vertexCount)
            return Error{name + ": glTF: accessor " + std::to_string(index) + " (" + key + " of " + what + ") has " +
                         std::to_string(values->count) + " elements, POSITION has " + std::to_string(vertexCount)};
        return values;
    }

    // The primitive's vertex order: its indices (checked against the vertex count) or 0..n-1.
    Result<std::vector<uint32_t>> vertexOrder(const tinygltf::Primitive& p, const std::string& what, size_t vertexCount) {
        std::vector<uint32_t> order;
        if (p.indices < 0) {
            order.resize(vertexCount);
            for (size_t i = 0; i < vertexCount; ++i) order[i] = uint32_t(i);
            return order;
        }
        const AccessorRule rule{{1}, {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT}, false, true};
        Result<AccessorValues> indices = decodeAccessor(model, p.indices, rule, "indices of " + what, sizeBound);
        if (!indices) return Error{name + ": glTF: " + indices.error().message};
        order.resize(indices->count);
        for (size_t i = 0; i < indices->count; ++i) {
            const double v = indices->values[i];
            if (!(v < double(vertexCount)))
                return Error{name + ": glTF: accessor " + std::to_string(p.indices) + " (indices of " + what + "): index " +
                             std::to_string(uint64_t(v)) + " at element " + std::to_string(i) +
                             " out of range (the primitive has " + std::to_string(vertexCount) + " vertices)"};
            order[i] = uint32_t(v);
        }
        return order;
    }

    Status primitive(size_t meshIndex, size_t primitiveIndex, const NodeContext& node) {
        const tinygltf::Primitive& p = model.meshes[meshIndex].primitives[primitiveIndex];
        const std::string what = primitiveName(model, meshIndex, primitiveIndex);
        if (p.mode == TINYGLTF_MODE_POINTS || p.mode == TINYGLTF_MODE_LINE || p.mode == TINYGLTF_MODE_LINE_LOOP ||
            p.mode == TINYGLTF_MODE_LINE_STRIP) {
            warn(options, name + ": glTF: " + what + ": " + (p.mode == TINYGLTF_MODE_POINTS ? "POINTS" : "LINES") +
                              " primitive skipped");
            ++out.skippedPrimitives;
            return {};
        }
        if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP && p.mode != TINYGLTF_MODE_TRIANGLE_FAN)
            return Error{name + ": glTF: " + what + ": unknown mode " + std::to_string(p.mode)};
        if (!p.attributes.count("POSITION")) return Error{name + ": glTF: " + what + " has no POSITION attribute"};
        const AccessorRule positionRule{{3}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, true, true};
        Result<AccessorValues> positions = attribute(p, "POSITION", positionRule, what, SIZE_MAX);
        if (!positions) return positions.error();
        const size_t n = positions->count;
        AccessorValues normals, uv, color;
        const bool hasNormal = p.attributes.count("NORMAL"), hasUv = p.attributes.count("TEXCOORD_0"),
                   hasColor = p.attributes.count("COLOR_0");
        const std::initializer_list<int> unitTypes = {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};
        if (hasNormal) {
            Result<AccessorValues> r = attribute(p, "NORMAL", {{3}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, true, options.strict}, what, n);
            if (!r) return r.error();
            normals = std::move(*r);
        }
        if (hasUv) {
            Result<AccessorValues> r = attribute(p, "TEXCOORD_0", {{2}, unitTypes, true, true}, what, n);
            if (!r) return r.error();
            uv = std::move(*r);
        }
        if (hasColor) {
            Result<AccessorValues> r = attribute(p, "COLOR_0", {{3, 4}, unitTypes, true, true}, what, n);
            if (!r) return r.error();
            color = std::move(*r);
        }
        Result<std::vector<uint32_t>> order = vertexOrder(p, what, n);
        if (!order) return order.error();
        Result<std::vector<std::array<uint32_t, 3>>> tris = assemble(p.mode, *order, name + ": glTF: " + what);
        if (!tris) return tris.error();
        for (auto tri : *tris) {
            // non-indexed strips and fans join at repeated positions rather than indices
            if (p.mode != TINYGLTF_MODE_TRIANGLES && repeatsPosition(*positions, tri)) continue;
            if (node.mirrored) std::swap(tri[1], tri[2]);
            for (uint32_t v : tri) {
                if (Status s = corner(*positions, normals, uv, color, v, node, what); !s) return s;
            }
            out.hasNormal.push_back(hasNormal);
            out.hasUv.push_back(hasUv);
            out.hasColor.push_back(hasColor);
            if (out.fileTriangles >= UINT32_MAX / 3 - 1) return Error{name + ": glTF: too many triangles"};
            out.triangleOfFile.push_back(out.fileTriangles++);
        }
        return {};
    }

    Status corner(const AccessorValues& positions, const AccessorValues& normals, const AccessorValues& uv,
                  const AccessorValues& color, uint32_t v, const NodeContext& node, const std::string& what) {
        const double* p = &positions.values[3 * size_t(v)];
        const glm::dvec3 world = glm::dvec3(node.world * glm::dvec4(p[0], p[1], p[2], 1.0));
        for (int k = 0; k < 3; ++k)
            if (auto e = checkCoordinate(world[k], "coordinate"))
                return Error{name + ": glTF: POSITION of " + what + ", vertex " + std::to_string(v) + ": " + *e +
                             " (in world space)"};
        out.positions.push_back(world);
        if (!normals.values.empty()) {
            const double* q = &normals.values[3 * size_t(v)];
            glm::dvec3 n = node.normalMatrix * glm::dvec3(q[0], q[1], q[2]);
            if (auto e = checkNormal(n, !options.strict))
                return Error{name + ": glTF: NORMAL of " + what + ", vertex " + std::to_string(v) + ": " + *e};
            out.normals.push_back(n);
        } else {
            out.normals.push_back(glm::dvec3(0.0));
        }
        for (int k = 0; k < 2; ++k) out.uv.push_back(uv.values.empty() ? 0.0 : uv.values[2 * size_t(v) + k]);
        for (int k = 0; k < 4; ++k)
            out.color.push_back(color.values.empty() ? 1.0
                                : k < color.components ? color.values[size_t(color.components) * v + k] : 1.0);
        return {};
    }

    Status meshAt(int meshIndex, const NodeContext& node, const std::string& where) {
        if (meshIndex < 0 || size_t(meshIndex) >= model.meshes.size())
            return Error{name + ": glTF: " + where + " names mesh " + std::to_string(meshIndex) + ", which does not exist"};
        for (size_t p = 0; p < model.meshes[size_t(meshIndex)].primitives.size(); ++p)
            if (Status s = primitive(size_t(meshIndex), p, node); !s) return s;
        return {};
    }

    // Depth first from the roots; a node reached twice means the hierarchy is no tree (3.5.1).
    Status nodes(const std::vector<int>& roots) {
        std::vector<uint8_t> reached(model.nodes.size(), 0);
        std::vector<std::pair<int, glm::dmat4>> stack;
        for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::dmat4(1.0)});
        while (!stack.empty()) {
            const auto [index, parent] = stack.back();
            stack.pop_back();
            if (index < 0 || size_t(index) >= model.nodes.size())
                return Error{name + ": glTF: node " + std::to_string(index) + " does not exist (the file has " +
                             std::to_string(model.nodes.size()) + ")"};
            if (reached[size_t(index)])
                return Error{name + ": glTF: node " + std::to_string(index) + " is reached twice (the node hierarchy must be a tree)"};
            reached[size_t(index)] = 1;
            const tinygltf::Node& node = model.nodes[size_t(index)];
            Result<glm::dmat4> local = localMatrix(node, size_t(index), name);
            if (!local) return local.error();
            const glm::dmat4 world = parent * *local;
            if (node.mesh >= 0)
                if (Status s = meshAt(node.mesh, nodeContext(world), "node " + std::to_string(index)); !s) return s;
            for (auto child = node.children.rbegin(); child != node.children.rend(); ++child) stack.push_back({*child, world});
        }
        return {};
    }

    // The default scene, else scene 0; without scenes the root nodes, and without nodes every mesh.
    Status scene() {
        if (!model.scenes.empty()) {
            const int s = model.defaultScene >= 0 ? model.defaultScene : 0;
            if (size_t(s) >= model.scenes.size())
                return Error{name + ": glTF: default scene " + std::to_string(s) + " does not exist"};
            return nodes(model.scenes[size_t(s)].nodes);
        }
        if (!model.nodes.empty()) {
            std::vector<uint8_t> isChild(model.nodes.size(), 0);
            for (const tinygltf::Node& n : model.nodes)
                for (int c : n.children)
                    if (c >= 0 && size_t(c) < isChild.size()) isChild[size_t(c)] = 1;
            std::vector<int> roots;
            for (size_t i = 0; i < model.nodes.size(); ++i)
                if (!isChild[i]) roots.push_back(int(i));
            return nodes(roots);
        }
        for (size_t m = 0; m < model.meshes.size(); ++m)
            if (Status s = meshAt(int(m), nodeContext(glm::dmat4(1.0)), "the file"); !s) return s;
        return {};
    }
};

// The corners as a welded mesh with per-corner normals (only when every primitive has them)
// and attributes (defaults where a primitive has none: uv 0, colour white).
TriangleMesh weldedMesh(Corners& c, const std::string& name, const MeshReadOptions& options) {
    TriangleMesh mesh;
    mesh.sourceName = name;
    weldCorners(c.positions, mesh);
    const size_t triangles = mesh.triangles.size();
    size_t withNormal = 0, withUv = 0, withColor = 0;
    for (size_t t = 0; t < triangles; ++t) withNormal += c.hasNormal[t], withUv += c.hasUv[t], withColor += c.hasColor[t];
    if (withNormal == triangles) mesh.cornerNormals = std::move(c.normals);
    else if (withNormal > 0)
        warn(options, name + ": glTF: some primitives have no NORMAL: the file's normals are ignored (estimated instead)");
    if (withUv > 0) mesh.attributes.push_back({"uv", 2, std::move(c.uv)});
    if (withColor > 0) mesh.attributes.push_back({"color", 4, std::move(c.color)});
    mesh.sourceFace = std::move(c.triangleOfFile);
    mesh.sourceLine.assign(triangles, 0);
    return mesh;
}

} // namespace

Result<TriangleMesh> parseGltf(std::string_view bytes, bool binary, const std::string& name, const MeshReadOptions& options) {
    if (bytes.empty()) return Error{name + ": empty file"};
    Result<tinygltf::Model> model = loadModel(bytes, binary, name);
    if (!model) return model.error();
    size_t bufferBytes = bytes.size();
    for (const tinygltf::Buffer& b : model->buffers) bufferBytes += b.data.size();
    Reader reader{*model, name, options, 16 * bufferBytes, {}};
    if (Status s = reader.scene(); !s) return s.error();
    if (reader.out.triangleOfFile.empty())
        return Error{name + ": glTF: no triangles" +
                     (reader.out.skippedPrimitives ? " (only " + std::to_string(reader.out.skippedPrimitives) +
                                                         " POINTS or LINES primitives)"
                                                   : std::string(" in the default scene"))};
    return weldedMesh(reader.out, name, options);
}

} // namespace quintess::mesh
