// buildG1Patches: the stages of the G1 quintic construction (Jiang, "The lowest degree of G1
// interpolation over 3D triangulation", section 3, with the changes docs/CONCEPTS.md and
// docs/PAPERS.md describe), in order:
//   1. topology, crease edges, corner normals                    (host/src/mesh)
//      made fold-free: no triangle faces away from its corners    (mesh/mesh_unfold.cpp)
//      one normal at crease vertices whose sectors cannot hold a fan (g1_kinks.cpp)
//   2. tangent points and X vertices                             (g1_tangents.cpp)
//   3. default control points: elevated cubic (PN-like) patches  (g1_defaults.cpp)
//   4. scalar functions nu, mu, lambda per interior edge         (g1_scalars.cpp)
//   5. the G1 equations alpha = 1..3+d                           (g1_equations.cpp)
//   6. one constrained least-squares solve for the inner points  (g1_solve.cpp, g1_kkt.cpp),
//      in parts for big meshes                                   (g1_parts.cpp)
// and fills the patch table: shared control points (boundary curves stored once), adjacency and
// the source data `quintess check` needs.
#include <cmath>
#include <cstdio>
#include <string>

#include "g1_internal.h"
#include "g1_local.h"
#include "quintess/patch_attributes.h"

namespace quintess {

using namespace g1;

namespace {
// Largest relative G1 equation residual the builder accepts (the check's G1 angle is then
// about 1e-10 rad or less).
constexpr double kMaxResidual = 1e-9;

// Stage 1's corner normals, and what was done to them.
struct CornerNormals {
    std::vector<glm::dvec3> normals;    ///< per corner
    NormalMode resolved = NormalMode::Auto;  ///< the mode options.normals stands for
    uint32_t tilted = 0;                ///< sectors tilted to be fold-free
    std::vector<uint32_t> folded;       ///< vertices whose fans fold over themselves
    uint32_t kinks = 0;                 ///< kinked crease vertices given one normal
};

Result<CornerNormals> foldFreeCornerNormals(const TriangleMesh& mesh, const MeshTopology& topo,
                                            const std::vector<uint8_t>& creases, const G1Options& options) {
    Result<std::vector<glm::dvec3>> computed = computeCornerNormals(mesh, topo, options.normals, creases);
    if (!computed) return computed.error();
    CornerNormals out;
    out.normals = std::move(*computed);
    out.resolved = options.normals;
    if (out.resolved == NormalMode::Auto)
        out.resolved = mesh.cornerNormals.empty() ? NormalMode::Angle : NormalMode::File;
    const bool estimated = out.resolved != NormalMode::File;
    // estimated normals of fans folded over themselves stay as they are (reported)
    const Result<uint32_t> tilted = unfoldCornerNormals(mesh, topo, creases, estimated, out.normals,
                                                        estimated ? &out.folded : nullptr);
    if (!tilted) return tilted.error();
    out.tilted = *tilted;
    out.kinks = estimated ? mergeKinkedCreaseSectors(mesh, topo, out.normals) : 0u;
    return out;
}

// The Fitted length rule's reference: sphere-exact normals, for normals estimated otherwise;
// empty for the Arc rule.
Result<std::vector<glm::dvec3>> referenceNormals(const TriangleMesh& mesh, const MeshTopology& topo,
                                                 const std::vector<uint8_t>& creases,
                                                 const G1Options& options, NormalMode resolved) {
    const bool fitted = options.tangentLengths == TangentLengths::Fitted ||
                        (options.tangentLengths == TangentLengths::Auto && resolved != NormalMode::File &&
                         resolved != NormalMode::Sphere);
    if (!fitted) return std::vector<glm::dvec3>{};
    return computeCornerNormals(mesh, topo, NormalMode::Sphere, creases);
}

} // namespace

namespace g1 {

SolveInput solveInput(const TriangleMesh& mesh, const MeshTopology& topo, const Layout& layout,
                      const std::vector<EdgeScalars>& scalars, std::vector<Equation>& equations) {
    SolveInput in;
    in.mesh = &mesh;
    in.topo = &topo;
    in.layout = &layout;
    in.isUnknown.assign(layout.pointCount(), 0);
    for (uint32_t t = 0; t < layout.faceCount; ++t)
        for (int s = 0; s < 6; ++s) in.isUnknown[layout.faceBase(t) + s] = 1;
    for (uint32_t e = 0; e < layout.edgeCount; ++e) {
        const EdgeScalars& s = scalars[e];
        if (s.degree == 0) continue;
        in.isUnknown[layout.edgeBase(e) + 1] = 1;
        in.isUnknown[layout.edgeBase(e) + 2] = 1;
        edgeEquations(edgeFrame(mesh, layout, topo, e), s, equations);
        const uint32_t h = layout.canonical[e];
        const double len = glm::length(mesh.positions[halfedgeTarget(mesh, h)] -
                                       mesh.positions[halfedgeOrigin(mesh, h)]);
        in.rowScale.resize(equations.size(), len);
    }
    in.equations = &equations;
    return in;
}

} // namespace g1

namespace {

Error unsatisfied(const TriangleMesh& mesh, const Layout& layout, const std::vector<Equation>& equations,
                  const SolveOutput& solved) {
    const Equation& worst = equations[solved.worstEquation];
    const uint32_t h = layout.canonical[worst.edge];
    char residual[32];  // %.2e: std::to_string printed residuals of 1e-8 as "0.000000"
    std::snprintf(residual, sizeof residual, "%.2e", solved.residual);
    return Error{"G1 construction: the G1 equations of the edge between vertices " +
                 std::to_string(halfedgeOrigin(mesh, h)) + " and " +
                 std::to_string(halfedgeTarget(mesh, h)) + " could not be satisfied (relative " +
                 "residual " + residual + " after " + std::to_string(solved.iterations) +
                 " iterations, 1e-09 needed)"};
}

} // namespace

namespace g1 {

PatchTable patchTable(const TriangleMesh& mesh, const MeshTopology& topo, const Layout& layout,
                      const std::vector<uint8_t>& creases, const std::vector<glm::dvec3>& normals,
                      const std::vector<glm::dvec3>& solved, const std::vector<glm::dvec3>& defaults,
                      G1BuildReport& measured) {
    PatchTable table;
    table.type = PatchType::QuinticTriangle;
    table.controlPoints.resize(layout.pointCount());
    for (size_t i = 0; i < solved.size(); ++i) table.controlPoints[i] = glm::dvec4(solved[i], 1.0);
    const auto& bary = patchBary();
    table.controlIndices.resize(size_t(layout.faceCount) * 21);
    table.edges.resize(size_t(layout.faceCount) * 3);
    table.source.points = mesh.positions;
    table.source.cornerNormals = normals;
    table.source.cornerVertices.resize(size_t(layout.faceCount) * 3);
    table.attributes = patchAttributes(mesh);
    double maxCorrection = 0.0, maxExcursion = 0.0, energy = 0.0;
    uint32_t maxExcursionPatch = 0;
    for (uint32_t t = 0; t < layout.faceCount; ++t) {
        const auto& tri = mesh.triangles[t];
        const glm::dvec3 c[3] = {mesh.positions[tri[0]], mesh.positions[tri[1]],
                                 mesh.positions[tri[2]]};
        const double longest = std::max({glm::length(c[1] - c[0]), glm::length(c[2] - c[1]),
                                         glm::length(c[0] - c[2])});
        const std::array<double, 441> K = thinPlateMatrix(c[0], c[1], c[2]);
        glm::dvec3 local[21];
        for (int l = 0; l < 21; ++l) {
            const Bary& b = bary[l];
            const uint32_t g = layout.patchPoint(mesh, t, b.n[0], b.n[1], b.n[2]);
            table.controlIndices[size_t(t) * 21 + l] = g;
            local[l] = solved[g];
            const glm::dvec3 flat = (double(b.n[0]) * c[0] + double(b.n[1]) * c[1] + double(b.n[2]) * c[2]) / 5.0;
            const double excursion = glm::length(local[l] - flat) / longest;
            if (excursion > maxExcursion) maxExcursion = excursion, maxExcursionPatch = t;
            maxCorrection = std::max(maxCorrection, glm::length(local[l] - defaults[g]) / longest);
        }
        for (int a = 0; a < 21; ++a)
            for (int b = 0; b < 21; ++b) energy += K[a * 21 + b] * glm::dot(local[a], local[b]);
        for (int e = 0; e < 3; ++e) {
            const uint32_t h = 3 * t + e, tw = topo.twin[h];
            PatchEdge& pe = table.edges[size_t(h)];
            if (tw == kNoHalfedge) continue;
            pe.neighbourPatch = tw / 3;
            pe.neighbourEdge = tw % 3;
            pe.flags = creases[h] ? kEdgeCrease : 0u;
        }
        for (int k = 0; k < 3; ++k) table.source.cornerVertices[size_t(t) * 3 + k] = tri[k];
    }
    measured.maxExcursion = maxExcursion;
    measured.maxExcursionPatch = maxExcursionPatch;
    measured.maxCorrection = maxCorrection;
    measured.thinPlateEnergy = energy;
    return table;
}

} // namespace g1

Result<TangentLengths> parseTangentLengths(std::string_view name) {
    if (name == "auto") return TangentLengths::Auto;
    if (name == "arc") return TangentLengths::Arc;
    if (name == "fitted") return TangentLengths::Fitted;
    return Error{"unknown tangent length rule '" + std::string(name) + "' (expected auto, arc or fitted)"};
}

Result<G1Construction> parseG1Construction(std::string_view name) {
    if (name == "global") return G1Construction::Global;
    if (name == "local") return G1Construction::Local;
    return Error{"unknown construction '" + std::string(name) + "' (expected global or local)"};
}

const char* g1ConstructionName(G1Construction construction) {
    return construction == G1Construction::Local ? "local" : "global";
}

Result<PatchTable> buildG1Patches(const TriangleMesh& mesh, const G1Options& options,
                                  G1BuildReport* report) {
    if (options.construction == G1Construction::Local) return buildLocalPatches(mesh, options, report);
    Result<MeshTopology> topoResult = buildTopology(mesh);
    if (!topoResult) return topoResult.error();
    const MeshTopology& topo = *topoResult;
    const std::vector<uint8_t> creases = markCreases(mesh, topo, options.creaseAngleDegrees, options.normals);
    Result<CornerNormals> normals = foldFreeCornerNormals(mesh, topo, creases, options);
    if (!normals) return normals.error();

    if (options.progress) options.progress("tangents", 0.0);
    const Layout layout = makeLayout(mesh, topo);
    const Result<std::vector<glm::dvec3>> reference = referenceNormals(mesh, topo, creases, options, normals->resolved);
    if (!reference) return reference.error();
    const Tangents tangents = computeTangents(mesh, topo, layout, normals->normals, *reference, creases, options);
    const std::vector<glm::dvec3> defaults = defaultPoints(mesh, topo, layout, tangents);

    Result<ScalarResult> scalars = computeScalars(mesh, topo, layout, creases, tangents, defaults);
    if (!scalars) return scalars.error();
    std::vector<Equation> equations;
    const SolveInput in = solveInput(mesh, topo, layout, scalars->edges, equations);
    const SolveOutput solved = solveG1(in, defaults, options);
    if (!(solved.residual <= kMaxResidual)) return unsatisfied(mesh, layout, equations, solved);

    G1BuildReport built;
    PatchTable table = patchTable(mesh, topo, layout, creases, normals->normals, solved.points, defaults, built);
    for (uint8_t u : in.isUnknown) built.unknowns += u;
    built.equations = uint32_t(equations.size());
    built.xVertices = tangents.xCount;
    built.tiltedNormals = normals->tilted;
    built.foldedVertices = uint32_t(normals->folded.size());
    built.firstFoldedVertex = normals->folded.empty() ? 0u : normals->folded.front();
    built.spreadFans = tangents.spreadFans;
    built.creaseKinks = normals->kinks;
    built.quadraticEdges = scalars->quadraticEdges;
    built.iterations = solved.iterations;
    built.solveParts = solved.parts;
    built.g1Residual = solved.residual;
    if (report) *report = built;
    return table;
}

} // namespace quintess
