// Planning the local construction: every discrete decision, made once at the rest pose, so that
// poses differ only continuously (a decision that flipped between two frames would pop).
//
// The decisions are the global construction's (host/src/g1), taken at the rest pose:
//   creases           edges whose dihedral angle exceeds the crease angle, and the file's
//                     hard edges with file or auto normals (markCreases);
//   sectors           crease sectors, merged into one at kinked crease vertices (g1_kinks.cpp);
//   tilts             estimated sector normals tilted so that no triangle faces away
//                     (mesh/mesh_unfold.cpp), kept as a direction in the frame of the untilted normal;
//   frozen ends       tangent directions that are not projections (spread fans, g1_tangents.cpp),
//                     kept as directions in their sector's frame.
// Each pose then recomputes normals, tangents, curves and rows from its own positions
// (g1_local_pose.cpp). X vertices need nothing: no equations couple the edges.
#include <algorithm>
#include <cmath>

#include "g1_local.h"

namespace quintess::g1 {

namespace {

// Directions that differ from the pose rule's by more than this are frozen.
constexpr double kFrozenAngle = 1e-9;

PoseNormals poseNormalsFor(NormalMode mode, const TriangleMesh& mesh) {
    if (mode == NormalMode::Auto) mode = mesh.cornerNormals.empty() ? NormalMode::Angle : NormalMode::File;
    switch (mode) {
    case NormalMode::Area: return PoseNormals::Area;
    case NormalMode::Sphere: return PoseNormals::Sphere;
    case NormalMode::Angle: return PoseNormals::Angle;
    default: return PoseNormals::Given;
    }
}

// Sectors as CSR lists with ascending corners (the same summation order as
// computeCornerNormals).
void fillSectors(LocalPlan& plan, const std::vector<uint32_t>& cornerSector, uint32_t sectorCount) {
    plan.sectorCount = sectorCount;
    plan.cornerSector = cornerSector;
    plan.sectorStart.assign(sectorCount + 1, 0);
    for (uint32_t s : cornerSector) ++plan.sectorStart[s + 1];
    for (uint32_t s = 0; s < sectorCount; ++s) plan.sectorStart[s + 1] += plan.sectorStart[s];
    plan.sectorCorner.resize(cornerSector.size());
    std::vector<uint32_t> fill(plan.sectorStart.begin(), plan.sectorStart.end() - 1);
    for (uint32_t c = 0; c < cornerSector.size(); ++c) plan.sectorCorner[fill[cornerSector[c]]++] = c;
}

// The sector ids after merging the sectors of kinked vertices (all of whose corners the kink
// pass gave one normal), renumbered densely in order of first corner.
std::vector<uint32_t> mergeSectors(const TriangleMesh& mesh, const std::vector<uint32_t>& sector,
                                   const std::vector<uint8_t>& kinked, uint32_t& count) {
    std::vector<uint32_t> merged(sector.size());
    std::vector<uint32_t> vertexSector(mesh.positions.size(), UINT32_MAX), renumber(sector.size(), UINT32_MAX);
    count = 0;
    for (uint32_t c = 0; c < sector.size(); ++c) {
        const uint32_t v = mesh.triangles[c / 3][c % 3];
        uint32_t& id = kinked[v] ? vertexSector[v] : renumber[sector[c]];
        if (id == UINT32_MAX) id = count++;
        merged[c] = id;
    }
    return merged;
}

// Stage 1: creases, the rest pose's corner normals, tilts and kinks; the plan's sectors (crease
// sectors, merged at kinked vertices) and each sector's tilt, the tilted normal in the frame
// (n, x, n x x) of the untilted one. Returns the rest normals (per corner, as computed).
Result<std::vector<glm::dvec3>> planSectors(const TriangleMesh& mesh, const MeshTopology& topo, const G1Options& options,
                                            bool estimated, LocalPlan& plan, PlanDecisions& made) {
    const std::vector<uint8_t>& creases = plan.crease;
    Result<std::vector<glm::dvec3>> restNormals = computeCornerNormals(mesh, topo, options.normals, creases);
    if (!restNormals) return restNormals.error();
    std::vector<glm::dvec3> normals = *restNormals;
    Result<uint32_t> tilted = unfoldCornerNormals(mesh, topo, creases, estimated, normals,
                                                  estimated ? &made.foldedVertices : nullptr);
    if (!tilted) return tilted.error();
    std::vector<uint8_t> kinked(plan.vertexCount, 0);
    if (estimated) {
        const std::vector<glm::dvec3> beforeKinks = normals;
        made.kinkedVertices = mergeKinkedCreaseSectors(mesh, topo, normals);
        for (uint32_t c = 0; c < normals.size(); ++c)
            if (normals[c] != beforeKinks[c]) kinked[mesh.triangles[c / 3][c % 3]] = 1;
    }
    uint32_t creaseSectors = 0, sectorCount = 0;
    const std::vector<uint32_t> sector = computeCornerSectors(mesh, topo, creases, &creaseSectors);
    const std::vector<uint32_t> merged = mergeSectors(mesh, sector, kinked, sectorCount);  // sets sectorCount
    fillSectors(plan, merged, sectorCount);

    const std::vector<glm::dvec3>& untilted = *restNormals;
    plan.sectorTilt.assign(plan.sectorCount, glm::dvec4(0.0));
    for (uint32_t s = 0; s < plan.sectorCount; ++s) {
        const uint32_t h = plan.sectorCorner[plan.sectorStart[s]];
        const uint32_t v = mesh.triangles[h / 3][h % 3];
        if (kinked[v] || normals[h] == untilted[h]) continue;
        const glm::dvec3 n = untilted[h];
        const glm::dvec3 chord = mesh.positions[mesh.triangles[h / 3][(h % 3 + 1) % 3]] - mesh.positions[v];
        glm::dvec3 x = chord - glm::dot(chord, n) * n;
        if (!(glm::length(x) > 1e-300)) continue;
        x = glm::normalize(x);
        const glm::dvec3 y = glm::cross(n, x);
        plan.sectorTilt[s] = glm::dvec4(glm::dot(normals[h], n), glm::dot(normals[h], x), glm::dot(normals[h], y), 1.0);
        ++made.tiltedSectors;
    }
    return restNormals;
}

// Stage 2: the edge ends (their vertices and sectors) and, for the Fitted rule, every vertex's
// corners and whether it is excluded (boundary and crease vertices).
void planEnds(const TriangleMesh& mesh, const MeshTopology& topo, LocalPlan& plan) {
    plan.ends.resize(2 * size_t(plan.edgeCount));
    for (uint32_t e = 0; e < plan.edgeCount; ++e) {
        const uint32_t h = plan.canonical[e], tw = topo.twin[h];
        const bool g1 = tw != kNoHalfedge && !plan.crease[h];
        for (int side = 0; side < 2; ++side) {
            EdgeEnd& end = plan.ends[2 * e + side];
            const uint32_t corner = side == 0 ? h : MeshTopology::next(h);
            const uint32_t twinCorner = tw == kNoHalfedge ? corner : side == 0 ? MeshTopology::next(tw) : tw;
            end.vertex = side == 0 ? halfedgeOrigin(mesh, h) : halfedgeTarget(mesh, h);
            end.other = side == 0 ? halfedgeTarget(mesh, h) : halfedgeOrigin(mesh, h);
            end.sector = plan.cornerSector[corner];
            end.otherSector = plan.cornerSector[twinCorner];
            end.flags = g1 ? kEndG1 : 0u;
        }
    }
    plan.vertexStart.assign(plan.vertexCount + 1, 0);
    plan.vertexExcluded.assign(plan.vertexCount, 0);
    for (uint32_t c = 0; c < 3 * plan.faceCount; ++c) ++plan.vertexStart[plan.triangles[c] + 1];
    for (uint32_t v = 0; v < plan.vertexCount; ++v) plan.vertexStart[v + 1] += plan.vertexStart[v];
    plan.vertexCorner.resize(3 * size_t(plan.faceCount));
    std::vector<uint32_t> fill(plan.vertexStart.begin(), plan.vertexStart.end() - 1);
    for (uint32_t c = 0; c < 3 * plan.faceCount; ++c) plan.vertexCorner[fill[plan.triangles[c]]++] = c;
    for (uint32_t h = 0; h < 3 * plan.faceCount; ++h)
        if (plan.crease[h]) plan.vertexExcluded[halfedgeOrigin(mesh, h)] = plan.vertexExcluded[halfedgeTarget(mesh, h)] = 1;
    for (uint32_t v = 0; v < plan.vertexCount; ++v)
        if (topo.isBoundaryVertex[v]) plan.vertexExcluded[v] = 1;
}

// Stage 3: the frozen ends, where the static tangent rule's rest directions (spread fans) are
// not what a pose computes; with `globalTangents`, also the rest tangents with X snaps.
void planFrozenEnds(const TriangleMesh& mesh, const MeshTopology& topo, const G1Options& options,
                    const std::vector<glm::dvec3>& restNormals, LocalPlan& plan, PlanDecisions& made,
                    Tangents* globalTangents) {
    PoseScratch scratch;
    makeScratch(plan, scratch);
    const glm::dvec3* positions = mesh.positions.data();
    const glm::dvec3* given = plan.normals == PoseNormals::Given ? restNormals.data() : nullptr;
    poseSectors(plan, positions, given, scratch, 0, plan.sectorCount);
    if (plan.fitted) poseVertexFit(plan, positions, scratch, 0, plan.vertexCount);
    poseEnds(plan, positions, scratch, 0, 2 * plan.edgeCount);
    std::vector<glm::dvec3> poseNormals(3 * size_t(plan.faceCount)), reference;
    for (uint32_t c = 0; c < poseNormals.size(); ++c) poseNormals[c] = scratch.sectorNormal[plan.cornerSector[c]];
    if (plan.fitted) {
        reference.resize(poseNormals.size());
        for (uint32_t c = 0; c < reference.size(); ++c) reference[c] = scratch.sectorReference[plan.cornerSector[c]];
    }
    // frozen directions are the spread fans' (snaps to X are replayed per pose instead)
    const Layout layout = makeLayout(mesh, topo);
    G1Options tangentOptions = options;
    tangentOptions.xVertexTolerance = 0.0;
    const Tangents rest = computeTangents(mesh, topo, layout, poseNormals, reference, plan.crease, tangentOptions);
    plan.frozen.assign(plan.ends.size(), glm::dvec2(0.0));
    std::vector<uint8_t> spread(plan.vertexCount, 0);
    for (uint32_t i = 0; i < plan.ends.size(); ++i) {
        const glm::dvec3 want = glm::normalize(rest.atEnd[i]), have = glm::normalize(scratch.tangent[i]);
        if (std::atan2(glm::length(glm::cross(want, have)), glm::dot(want, have)) <= kFrozenAngle) continue;
        EdgeEnd& end = plan.ends[i];
        const glm::dvec3 n = scratch.sectorNormal[end.sector], x = scratch.sectorX[end.sector];
        plan.frozen[i] = glm::dvec2(glm::dot(want, x), glm::dot(want, glm::cross(n, x)));
        end.flags |= kEndFrozen;
        ++made.frozenEnds;
        spread[end.vertex] = 1;
    }
    for (uint8_t s : spread) made.spreadVertices += s;
    if (globalTangents) *globalTangents = computeTangents(mesh, topo, layout, poseNormals, reference, plan.crease, options);
}

} // namespace

Result<LocalPlan> planLocal(const TriangleMesh& mesh, const MeshTopology& topo, const G1Options& options,
                            PlanDecisions* decisions, Tangents* globalTangents) {
    LocalPlan plan;
    PlanDecisions made;
    plan.vertexCount = uint32_t(mesh.positions.size());
    plan.faceCount = uint32_t(mesh.triangles.size());
    plan.normals = poseNormalsFor(options.normals, mesh);
    // Loop normals are estimates too (tilted and merged at kinks as the others); file normals
    // are the user's data
    const NormalMode resolved = options.normals == NormalMode::Auto
                                    ? (mesh.cornerNormals.empty() ? NormalMode::Angle : NormalMode::File)
                                    : options.normals;
    const bool estimated = resolved != NormalMode::File;
    plan.fitted = options.tangentLengths == TangentLengths::Fitted ||
                  (options.tangentLengths == TangentLengths::Auto && estimated && plan.normals != PoseNormals::Sphere);
    plan.triangles.resize(3 * size_t(plan.faceCount));
    for (uint32_t t = 0; t < plan.faceCount; ++t)
        for (int c = 0; c < 3; ++c) plan.triangles[3 * t + c] = mesh.triangles[t][c];
    const Layout layout = makeLayout(mesh, topo);
    plan.edgeCount = layout.edgeCount;
    plan.edgeOf = layout.edgeOf;
    plan.canonical = layout.canonical;
    plan.twin = topo.twin;
    plan.crease = markCreases(mesh, topo, options.creaseAngleDegrees, options.normals);

    Result<std::vector<glm::dvec3>> restNormals = planSectors(mesh, topo, options, estimated, plan, made);
    if (!restNormals) return restNormals.error();
    planEnds(mesh, topo, plan);
    planFrozenEnds(mesh, topo, options, *restNormals, plan, made, globalTangents);
    if (decisions) *decisions = std::move(made);
    return plan;
}

PatchTable localTable(const LocalPlan& plan) {
    PatchTable table;
    table.type = PatchType::GregoryTriangle;
    table.controlPoints.assign(plan.pointCount(), glm::dvec4(0.0, 0.0, 0.0, 1.0));
    table.controlIndices.resize(size_t(plan.faceCount) * 24);
    for (uint32_t t = 0; t < plan.faceCount; ++t) {
        uint32_t* idx = &table.controlIndices[size_t(t) * 24];
        for (uint32_t k = 0; k <= 5; ++k)
            for (uint32_t j = 0; j + k <= 5; ++j) {
                const int n[3] = {int(5 - j - k), int(j), int(k)};
                uint32_t g = UINT32_MAX;
                for (int c = 0; c < 3 && g == UINT32_MAX; ++c)
                    if (n[c] == 5) g = plan.triangles[3 * t + c];
                for (int e = 0; e < 3 && g == UINT32_MAX; ++e)
                    if (n[(e + 2) % 3] == 0) g = plan.edgePoint(3 * t + e, n[(e + 1) % 3]);
                for (int c = 0; c < 3 && g == UINT32_MAX; ++c)
                    if (n[c] == 3) g = plan.rowBase(3 * t + c);          // r1 of the edge leaving c
                for (int e = 0; e < 3 && g == UINT32_MAX; ++e)
                    if (n[(e + 2) % 3] == 1) g = plan.rowBase(3 * t + e) + 1;  // r2 of edge e
                idx[quinticIndex(j, k)] = g;
            }
        for (uint32_t c = 0; c < 3; ++c) idx[21 + c] = plan.rowBase(3 * t + (c + 2) % 3) + 2;  // r3 of the edge arriving
    }
    table.edges.resize(size_t(plan.faceCount) * 3);
    for (uint32_t h = 0; h < 3 * plan.faceCount; ++h) {
        const uint32_t tw = plan.twin[h];
        if (tw == kNoHalfedge) continue;
        table.edges[h] = PatchEdge{tw / 3, tw % 3, plan.crease[h] ? kEdgeCrease : 0u};
    }
    table.source.cornerVertices = plan.triangles;
    return table;
}

} // namespace quintess::g1
