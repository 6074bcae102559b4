// Internal: the data the G1 construction passes between its stages (g1_build.cpp runs them).
//
// Control point numbering of the whole surface (PatchTable::controlPoints):
//   [0, V)              mesh vertices (patch corners)
//   [V, V + 4E)         4 points per undirected edge, ordered from the origin of the edge's
//                       canonical half-edge (the one with the smaller index): c1 c2 c3 c4
//   [V + 4E, + 6F)      6 interior points per triangle: slot c (0..2) = twist at corner c
//                       (barycentric index 3 at c, 1 elsewhere); slot 3+e = middle point next
//                       to edge e (2 at corners e and e+1, 1 at corner e+2)
// A patch point is addressed by barycentric indices (n0, n1, n2) on the patch's corners,
// n0+n1+n2 = 5; in PatchTable order that is quinticIndex(n1, n2).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "quintess/g1_quintic.h"
#include "mesh/mesh_unfold.h"
#include "quintess/mesh_topology.h"

namespace quintess::g1 {

struct Layout {
    uint32_t vertexCount = 0, edgeCount = 0, faceCount = 0;
    std::vector<uint32_t> edgeOf;        ///< per half-edge
    std::vector<uint32_t> canonical;     ///< per edge: its canonical half-edge

    uint32_t pointCount() const { return vertexCount + 4 * edgeCount + 6 * faceCount; }
    uint32_t edgeBase(uint32_t edge) const { return vertexCount + 4 * edge; }
    uint32_t faceBase(uint32_t t) const { return vertexCount + 4 * edgeCount + 6 * t; }
    /// The m-th point (m = 1..4) of the boundary curve of half-edge h, counted from its origin.
    uint32_t edgePoint(uint32_t h, int m) const {
        const uint32_t e = edgeOf[h];
        return edgeBase(e) + uint32_t(canonical[e] == h ? m - 1 : 4 - m);
    }
    /// Global index of the point with barycentric indices n of triangle t.
    uint32_t patchPoint(const TriangleMesh& mesh, uint32_t t, int n0, int n1, int n2) const;
};

Layout makeLayout(const TriangleMesh& mesh, const MeshTopology& topo);

/// Barycentric indices of patch point with local (j, k) index order, for all 21 points.
struct Bary {
    int n[3];
};
const std::array<Bary, 21>& patchBary();

/// Tangent rule and X vertices (g1_tangents.cpp).
struct Tangents {
    /// Per edge, the tangent vector (c1 - c0 and c4 - c5 of the quintic boundary curve) at the
    /// origin [2e] and at the target [2e+1] of the canonical half-edge.
    std::vector<glm::dvec3> atEnd;
    /// Per edge end (same indexing): mu = 0 exactly there (the two cross tangents are opposite).
    std::vector<uint8_t> muZero;
    std::vector<uint8_t> isX;            ///< per vertex: interior, valence 4, mu = 0 on all edges
    /// The snaps made, in order: the directions at edge ends m and p (atEnd indices) were made
    /// exactly opposite, both turned (mode 0), m set to -p (1), p to -m (2), or neither (3:
    /// both fixed and already opposite). A plan replays them per pose (pose_global.cpp).
    struct Snap {
        uint32_t m = 0, p = 0, mode = 0;
    };
    std::vector<Snap> snaps;
    uint32_t xCount = 0;
    /// Vertices whose tangent directions are spread out instead of projected (a fan folded
    /// over itself, or with a projected corner of 0 or 180 deg).
    uint32_t spreadFans = 0;
};
/// Fold-free corner normals (mesh/mesh_unfold.h; the mesh repair tilts file normals with it).
using mesh::unfoldCornerNormals;

/// A vertex's fan in walk order from vertexHalfedge (g1_fan.cpp): the outgoing half-edges and,
/// at a boundary vertex, the incoming boundary edge last; chords[i] runs from the vertex to the
/// other end of edge i. Corner i (triangle halfedges[i] / 3, corner normal
/// normals[halfedges[i]]) lies between directions i and i + 1 (mod size() when closed).
/// Empty for an unreferenced vertex.
struct VertexFan {
    std::vector<uint32_t> halfedges;
    std::vector<glm::dvec3> chords;
    bool closed = false;
    size_t size() const { return halfedges.size(); }
    size_t corners() const { return closed ? size() : size() - 1; }
    /// Direction i is the incoming boundary edge (halfedges[i] ends at the vertex).
    bool incoming(size_t i) const { return !closed && i + 1 == size(); }
};
void walkFan(const TriangleMesh& mesh, const MeshTopology& topo, uint32_t v, VertexFan& fan);
/// fixed[i] = 1 where a sector of the fan ends at direction i: a boundary edge, or a crease
/// between two sectors (the corner normals on its two sides differ). Returns the number of
/// crease directions.
size_t fanSectorEnds(const VertexFan& fan, const std::vector<glm::dvec3>& cornerNormals,
                     std::vector<uint8_t>& fixed);

/// Kinked creases (g1_kinks.cpp): a crease vertex where some sector's two crease tangents
/// (n1 x n2) are not 1 to 179 deg per corner apart gets one normal, the angle-weighted normal
/// of its whole fan, on all its corners. Returns the number of such vertices.
uint32_t mergeKinkedCreaseSectors(const TriangleMesh& mesh, const MeshTopology& topo,
                                  std::vector<glm::dvec3>& normals);

/// `referenceNormals`: per corner, the sphere-exact normals of the Fitted length rule; empty for
/// the Arc rule.
Tangents computeTangents(const TriangleMesh& mesh, const MeshTopology& topo, const Layout& layout,
                         const std::vector<glm::dvec3>& cornerNormals,
                         const std::vector<glm::dvec3>& referenceNormals,
                         const std::vector<uint8_t>& creases, const G1Options& options);

/// Default positions of every control point (g1_defaults.cpp): the degree-elevated cubic
/// (PN-like) patch built from the tangents. Tangent points are final; inner points are starting
/// values and the target of the solve's pull.
std::vector<glm::dvec3> defaultPoints(const TriangleMesh& mesh, const MeshTopology& topo,
                                      const Layout& layout, const Tangents& tangents);

/// The control points one interior edge's G1 equations see, as global indices, oriented along
/// the canonical half-edge h (patch P = h/3) from a = origin(h) to b = target(h); Q = twin/3.
/// c[m]: boundary curve, p[m] / q[m]: the row next to it in P / Q (adjacent to c[m], c[m+1]).
struct EdgeFrame {
    uint32_t edge = 0, h = 0, twin = 0;
    uint32_t c[6], p[5], q[5];
};
EdgeFrame edgeFrame(const TriangleMesh& mesh, const Layout& layout, const MeshTopology& topo,
                    uint32_t edge);

/// Scalar functions of one edge's G1 condition nu a + mu e + lambda c = 0 (g1_scalars.cpp),
/// Bernstein coefficients of degree 1 or 2 in the edge parameter.
struct EdgeScalars {
    int degree = 1;
    double nu[3] = {1, 1, 1}, mu[3] = {0, 0, 0}, lambda[3] = {1, 1, 1};
};

/// For every interior non-crease edge (others: degree 0 = no condition). Edges at X vertices
/// get quadratic functions whose middle coefficients satisfy each X vertex's compatibility.
/// Returns an error when an X vertex's compatibility cannot be met.
struct ScalarResult {
    std::vector<EdgeScalars> edges;     ///< per edge; degree 0 for edges without G1 condition
    uint32_t quadraticEdges = 0;
    double compatibilityResidual = 0.0;
};
Result<ScalarResult> computeScalars(const TriangleMesh& mesh, const MeshTopology& topo,
                                    const Layout& layout, const std::vector<uint8_t>& creases,
                                    const Tangents& tangents,
                                    const std::vector<glm::dvec3>& points);

/// One scalar-coefficient G1 equation: sum coeff[i] * point[index[i]] = 0.
struct Equation {
    std::vector<std::pair<uint32_t, double>> terms;
    uint32_t edge = 0;
    int alpha = 0;
};
/// The equations alpha = 1 .. 3+degree of one edge (the end ones, alpha = 0 and 4+degree, hold
/// by the tangent rule). Terms with equal indices are merged.
void edgeEquations(const EdgeFrame& frame, const EdgeScalars& s, std::vector<Equation>& out);
/// Only equation alpha of the edge.
Equation edgeEquation(const EdgeFrame& frame, const EdgeScalars& s, int alpha);

/// Thin-plate energy matrix of one quintic patch over the planar triangle with the given edge
/// lengths (g1_energy.cpp): E = sum_mn K[m][n] <b_m, b_n> is the integral over the triangle of
/// |x_ss|^2 + 2|x_st|^2 + |x_tt|^2 in its own orthonormal coordinates. Row-major 21 x 21,
/// local points in PatchTable order.
std::array<double, 441> thinPlateMatrix(const glm::dvec3& p0, const glm::dvec3& p1,
                                        const glm::dvec3& p2);

/// The triangle over which the solve measures a patch's thin-plate energy (g1_energy.cpp): the
/// mesh triangle, or, where its height over its longest edge is below kMinFairingHeight times
/// that edge, the triangle with its apex moved out across the edge to that height.
constexpr double kMinFairingHeight = 0.05;
std::array<glm::dvec3, 3> fairingTriangle(const glm::dvec3& p0, const glm::dvec3& p1,
                                          const glm::dvec3& p2);

/// The equality-constrained least-squares solve (g1_solve.cpp). Moves the unknown points from
/// their defaults so that every equation holds; returns the final points.
struct SolveInput {
    const TriangleMesh* mesh = nullptr;
    const MeshTopology* topo = nullptr;
    const Layout* layout = nullptr;
    const std::vector<Equation>* equations = nullptr;
    std::vector<uint8_t> isUnknown;     ///< per control point
    std::vector<double> rowScale;       ///< per equation: length scale of its edge
};
struct SolveOutput {
    std::vector<glm::dvec3> points;
    uint32_t iterations = 0;
    double residual = 0.0;              ///< max |equation| / its length scale
    uint32_t worstEquation = 0;
    uint32_t parts = 1;
};
/// The solve's input: the unknowns (the six interior points of every patch and the two middle
/// points of every G1 edge's curve), every G1 edge's equations (appended to `equations`) and
/// their length scale, the edge's length (g1_build.cpp).
SolveInput solveInput(const TriangleMesh& mesh, const MeshTopology& topo, const Layout& layout,
                      const std::vector<EdgeScalars>& scalars, std::vector<Equation>& equations);
/// The patch table of the solved points, and the report's measures of it: excursion, correction
/// (from the default points) and thin-plate energy (g1_build.cpp).
PatchTable patchTable(const TriangleMesh& mesh, const MeshTopology& topo, const Layout& layout,
                      const std::vector<uint8_t>& creases, const std::vector<glm::dvec3>& normals,
                      const std::vector<glm::dvec3>& solved, const std::vector<glm::dvec3>& defaults,
                      G1BuildReport& measured);
/// The whole mesh at once, or in parts (solveInParts) when it has more than kPartsFrom times
/// G1Options::partFaces triangles.
SolveOutput solveG1(const SolveInput& in, std::vector<glm::dvec3> points, const G1Options& options);

/// The whole-mesh solve of a sequence of poses of one mesh (a plan: every pose has the same
/// unknowns and equations, so the same sparsity pattern). The pattern is analysed once; each
/// pose is then either factorised anew with the regularisation that worked for the first, or,
/// with `reuse`, refined with the previous pose's factorisation as its preconditioner (and
/// factorised anew only where that does not converge). Falls back to solveKkt's full sequence
/// of regularisations when a pose's refinement fails.
class PoseSolver {
  public:
    PoseSolver(bool reuse);
    ~PoseSolver();
    PoseSolver(const PoseSolver&) = delete;
    PoseSolver& operator=(const PoseSolver&) = delete;
    /// Solves one pose from its default points; `refactorised` says whether it factorised.
    SolveOutput solve(const SolveInput& in, std::vector<glm::dvec3> points, const G1Options& options,
                      bool& refactorised);

  private:
    struct State;
    std::unique_ptr<State> state_;
};

/// One part of the solve: the patches whose energy counts, the equations to meet, and the
/// control points that are unknown in it. Every other point keeps its value in `points`; where
/// that differs from its default (a point fixed by an earlier part), the energy of the part's
/// patches sees the change.
struct SolvePart {
    std::vector<uint32_t> faces;        ///< ascending
    std::vector<uint32_t> equations;    ///< ascending indices into SolveInput::equations
    std::vector<uint32_t> unknowns;     ///< ascending control point indices
};
/// Every face, equation and unknown of the input.
SolvePart wholeMesh(const SolveInput& in);
struct PartOutput {
    uint32_t iterations = 0;
    double residual = 0.0;              ///< of the part's equations
    uint32_t worstEquation = 0;         ///< index into SolveInput::equations
};
/// Moves the part's unknowns in `points` (the other points are read only). `column`: per
/// control point, -1 (scratch, restored on return). The caller sets the BLAS threads (parts may
/// run concurrently).
PartOutput solvePart(const SolveInput& in, const SolvePart& part, const std::vector<glm::dvec3>& defaults,
                     std::vector<glm::dvec3>& points, std::vector<int32_t>& column,
                     const G1Options& options);

/// OpenBLAS's process-wide thread count (the BLAS under CHOLMOD) for the object's lifetime;
/// threads <= 0 or another BLAS: nothing changes.
class ScopedBlasThreads {
  public:
    explicit ScopedBlasThreads(int threads);
    ~ScopedBlasThreads();
    ScopedBlasThreads(const ScopedBlasThreads&) = delete;
    ScopedBlasThreads& operator=(const ScopedBlasThreads&) = delete;

  private:
    void (*set_)(int) = nullptr;
    int saved_ = 0;
};

/// A domain of more than kPartsFrom * G1Options::partFaces triangles is solved in parts.
constexpr uint64_t kPartsFrom = 3;
/// The part (0 .. partCount-1) of each of `faces`, in equal runs along a Morton curve of the
/// triangles' centroids (g1_parts.cpp).
std::vector<uint32_t> partitionFaces(const TriangleMesh& mesh, const std::vector<uint32_t>& faces,
                                     uint32_t partCount);
/// The solve in parts (g1_parts.cpp): linear in the mesh size where one factorisation is not.
/// Empty when the parts' result does not meet every equation (the caller then solves the
/// whole mesh at once).
std::optional<SolveOutput> solveInParts(const SolveInput& in, std::vector<glm::dvec3> points,
                                        const G1Options& options);

} // namespace quintess::g1
