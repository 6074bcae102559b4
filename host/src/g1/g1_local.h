// Internal: the local G1 construction (split-twist quintic Gregory triangles), planned once
// from a rest mesh and posed by five data-parallel passes (g1_local_pose.cpp; the Vulkan compute
// construction runs the same passes in GLSL over the same arrays).
//
// Control point numbering of a local construction (PatchTable::controlPoints):
//   [0, V)              mesh vertices (patch corners)
//   [V, V + 4E)         4 points per edge, from the origin of its canonical half-edge (as Layout)
//   [V + 4E, + 9F)      3 per half-edge h (3 per patch edge): the row next to its boundary curve,
//                       r1 (the twist at h's origin that this edge owns), r2 (the middle point),
//                       r3 (the twist at h's target that this edge owns)
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "g1_internal.h"
#include "quintess/g1_quintic.h"
#include "quintess/mesh_topology.h"
#include "quintess/patch_table.h"

namespace quintess::g1 {

/// How a pose's corner normals are obtained.
enum class PoseNormals : uint32_t {
    Angle = 0,   ///< estimated: face normals weighted by the corner angle
    Area = 1,    ///< estimated: face normals weighted by the area
    Sphere = 2,  ///< estimated: Max's weights
    Given = 3,   ///< the pose supplies one normal per corner (file normals, Loop normals)
};

/// An edge end: where a boundary curve leaves a vertex (slot 2e at the canonical half-edge's
/// origin, 2e + 1 at its target).
struct EdgeEnd {
    uint32_t vertex = 0, other = 0;   ///< this end's vertex and the curve's other end
    uint32_t sector = 0;              ///< sector of the corner on the canonical half-edge's side
    uint32_t otherSector = 0;         ///< the twin's side (== sector unless the edge is a crease)
    uint32_t flags = 0;               ///< kEndG1 | kEndFrozen
};
constexpr uint32_t kEndG1 = 1u;       ///< interior, not a crease: the Fitted rule applies
constexpr uint32_t kEndFrozen = 2u;   ///< direction frozen in the sector frame (spread fans)

/// Everything a pose needs, decided once from the rest mesh.
struct LocalPlan {
    uint32_t vertexCount = 0, faceCount = 0, edgeCount = 0, sectorCount = 0;
    PoseNormals normals = PoseNormals::Angle;
    bool fitted = false;                 ///< Fitted tangent lengths (else Arc)
    std::vector<uint32_t> triangles;     ///< 3 per face
    std::vector<uint32_t> edgeOf;        ///< per half-edge
    std::vector<uint32_t> canonical;     ///< per edge: the half-edge with the smaller index
    std::vector<uint32_t> twin;          ///< per half-edge (kNoHalfedge on a boundary)
    std::vector<uint8_t> crease;         ///< per half-edge
    std::vector<uint32_t> cornerSector;  ///< per corner (= half-edge, at its origin)
    std::vector<uint32_t> sectorStart;   ///< sectorCount + 1: ranges of sectorCorner
    std::vector<uint32_t> sectorCorner;  ///< the corners of each sector, ascending
    /// Per sector: its tilted normal in the frame of the untilted one (n, x, n x x, x the first
    /// chord projected), w = 1; w = 0: not tilted.
    std::vector<glm::dvec4> sectorTilt;
    std::vector<EdgeEnd> ends;           ///< 2 per edge
    std::vector<glm::dvec2> frozen;      ///< per end: direction in its sector's frame (kEndFrozen)
    /// Fitted rule: per vertex, its corners (ranges of vertexCorner) and whether it is excluded
    /// (boundary or crease vertex: factor 1).
    std::vector<uint32_t> vertexStart, vertexCorner;
    std::vector<uint8_t> vertexExcluded;

    uint32_t pointCount() const { return vertexCount + 4 * edgeCount + 9 * faceCount; }
    uint32_t edgeBase(uint32_t e) const { return vertexCount + 4 * e; }
    uint32_t rowBase(uint32_t h) const { return vertexCount + 4 * edgeCount + 3 * h; }
    /// The m-th point (m = 1..4) of half-edge h's boundary curve, counted from its origin.
    uint32_t edgePoint(uint32_t h, int m) const {
        const uint32_t e = edgeOf[h];
        return edgeBase(e) + uint32_t(canonical[e] == h ? m - 1 : 4 - m);
    }
};

/// What the rest mesh's decisions were (for the build report).
struct PlanDecisions {
    uint32_t tiltedSectors = 0, frozenEnds = 0, spreadVertices = 0, kinkedVertices = 0;
    std::vector<uint32_t> foldedVertices;
};

/// Plans the local construction of `mesh` (its topology validated, creases, sectors, kinks,
/// tilts and spread fans decided at this pose). Errors as buildG1Patches.
/// With `globalTangents`, the plan serves the global construction: the rest pose's tangents with
/// the X snaps of options.xVertexTolerance (mu = 0 ends, X vertices, the snaps to replay) are
/// stored there.
Result<LocalPlan> planLocal(const TriangleMesh& mesh, const MeshTopology& topo, const G1Options& options,
                            PlanDecisions* decisions, Tangents* globalTangents = nullptr);

/// Per-pose scratch, sized once by makeScratch.
struct PoseScratch {
    std::vector<glm::dvec3> sectorNormal, sectorX, sectorReference;
    std::vector<glm::dvec2> vertexFit;   ///< Fitted: (eps, umbilic weight) per vertex
    std::vector<glm::dvec3> direction;   ///< per end: the unit tangent direction
    std::vector<glm::dvec3> tangent;     ///< per end: the quintic tangent vector c1 - c0
};
void makeScratch(const LocalPlan& plan, PoseScratch& scratch);

/// One pose's folds: corners whose triangle faces away from their sector normal.
struct PoseFolds {
    uint32_t count = 0;
    uint32_t firstVertex = UINT32_MAX;
};

// The five passes, each over an index range so that callers can split them across threads.
// `cornerNormals` is used only with PoseNormals::Given (3 per face).
void poseSectors(const LocalPlan& plan, const glm::dvec3* positions, const glm::dvec3* cornerNormals,
                 PoseScratch& s, uint32_t begin, uint32_t end);
void poseVertexFit(const LocalPlan& plan, const glm::dvec3* positions, PoseScratch& s, uint32_t begin,
                   uint32_t end);
void poseEnds(const LocalPlan& plan, const glm::dvec3* positions, PoseScratch& s, uint32_t begin,
              uint32_t end);
/// poseEnds in two steps, for the global construction's snaps in between: the directions
/// (into s.direction), then the tangents of those directions.
void poseEndDirections(const LocalPlan& plan, const glm::dvec3* positions, PoseScratch& s, uint32_t begin,
                       uint32_t end);
void poseEndLengths(const LocalPlan& plan, const glm::dvec3* positions, PoseScratch& s, uint32_t begin,
                    uint32_t end);
void poseCurves(const LocalPlan& plan, const glm::dvec3* positions, const PoseScratch& s,
                glm::dvec4* points, uint32_t begin, uint32_t end);
void poseRows(const LocalPlan& plan, const glm::dvec3* positions, const PoseScratch& s,
              glm::dvec4* points, uint32_t begin, uint32_t end);
/// Corners (over [begin, end) of the sectors) whose triangle faces away from the sector normal.
PoseFolds poseFolds(const LocalPlan& plan, const glm::dvec3* positions, const PoseScratch& s,
                    uint32_t begin, uint32_t end);

/// All passes on one thread: writes every control point (vertices included).
void poseAll(const LocalPlan& plan, const glm::dvec3* positions, const glm::dvec3* cornerNormals,
             PoseScratch& s, glm::dvec4* points);

/// A plan and its rest pose.
struct LocalBuild {
    LocalPlan plan;
    MeshTopology topology;
    PatchTable table;
    G1BuildReport report;
};
Result<LocalBuild> buildLocal(const TriangleMesh& mesh, const G1Options& options);

/// buildG1Patches for G1Construction::Local: the plan of `mesh`, posed at its own positions.
Result<PatchTable> buildLocalPatches(const TriangleMesh& mesh, const G1Options& options, G1BuildReport* report);

/// The patch table of a plan: GregoryTriangle patches, indices, edges; control points zero.
PatchTable localTable(const LocalPlan& plan);

} // namespace quintess::g1
