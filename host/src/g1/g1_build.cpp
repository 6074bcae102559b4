// buildG1Patches: the stages of the G1 quintic construction (Jiang, section 3, as reworked in
// shared/MATH.md), in order:
//   1. topology, crease edges, corner normals                    (host/src/mesh)
//      made fold-free: no triangle faces away from its corners    (g1_unfold.cpp)
//      one normal at crease vertices whose sectors cannot hold a fan (g1_kinks.cpp)
//   2. tangent points and X vertices                             (g1_tangents.cpp)
//   3. default control points: elevated cubic (PN-like) patches  (g1_defaults.cpp)
//   4. scalar functions nu, mu, lambda per interior edge         (g1_scalars.cpp)
//   5. the G1 equations alpha = 1..3+d                           (g1_equations.cpp)
//   6. one constrained least-squares solve for the inner points  (g1_solve.cpp),
//      in parts for big meshes                                   (g1_parts.cpp)
// and fills the patch table: shared control points (boundary curves stored once), adjacency and
// the source data `quintess check` needs.
#include <cmath>
#include <cstdio>
#include <string>

#include "g1_internal.h"

namespace quintess {

using namespace g1;

namespace {
// Largest relative G1 equation residual the builder accepts (the check's G1 angle is then
// about 1e-10 rad or less).
constexpr double kMaxResidual = 1e-9;
} // namespace

Result<PatchTable> buildG1Patches(const TriangleMesh& mesh, const G1Options& options,
                                  G1BuildReport* report) {
    Result<MeshTopology> topoResult = buildTopology(mesh);
    if (!topoResult) return topoResult.error();
    const MeshTopology& topo = *topoResult;
    const std::vector<uint8_t> creases = markCreaseEdges(mesh, topo, options.creaseAngleDegrees);
    Result<std::vector<glm::dvec3>> normalsResult =
        computeCornerNormals(mesh, topo, options.normals, creases);
    if (!normalsResult) return normalsResult.error();
    std::vector<glm::dvec3>& normals = *normalsResult;
    NormalMode resolved = options.normals;
    if (resolved == NormalMode::Auto) resolved = mesh.cornerNormals.empty() ? NormalMode::Angle : NormalMode::File;
    const bool estimated = resolved != NormalMode::File;
    // estimated normals of fans folded over themselves stay as they are (reported)
    std::vector<uint32_t> folded;
    const Result<uint32_t> tilted =
        unfoldCornerNormals(mesh, topo, creases, estimated, normals, estimated ? &folded : nullptr);
    if (!tilted) return tilted.error();
    const uint32_t kinks = estimated ? mergeKinkedCreaseSectors(mesh, topo, normals) : 0u;

    if (options.progress) options.progress("tangents", 0.0);
    const Layout layout = makeLayout(mesh, topo);
    // the Fitted length rule's reference: sphere-exact normals, for normals estimated otherwise
    const bool fitted = options.tangentLengths == TangentLengths::Fitted ||
                        (options.tangentLengths == TangentLengths::Auto && resolved != NormalMode::File &&
                         resolved != NormalMode::Sphere);
    std::vector<glm::dvec3> referenceNormals;
    if (fitted) {
        Result<std::vector<glm::dvec3>> reference = computeCornerNormals(mesh, topo, NormalMode::Sphere, creases);
        if (!reference) return reference.error();
        referenceNormals = std::move(*reference);
    }
    const Tangents tangents = computeTangents(mesh, topo, layout, normals, referenceNormals, creases, options);
    std::vector<glm::dvec3> points = defaultPoints(mesh, topo, layout, tangents);

    Result<ScalarResult> scalars = computeScalars(mesh, topo, layout, creases, tangents, points);
    if (!scalars) return scalars.error();

    SolveInput in;
    in.mesh = &mesh;
    in.topo = &topo;
    in.layout = &layout;
    std::vector<Equation> equations;
    in.isUnknown.assign(layout.pointCount(), 0);
    for (uint32_t t = 0; t < layout.faceCount; ++t)
        for (int s = 0; s < 6; ++s) in.isUnknown[layout.faceBase(t) + s] = 1;
    for (uint32_t e = 0; e < layout.edgeCount; ++e) {
        const EdgeScalars& s = scalars->edges[e];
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
    // normals of the unknown points: the patch's corner normals blended at the point's
    // barycentric position (edge middle points: from the canonical half-edge's patch)
    in.pointNormal.assign(layout.pointCount(), glm::dvec3(0.0));
    in.pullMultiplicity.assign(layout.pointCount(), 0.0);
    for (uint32_t t = 0; t < layout.faceCount; ++t)
        for (const Bary& b : patchBary()) {
            const uint32_t g = layout.patchPoint(mesh, t, b.n[0], b.n[1], b.n[2]);
            if (!in.isUnknown[g]) continue;
            in.pullMultiplicity[g] += 1.0;
            in.pointNormal[g] += double(b.n[0]) * normals[3 * t] + double(b.n[1]) * normals[3 * t + 1] +
                                 double(b.n[2]) * normals[3 * t + 2];
        }
    for (glm::dvec3& nrm : in.pointNormal)
        if (glm::length(nrm) > 0.0) nrm = glm::normalize(nrm);
    SolveOutput solved = solveG1(in, points, options);
    if (!(solved.residual <= kMaxResidual)) {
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

    PatchTable table;
    table.type = PatchType::QuinticTriangle;
    table.controlPoints.resize(layout.pointCount());
    for (size_t i = 0; i < solved.points.size(); ++i)
        table.controlPoints[i] = glm::dvec4(solved.points[i], 1.0);
    const auto& bary = patchBary();
    table.controlIndices.resize(size_t(layout.faceCount) * 21);
    table.edges.resize(size_t(layout.faceCount) * 3);
    table.source.points = mesh.positions;
    table.source.cornerNormals = normals;
    table.source.cornerVertices.resize(size_t(layout.faceCount) * 3);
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
            local[l] = solved.points[g];
            const glm::dvec3 flat = (double(b.n[0]) * c[0] + double(b.n[1]) * c[1] + double(b.n[2]) * c[2]) / 5.0;
            const double excursion = glm::length(local[l] - flat) / longest;
            if (excursion > maxExcursion) maxExcursion = excursion, maxExcursionPatch = t;
            maxCorrection = std::max(maxCorrection, glm::length(local[l] - points[g]) / longest);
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
    if (report) {
        report->unknowns = 0;
        for (uint8_t u : in.isUnknown) report->unknowns += u;
        report->equations = uint32_t(equations.size());
        report->xVertices = tangents.xCount;
        report->tiltedNormals = *tilted;
        report->foldedVertices = uint32_t(folded.size());
        report->firstFoldedVertex = folded.empty() ? 0u : folded.front();
        report->spreadFans = tangents.spreadFans;
        report->creaseKinks = kinks;
        report->quadraticEdges = scalars->quadraticEdges;
        report->iterations = solved.iterations;
        report->solveParts = solved.parts;
        report->g1Residual = solved.residual;
        report->maxExcursion = maxExcursion;
        report->maxExcursionPatch = maxExcursionPatch;
        report->maxCorrection = maxCorrection;
        report->thinPlateEnergy = energy;
    }
    return table;
}

} // namespace quintess
