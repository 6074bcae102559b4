// Fuzz target: the glTF 2.0 reader (.gltf JSON, or .glb when the input starts with the "glTF"
// magic) and the repair behind it. External buffers resolve against a directory that does not
// exist, so no input reads a file. Every input must give a mesh or an error value.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "quintess/mesh.h"
#include "quintess/mesh_repair.h"
#include "quintess/mesh_topology.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const auto format = bytes.substr(0, 4) == "glTF" ? quintess::MeshFormat::Glb : quintess::MeshFormat::Gltf;
    quintess::Result<quintess::TriangleMesh> mesh =
        quintess::parseMesh(bytes, format, "/nonexistent-quintess-fuzz/fuzz.gltf", {.strict = false});
    if (!mesh.ok()) return 0;
    quintess::Result<quintess::RepairReport> repaired = quintess::repairMesh(*mesh);
    if (!repaired.ok()) return 0;
    (void)quintess::buildTopology(*mesh);
    return 0;
}
