// Internal: Loop limit normals per sector (OpenSubdiv), used by computeCornerNormals.
#pragma once

#include <cstdint>
#include <vector>

#include "quintess/mesh.h"

namespace quintess::mesh {

/// `sector` gives each corner's sector id in [0, sectorCount) (computeCornerSectors). The mesh
/// must have passed buildTopology.
Result<std::vector<glm::dvec3>> loopCornerNormals(const TriangleMesh& mesh, const std::vector<uint32_t>& sector,
                                                  uint32_t sectorCount);

} // namespace quintess::mesh
