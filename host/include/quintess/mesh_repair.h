// quintess — repairing meshes from the wild: what buildTopology rejects, made valid.
//
// Read leniently (MeshReadOptions::strict = false), then repair:
//
//   std::vector<std::string> warnings;
//   Result<TriangleMesh> mesh = readMesh(path, {.strict = false, .warnings = &warnings});
//   Result<RepairReport> report = repairMesh(*mesh);
//   std::puts(repairSummary(*report).c_str());   // "repaired: 2 duplicate faces dropped, ..."
//
// Afterwards buildTopology accepts the mesh, and the G1 builders make it exactly G1 on its
// interior edges like any valid mesh. A mesh that needs nothing is left as it is.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "quintess/mesh.h"
#include "quintess/status.h"

namespace quintess {

/// Options of repairMesh.
struct RepairOptions {
    /// Vertices closer than this times the bounding-box diagonal are welded into one (the first
    /// in index order keeps its position); 0 welds only vertices at exactly the same position.
    /// Negative: no welding.
    double weld = 0.0;
    /// Whether the file normals will be used (NormalMode File or Auto): then zero-length and
    /// non-finite ones are replaced and folding ones tilted. When false they are left alone.
    bool fileNormals = true;
};

/// What repairMesh changed, in the order it works.
struct RepairReport {
    /// Vertices welded into another one (referenced vertices only).
    uint32_t weldedVertices = 0;
    /// Triangles dropped because another has the same three vertices (in either orientation).
    uint32_t duplicateFaces = 0;
    /// Zero-area triangles (or triangles with a repeated vertex) removed by collapsing their
    /// shortest edge: their vertex there merges into the edge's other end, and the triangle
    /// across that edge goes too (counted in `collapsedNeighbours`); the rest stays manifold.
    uint32_t collapsedDegenerate = 0;
    /// Non-degenerate triangles removed with a collapse (the one across the collapsed edge).
    uint32_t collapsedNeighbours = 0;
    /// Zero-area triangles removed without a collapse (it would have made the mesh
    /// non-manifold or folded a neighbour): the hole they leave is a boundary.
    uint32_t removedDegenerate = 0;
    /// Edges of three or more faces: all but two faces split off along the edge.
    uint32_t nonManifoldEdges = 0;
    /// Vertices whose triangles form several fans (bowties, and the ends of split edges): one
    /// vertex per fan, at the same position (C0 there, no G1 condition between the fans).
    uint32_t splitVertices = 0;
    /// Triangles flipped so that every connected component is consistently oriented.
    uint32_t flippedTriangles = 0;
    /// Vertices whose zero-length or non-finite file normals were replaced.
    uint32_t replacedNormals = 0;
    /// Vertices whose file normal was tilted so that no triangle faces more than 88 deg away.
    uint32_t tiltedNormals = 0;
    /// Vertices whose fan folds over itself (no normal is within 88 deg of all its triangles):
    /// its file normals are split into sectors each of its triangles face, with creases between.
    uint32_t creasedFans = 0;
    /// Vertices no triangle references (kept, and ignored).
    uint32_t unreferencedVertices = 0;
    /// One line per replaced or tilted normal, naming the vertex.
    std::vector<std::string> warnings;
    /// Per vertex of the repaired mesh: the input vertex it stands for (its position's source).
    std::vector<uint32_t> vertexSource;
    /// Per triangle corner (3t + c) of the repaired mesh: the input corner it came from.
    std::vector<uint32_t> cornerSource;
    /// Input vertex count (what a pose must have: applyRepair).
    uint32_t inputVertices = 0;
    /// The input's triangles (what a pose must have: applyRepair).
    std::vector<std::array<uint32_t, 3>> inputTriangles;

    /// True when a repair changed the mesh (unreferenced vertices alone change nothing).
    bool changed() const;
};

/// Repairs `mesh` in place, in this order: welding (RepairOptions::weld); triangles with a
/// repeated vertex and zero-area triangles (area <= 1e-12 * longest edge squared), collapsed or
/// removed; duplicate faces; non-manifold edges, then vertices with several fans, split; the
/// orientation made consistent per connected component (the one most of its triangles have, or
/// with file normals the one most of them face); then the file normals. Per-corner data
/// (cornerNormals, attributes) and per-triangle data (smoothingGroups, sourceFace, sourceLine)
/// follow their triangles. Errors: a non-orientable component (naming a triangle), no triangles
/// left, out-of-range indices or non-finite positions, and anything buildTopology still rejects
/// afterwards (it should not).
Result<RepairReport> repairMesh(TriangleMesh& mesh, const RepairOptions& options = {});

/// The report on one line: "repaired: 2 duplicate faces dropped, 1 bowtie vertex split, 3
/// degenerate triangles removed (edge collapsed)", or "" when nothing was repaired.
std::string repairSummary(const RepairReport& report);

/// The same repair applied to another pose of the input mesh (same vertex count, same
/// triangles): positions by RepairReport::vertexSource, corner normals by cornerSource, the
/// repaired triangles. Errors name the first difference from the input.
Result<TriangleMesh> applyRepair(const RepairReport& report, const TriangleMesh& repaired, const TriangleMesh& pose);

} // namespace quintess
