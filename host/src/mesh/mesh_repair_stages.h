// Internal: the stages of repairMesh (quintess/mesh_repair.h), in the order it runs them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "quintess/mesh.h"
#include "quintess/mesh_repair.h"
#include "quintess/mesh_topology.h"

namespace quintess::mesh {

/// The mesh being repaired: its current triangles, each corner's input corner, and each
/// vertex's input vertex. Positions only grow (split vertices are appended).
struct RepairWork {
    TriangleMesh& mesh;
    RepairReport& report;
    std::vector<std::array<uint32_t, 3>> triangles;
    std::vector<std::array<uint32_t, 3>> corners;  ///< input corner (3t + c) of each corner
};

/// Relative area tolerance of a zero-area triangle (buildTopology's).
constexpr double kZeroAreaRelative = 1e-12;

/// True when the triangle's area is zero to buildTopology's tolerance.
bool isZeroArea(const std::vector<glm::dvec3>& positions, const std::array<uint32_t, 3>& tri);

/// Removes the triangles whose `keep` flag is 0.
void keepTriangles(RepairWork& work, const std::vector<uint8_t>& keep);

/// Merges vertices within weld * bbox diagonal (exactly equal ones for weld = 0).
void weldVertices(RepairWork& work, double weld);
/// Triangles with a repeated vertex (their edge has collapsed already): removed.
void removeRepeatedVertexTriangles(RepairWork& work);
/// Triangles with the vertices of an earlier one: removed.
void dropDuplicateFaces(RepairWork& work);
/// Zero-area triangles: collapsed along their shortest edge, or removed (mesh_repair_collapse.cpp).
void collapseDegenerateTriangles(RepairWork& work);
/// Edges of more than two faces cut open, then one vertex per fan.
void splitNonManifold(RepairWork& work);
/// Consistent orientation per connected component; a non-orientable one is an error.
Status orientComponents(RepairWork& work);
/// Zero-length or non-finite file normals replaced, folding ones tilted (mesh_repair_normals.cpp).
/// `topo` is the repaired mesh's.
Status repairFileNormals(TriangleMesh& mesh, const MeshTopology& topo, RepairReport& report);

} // namespace quintess::mesh
