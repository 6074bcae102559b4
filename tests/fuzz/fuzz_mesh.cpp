// Fuzz target: the OBJ, OFF and PLY parsers and the topology validation behind them. The first
// byte picks the format; the rest is the file. Every input must give a mesh or an error value.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "quintess/mesh.h"
#include "quintess/mesh_topology.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 1) return 0;
    const auto format = quintess::MeshFormat(data[0] % 3);
    const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
    quintess::Result<quintess::TriangleMesh> mesh = quintess::parseMesh(bytes, format, "fuzz");
    if (!mesh.ok()) return 0;
    quintess::Result<quintess::MeshTopology> topo = quintess::buildTopology(*mesh);
    if (!topo.ok()) return 0;
    (void)quintess::computeCornerNormals(*mesh, *topo, quintess::NormalMode::Angle, {});
    return 0;
}
