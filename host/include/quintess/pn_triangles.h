// quintess — patch tables built directly from a mesh, without a solve: PN triangles (the C0
// baseline the G1 construction is compared against) and the flat mesh.
#pragma once

#include <vector>

#include "quintess/mesh.h"
#include "quintess/mesh_topology.h"
#include "quintess/patch_table.h"
#include "quintess/status.h"

namespace quintess {

/// Curved PN triangles (Vlachos, Peters, Boyd, Mitchell: "Curved PN Triangles", I3D 2001): one
/// cubic Bezier triangle per mesh triangle from its corners and corner normals, degree-elevated
/// twice to quintic so that every quintess evaluator, shader and tool handles them as
/// PatchType::QuinticTriangle. Continuity: C0 wherever the two sides of an edge share their
/// corner normals (edge curves depend only on the edge), normals jump across edges (not G1).
/// `cornerNormals`: 3 unit normals per triangle (computeCornerNormals).
PatchTable buildPNTriangles(const TriangleMesh& mesh, const MeshTopology& topology,
                            const std::vector<glm::dvec3>& cornerNormals);

/// The flat input mesh as patches: each triangle a linear quintic (b_ijk = (i P0 + j P1 +
/// k P2) / 5), with edge adjacency when the topology is valid (for the g1-error mode). Errors:
/// those of buildTopology.
Result<PatchTable> buildFlatPatches(const TriangleMesh& mesh);

} // namespace quintess
