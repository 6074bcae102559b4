// quintess — patch tables: the one representation both patch schemes produce and every
// evaluator (CPU reference, Vulkan compute, Vulkan tessellation) consumes.
//
// Vocabulary (used the same way in C++, GLSL, docs and the CLI):
//   control point   a homogeneous point (w*x, w*y, w*z, w) in PatchTable::controlPoints.
//                   Quintic triangle patches always have w = 1.
//   patch           one surface piece; it lists its control points by index
//                   (PatchTable::controlIndices, pointsPerPatch() indices per patch), so points on
//                   a shared patch boundary are stored once and adjacent patches agree bit for bit.
//   patch coord     (patch, u, v); see evaluate.h.
//
// Per-type control point order:
//   QuinticTriangle  21 Bezier points b_ijk (i+j+k = 5) with weight w^i u^j v^k, w = 1-u-v.
//                    Stored by rows of constant k (power of v), j increasing within a row:
//                    index(j, k) = k*(13-k)/2 + j. (u,v) = (0,0) is the face's first vertex,
//                    (1,0) its second, (0,1) its third (OpenSubdiv's convention).
//   BBSurface        16 points P[row][col], row-major, index = 4*row + col; BB_col(u) BB_row(v).
//                    u runs along increasing column index, v along increasing row index.
//   BBCurve          4 points P[0..3]; the parameter is u (v is ignored).
//   GregoryTriangle  24 points: the 21 of QuinticTriangle, where the twist b_311 (b_131, b_113) at
//                    corner c is the copy owned by the patch edge leaving corner c (edge c), then
//                    points 21 + c: the copies owned by the edge arriving at corner c (edge c+2).
//                    The surface blends each corner's two copies rationally (see evaluate.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "quintess/status.h"

namespace quintess {

enum class PatchType : uint32_t {
    QuinticTriangle = 1, ///< Jiang's quintic triangular Bezier patch (21 points), G1 construction
    BBSurface = 2,       ///< Fang & Zhu rational BB spline surface patch (4x4 points)
    BBCurve = 3,         ///< Fang & Zhu rational BB spline curve segment (4 points)
    GregoryTriangle = 4, ///< split-twist quintic Gregory triangle (24 points), local G1 construction
};

/// Number of control points of one patch of the given type (21, 16, 4 or 24).
constexpr uint32_t pointsPerPatch(PatchType type) {
    return type == PatchType::QuinticTriangle ? 21u
           : type == PatchType::BBSurface     ? 16u
           : type == PatchType::BBCurve       ? 4u
                                              : 24u;
}
/// The most control points any patch type has.
constexpr uint32_t kMaxPointsPerPatch = 24;

/// Triangle patch types (quintic and Gregory): three corners, three edges, adjacency.
constexpr bool isTrianglePatch(PatchType type) {
    return type == PatchType::QuinticTriangle || type == PatchType::GregoryTriangle;
}

/// Index of quintic triangle control point b_ijk (i = 5-j-k) in a patch's 21 points.
constexpr uint32_t quinticIndex(uint32_t j, uint32_t k) { return k * (13 - k) / 2 + j; }

/// End condition of a BB spline along one parameter direction.
enum class EndCondition : uint32_t {
    Natural = 0, ///< every point interpolated, second derivative zero at the ends
    Closed = 1,  ///< periodic; the last patch wraps to point 0
    Given = 2,   ///< the paper's mode: the outer points are control points, not interpolated
};

/// Edge flags of a quintic triangle patch (PatchTable::edges).
enum EdgeFlags : uint32_t {
    kEdgeBoundary = 1u << 0, ///< no neighbour: no continuity condition
    kEdgeCrease = 1u << 1,   ///< neighbour exists but the join is only C0 (sharp crease)
};

/// Neighbour across edge e of a triangle patch. Edge e joins corner e to corner (e+1)%3:
/// edge 0 is v = 0, edge 1 is u + v = 1, edge 2 is u = 0.
struct PatchEdge {
    uint32_t neighbourPatch = UINT32_MAX; ///< UINT32_MAX on a boundary
    uint32_t neighbourEdge = UINT32_MAX;  ///< the same edge's index (0..2) in the neighbour
    /// EdgeFlags bits.
    uint32_t flags = kEdgeBoundary;
};

/// What the patches were built from: kept in the patch file so that `quintess check` can
/// measure interpolation and continuity without the original input.
struct PatchSource {
    // Mesh input (QuinticTriangle): the mesh vertices, one normal per patch corner (3 per patch:
    // corners may differ across creases), the vertex index of each patch corner.
    std::vector<glm::dvec3> points;       ///< mesh vertices, or BB grid / curve points
    std::vector<double> weights;          ///< BB weights (one per point); empty for meshes
    std::vector<glm::dvec3> cornerNormals;///< QuinticTriangle: 3 per patch
    std::vector<uint32_t> cornerVertices; ///< QuinticTriangle: 3 per patch, into points

    // BB input: the grid and its end conditions. Curves have rows = 1.
    /// BB grid size (curves: rows = 1, cols = point count); 0 for meshes.
    ///@{
    uint32_t rows = 0, cols = 0;
    ///@}
    EndCondition endU = EndCondition::Natural; ///< along a row (across columns); curves: the end
    EndCondition endV = EndCondition::Natural; ///< along a column (across rows)
};

/// Attribute points of one patch: the 3 corners of a triangle patch (quintic, Gregory), whose
/// values are interpolated linearly in barycentric coordinates (w, u, v); the control points of
/// a BB patch (16 or 4), whose values are interpolated with the patch's own rational basis and
/// control point weights, like its positions.
constexpr uint32_t attributePointsPerPatch(PatchType type) {
    return isTrianglePatch(type) ? 3u : pointsPerPatch(type);
}

/// A value carried over the patches and interpolated across each of them (texture coordinates,
/// colours): face-varying, so that a patch corner's values may differ from its neighbour's
/// across an edge (a UV seam) while the surface is the same.
/// Well-known names: "uv" (2 components), "color" (linear RGBA, 4 components).
struct PatchAttribute {
    /// Name, 1 to 255 bytes, unique within a table.
    std::string name;
    /// Values per attribute point (1 to 4).
    uint32_t components = 0;
    /// attributePointsPerPatch(type) * components values per patch, in patch and point order
    /// (triangles: corner 0, 1, 2; BB: control point order). Finite.
    std::vector<double> values;
};

/// A set of patches of one type. Invariants (checked by validatePatchTable):
/// controlIndices.size() == patchCount() * pointsPerPatch(type), every index < controlPoints.size(),
/// edges is empty or has 3 entries per patch (QuinticTriangle only), every attribute has its
/// values for every patch (PatchAttribute).
struct PatchTable {
    /// Type of every patch in the table.
    PatchType type = PatchType::QuinticTriangle;
    std::vector<glm::dvec4> controlPoints;  ///< homogeneous (wx, wy, wz, w)
    std::vector<uint32_t> controlIndices;   ///< pointsPerPatch(type) per patch
    std::vector<PatchEdge> edges;           ///< QuinticTriangle: 3 per patch (adjacency)
    /// What the patches were built from (may be empty).
    PatchSource source;
    /// Attributes interpolated over the patches (may be empty).
    std::vector<PatchAttribute> attributes;

    /// Number of patches (controlIndices.size() / pointsPerPatch(type)).
    uint32_t patchCount() const {
        return uint32_t(controlIndices.size() / pointsPerPatch(type));
    }
    /// Control point `i` of `patch`, homogeneous.
    const glm::dvec4& point(uint32_t patch, uint32_t i) const {
        return controlPoints[controlIndices[size_t(patch) * pointsPerPatch(type) + i]];
    }
};

/// Checks the structural invariants above; the error names the first offending patch.
Status validatePatchTable(const PatchTable& table);

/// Writes the patch file (format: docs/FORMATS.md) atomically: a temporary file in the same
/// directory is renamed over `path` only when everything was written.
Status writePatchFile(const PatchTable& table, const std::string& path);

/// Reads and validates a patch file; errors name the file and the offending section or patch.
Result<PatchTable> readPatchFile(const std::string& path);

/// Parses patch file bytes already in memory; `name` is used in error messages.
Result<PatchTable> parsePatchFile(std::string_view bytes, const std::string& name);

/// Axis-aligned bounding box of the (Euclidean) control points' source points, or of the
/// control points if the source is empty.
struct BoundingBox {
    /// Smallest and largest coordinates.
    ///@{
    glm::dvec3 min{0.0}, max{0.0};
    ///@}
    /// Length of the diagonal, max - min.
    double diagonal() const { return glm::length(max - min); }
};
BoundingBox boundingBox(const PatchTable& table);

} // namespace quintess
