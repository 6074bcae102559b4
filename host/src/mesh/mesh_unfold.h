// Internal: fold-free corner normals, shared by the G1 builder (estimated normals) and the mesh
// repair (file normals).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "quintess/mesh.h"
#include "quintess/status.h"

namespace quintess {
struct MeshTopology;
}

namespace quintess::mesh {

/// A triangle folds its patch corner when it faces the corner's normal by less than this
/// (the dot product of the unit normals: sin 2 deg, i.e. more than 88 deg away).
inline const double kFoldFacing = std::sin(2.0 * M_PI / 180.0);

/// Tilts, per sector, a normal that a triangle of the sector faces by less than 2 deg to the
/// nearest one all its triangles face (mayTilt; else an error naming the vertex and triangle).
/// Returns the number of sectors tilted. A sector that no direction works for is an error, or,
/// with `foldedVertices`, its vertex is appended there.
Result<uint32_t> unfoldCornerNormals(const TriangleMesh& mesh, const MeshTopology& topo,
                                     const std::vector<uint8_t>& creases, bool mayTilt,
                                     std::vector<glm::dvec3>& normals,
                                     std::vector<uint32_t>* foldedVertices = nullptr);

} // namespace quintess::mesh
