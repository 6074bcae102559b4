// quintess — G1 quintic triangular patches over a triangle mesh.
//
// One patch per mesh triangle: patch t is triangle t, with the triangle's corner order
// ((u,v) = (0,0) first corner). The surface interpolates the mesh vertices and the corner normals
// and is G1 across every interior edge that is not a crease; crease and boundary edges are C0
// (boundary curves are stored once, so C0 is exact bit for bit). Two constructions:
//   global  one quintic triangular Bezier patch per triangle (21 control points,
//           PatchType::QuinticTriangle) after Jiang ("The lowest degree of G1 interpolation over
//           3D triangulation", section 3): the inner points of the whole mesh come from one
//           constrained least-squares solve (fairest; 50-120 us per face).
//   local   one split-twist quintic Gregory triangle per triangle (24 control points,
//           PatchType::GregoryTriangle): every control point depends only on the two triangles
//           of its edge and the fans of the edge's ends, in O(1) work per face and no solve (for
//           animated meshes, pose_plan.h); rational near the corners.
//
// Vocabulary (used by the builder, the check and the CLI):
//   tangent point   the boundary control point next to a corner (b_410 etc.); fixed by the
//                   tangent rule, it lies in the corner's tangent plane.
//   inner points    the two middle points of every boundary curve (a032/a023 in the paper) and
//                   the six interior points of every patch (three corner twists b_311, b_131,
//                   b_113 and three edge-middle points b_221, b_212, b_122). These are the
//                   unknowns of the G1 solve.
//   X vertex        an interior vertex of valence 4 whose opposite edge tangents are collinear
//                   (octahedron, quad grids split into triangles). Its G1 equations are singular;
//                   the builder uses quadratic scalar functions on its edges.
//   excursion       largest distance of a patch's control point from its flat position on the
//                   triangle (b_ijk vs (i P0 + j P1 + k P2)/5), relative to the longest edge.
//   surface excursion  the same for the surface: the patch at (u, v) = (j, k) / 5 against the
//                   flat triangle there, at those 21 points. At most the excursion (the patch
//                   lies in the convex hull of its control points' changes), usually far less.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "quintess/mesh.h"
#include "quintess/mesh_topology.h"
#include "quintess/patch_table.h"
#include "quintess/status.h"

namespace quintess {

/// Length rule of the tangent points (the direction is always the chord projected onto the
/// corner's tangent plane).
enum class TangentLengths {
    Auto,    ///< Fitted when the normals are estimated from the mesh (angle, area, loop), Arc for
             ///< file and sphere normals.
    Arc,     ///< The cubic Hermite length that reproduces a circular arc through both edge ends
             ///< with the corner normals.
    Fitted,  ///< The Arc length times the ratio of the chord's elevation over the tangent plane
             ///< of the sphere-exact normal (NormalMode::Sphere) to its elevation over the corner
             ///< normal's plane, on interior non-crease edges: where an estimated normal leans,
             ///< its boundary curves would bulge by 4/27 of the lean times the edge length.
};

/// Parses the CLI spelling of a length rule: "auto", "arc" or "fitted"; the error lists them.
Result<TangentLengths> parseTangentLengths(std::string_view name);

/// Which construction builds the patches (see the top of this file).
enum class G1Construction {
    Global, ///< Jiang's quintic triangles, one solve for the whole mesh
    Local,  ///< split-twist quintic Gregory triangles, no solve
};

/// Parses the CLI spelling of a construction: "global" or "local"; the error lists them.
Result<G1Construction> parseG1Construction(std::string_view name);
/// The CLI spelling of a construction.
const char* g1ConstructionName(G1Construction construction);

/// Options of buildG1Patches.
struct G1Options {
    /// The construction (global by default). The local one ignores the solve's options
    /// (xVertexTolerance, thinPlateWeight, pullWeight, curvePullFactor, solverThreads,
    /// partFaces, threads): it has no equations to solve.
    G1Construction construction = G1Construction::Global;
    /// Where vertex normals come from (mesh_topology.h). Auto = file normals if present, else
    /// angle-weighted.
    NormalMode normals = NormalMode::Auto;
    /// Interior edges whose dihedral angle exceeds this (degrees) are creases (C0 only, normals
    /// split per sector). Negative: no creases. With NormalMode::File and Auto the file's hard
    /// edges are creases too: split file normals and smoothing group borders (markCreases).
    double creaseAngleDegrees = -1.0;
    /// Edge-end cross tangents within this angle (radians) of opposite are snapped to exactly
    /// opposite (mu = 0 there; four such ends at a valence-4 vertex make an exact X vertex), since
    /// nearly-X vertices are as ill-conditioned as exact ones. No direction turns by more than a
    /// quarter of an adjacent corner angle.
    double xVertexTolerance = 0.2;
    /// Length rule of the tangent points (see TangentLengths).
    TangentLengths tangentLengths = TangentLengths::Auto;
    /// Objective of the G1 solve, per patch: thinPlateWeight * (thin-plate energy of the change
    /// from the default patch, times the triangle area) + pullWeight * (sum of squared changes
    /// of the inner points). Both are scale-free (docs/CONCEPTS.md, "The G1 solve").
    double thinPlateWeight = 0.01;
    /// Weight of the pull term of the objective above (>= 0).
    double pullWeight = 1.0;
    /// Extra factor on the pull of the two middle points of every boundary curve with a G1
    /// condition: the solve then prefers to move the patches' interior points rather than the
    /// curves, where the defaults are most accurate (the tangent rule reproduces circular arcs).
    /// The default was chosen on sphere data (docs/CONCEPTS.md, "The G1 solve").
    double curvePullFactor = 100.0;
    /// Threads of the BLAS inside the sparse factorisation (OpenBLAS under CHOLMOD; the
    /// process-wide OpenBLAS setting is changed for the solve only and restored). 0: leave the
    /// BLAS as the environment configured it (e.g. OPENBLAS_NUM_THREADS). The default, 1, is
    /// the fastest on shared or busy machines (docs/PERFORMANCE.md). Not used without CHOLMOD.
    int solverThreads = 1;
    /// Meshes with more than 3 times this many triangles are solved in parts of about this
    /// many (see docs/CONCEPTS.md, "The solve in parts"): first the patches along the parts'
    /// borders, then every part on its own, concurrently. One factorisation of the whole mesh
    /// grows faster than the mesh; the parts keep the build linear. The surface differs from
    /// the one-solve surface near the borders and is exactly G1 all the same. 0: always one
    /// solve.
    uint32_t partFaces = 4096;
    /// Threads solving the parts concurrently (0: one per hardware thread).
    int threads = 0;
    /// Called with (stage name, fraction done in [0, 1]) during the build (may be empty).
    std::function<void(const char* stage, double fraction)> progress;
};

/// What the builder measured on its own result.
struct G1BuildReport {
    uint32_t unknowns = 0;          ///< inner points solved for
    uint32_t equations = 0;         ///< scalar-coefficient G1 equations (each applies to x, y, z)
    uint32_t xVertices = 0;         ///< exact or snapped X vertices
    uint32_t tiltedNormals = 0;     ///< estimated vertex (sector) normals tilted so that no
                                    ///< triangle faces away from them (its patch would fold)
    uint32_t foldedVertices = 0;    ///< vertices whose fan folds over itself (no normal faces all
                                    ///< its triangles): their estimated normals are kept and their
                                    ///< tangent directions spread out (counted in spreadFans too)
    uint32_t firstFoldedVertex = 0; ///< the first of them (when foldedVertices > 0)
    uint32_t spreadFans = 0;        ///< vertices whose tangent directions are spread out around
                                    ///< the normal instead of projected from the edges: folded
                                    ///< fans and fans with a projected corner of ~0 or ~180 deg
    uint32_t creaseKinks = 0;       ///< crease vertices given one normal on all their corners:
                                    ///< some sector's crease tangents were out of its reach (a
                                    ///< kink: collinear tangents around a 94 deg corner)
    uint32_t quadraticEdges = 0;    ///< edges with quadratic scalar functions
    uint32_t iterations = 0;        ///< augmented-Lagrangian iterations of the solve (in parts:
                                    ///< the most any one solve took)
    uint32_t solveParts = 1;        ///< parts the mesh was solved in (G1Options::partFaces);
                                    ///< 1: one solve of the whole mesh
    double g1Residual = 0.0;        ///< max |equation| / (longest edge length), after the solve
    double maxExcursion = 0.0;      ///< see the vocabulary above
    uint32_t maxExcursionPatch = 0; ///< the patch (triangle) where it is reached
    double maxCorrection = 0.0;     ///< max |inner point - default| / longest edge of its patch
    double thinPlateEnergy = 0.0;   ///< sum over patches of the integral of |Hessian|^2 (x, y, z)
};

/// Builds the patches of a triangle mesh. Errors: invalid topology (non-manifold, bad indices,
/// ...), missing normals for NormalMode::File, or a G1 system the solver could not satisfy
/// (the error names the worst edge). `report` may be null.
Result<PatchTable> buildG1Patches(const TriangleMesh& mesh, const G1Options& options = {},
                                  G1BuildReport* report = nullptr);

/// Continuity and interpolation of a QuinticTriangle patch table, measured from the patches and
/// table.source only (what `quintess check` prints; its JSON keys are the member names in
/// snake_case: g1MaxAngleRad is "g1_max_angle_rad").
struct G1CheckReport {
    double g1MaxAngleRad = 0.0;     ///< max angle between the two patches' normals cross(du,dv)
                                    ///< at 17 points along every interior non-crease edge
    double c0MaxGap = 0.0;          ///< max position gap along interior edges / bbox diagonal
    double interpMaxError = 0.0;    ///< max |corner - vertex| / bbox diagonal
    double normalMaxAngleRad = 0.0; ///< max angle between corner normals and source normals
    double g1Residual = 0.0;        ///< max over edges of the least-squares residual of
                                    ///< nu a + mu e + lambda c = 0 with quadratic scalars,
                                    ///< relative (smallest / largest singular value)
    uint32_t xVertices = 0;         ///< interior valence-4 vertices with collinear opposite
                                    ///< tangents (within 1e-8 rad)
    double maxExcursion = 0.0;      ///< see the vocabulary above
    double surfaceExcursion = 0.0;  ///< see the vocabulary above
};

/// Precondition: table.type is a triangle patch type (isTrianglePatch) and validatePatchTable(table) succeeded; edges
/// and source (cornerNormals, cornerVertices) may be empty, then the related measures are 0.
G1CheckReport checkG1Table(const PatchTable& table);

} // namespace quintess
