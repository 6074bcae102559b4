// Fuzz target: the STL reader (ASCII and binary, told apart by content) and the repair behind it.
// Every input must give a mesh or an error value.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "quintess/mesh.h"
#include "quintess/mesh_repair.h"
#include "quintess/mesh_topology.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    quintess::Result<quintess::TriangleMesh> mesh = quintess::parseMesh(bytes, quintess::MeshFormat::Stl, "fuzz", {.strict = false});
    if (!mesh.ok()) return 0;
    quintess::Result<quintess::RepairReport> repaired = quintess::repairMesh(*mesh, {.weld = 1e-3});
    if (!repaired.ok()) return 0;
    (void)quintess::buildTopology(*mesh);
    return 0;
}
