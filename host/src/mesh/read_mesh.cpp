// readMesh / parseMesh: format dispatch by file extension.
#include <algorithm>
#include <cctype>

#include "io/file_io.h"
#include "mesh_readers.h"

namespace quintess {

Result<TriangleMesh> parseMesh(std::string_view bytes, MeshFormat format, const std::string& name,
                               const MeshReadOptions& options) {
    switch (format) {
    case MeshFormat::Obj: return mesh::parseObj(bytes, name, options);
    case MeshFormat::Off: return mesh::parseOff(bytes, name, options);
    case MeshFormat::Ply: return mesh::parsePly(bytes, name, options);
    case MeshFormat::Stl: return mesh::parseStl(bytes, name, options);
    case MeshFormat::Gltf: return mesh::parseGltf(bytes, false, name, options);
    case MeshFormat::Glb: return mesh::parseGltf(bytes, true, name, options);
    }
    return Error{name + ": unknown mesh format"};
}

Result<TriangleMesh> readMesh(const std::string& path, const MeshReadOptions& options) {
    const size_t dot = path.find_last_of('.');
    const size_t slash = path.find_last_of('/');
    std::string ext = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    MeshFormat format;
    if (ext == "obj") format = MeshFormat::Obj;
    else if (ext == "off") format = MeshFormat::Off;
    else if (ext == "ply") format = MeshFormat::Ply;
    else if (ext == "stl") format = MeshFormat::Stl;
    else if (ext == "gltf") format = MeshFormat::Gltf;
    else if (ext == "glb") format = MeshFormat::Glb;
    else return Error{path + ": unknown mesh file extension '." + ext + "' (expected .obj, .off, .ply, .stl, .gltf or .glb)"};
    Result<std::string> bytes = io::readWholeFile(path);
    if (!bytes.ok()) return bytes.error();
    return parseMesh(*bytes, format, path, options);
}

} // namespace quintess
