// buildG1Patches with G1Construction::Local: plan at the given pose, then pose it once.
#include <algorithm>

#include "g1_local.h"
#include "quintess/patch_attributes.h"

namespace quintess::g1 {

namespace {

// Largest distance of a control point from its flat position (b_ijk against the triangle at
// (i, j, k) / 5; a twist's second copy against the same point), over the longest edge.
void measureExcursion(const PatchTable& table, const TriangleMesh& mesh, G1BuildReport& report) {
    static constexpr uint32_t kTwistSlot[3] = {quinticIndex(1, 1), quinticIndex(3, 1), quinticIndex(1, 3)};
    for (uint32_t t = 0; t < table.patchCount(); ++t) {
        const auto& tri = mesh.triangles[t];
        const glm::dvec3 c[3] = {mesh.positions[tri[0]], mesh.positions[tri[1]], mesh.positions[tri[2]]};
        const double longest = std::max({glm::length(c[1] - c[0]), glm::length(c[2] - c[1]), glm::length(c[0] - c[2])});
        for (uint32_t l = 0; l < 24; ++l) {
            uint32_t j = 0, k = 0, slot = l < 21 ? l : kTwistSlot[l - 21];
            while (quinticIndex(0, k + 1) <= slot && k < 5) ++k;
            j = slot - quinticIndex(0, k);
            const double w0 = double(5 - j - k), w1 = double(j), w2 = double(k);
            const glm::dvec3 flat = (w0 * c[0] + w1 * c[1] + w2 * c[2]) / 5.0;
            const double excursion = glm::length(glm::dvec3(table.point(t, l)) - flat) / longest;
            if (excursion > report.maxExcursion) report.maxExcursion = excursion, report.maxExcursionPatch = t;
        }
    }
}

} // namespace

Result<LocalBuild> buildLocal(const TriangleMesh& mesh, const G1Options& options) {
    Result<MeshTopology> topo = buildTopology(mesh);
    if (!topo) return topo.error();
    PlanDecisions decisions;
    Result<LocalPlan> plan = planLocal(mesh, *topo, options, &decisions);
    if (!plan) return plan.error();
    PatchTable table = localTable(*plan);
    G1BuildReport buildReport;
    G1BuildReport* report = &buildReport;
    PoseScratch scratch;
    makeScratch(*plan, scratch);
    std::vector<glm::dvec3> given;
    if (plan->normals == PoseNormals::Given) {
        Result<std::vector<glm::dvec3>> normals =
            computeCornerNormals(mesh, *topo, options.normals, plan->crease);
        if (!normals) return normals.error();
        given = std::move(*normals);
    }
    poseAll(*plan, mesh.positions.data(), given.empty() ? nullptr : given.data(), scratch, table.controlPoints.data());
    table.source.points = mesh.positions;
    table.attributes = patchAttributes(mesh);
    table.source.cornerNormals.resize(3 * size_t(plan->faceCount));
    for (uint32_t c = 0; c < table.source.cornerNormals.size(); ++c)
        table.source.cornerNormals[c] = scratch.sectorNormal[plan->cornerSector[c]];
    {
        report->tiltedNormals = decisions.tiltedSectors;
        report->foldedVertices = uint32_t(decisions.foldedVertices.size());
        report->firstFoldedVertex = decisions.foldedVertices.empty() ? 0u : decisions.foldedVertices.front();
        report->spreadFans = decisions.spreadVertices;
        report->creaseKinks = decisions.kinkedVertices;
        report->solveParts = 0;
        measureExcursion(table, mesh, *report);
    }
    return LocalBuild{std::move(*plan), std::move(*topo), std::move(table), buildReport};
}

Result<PatchTable> buildLocalPatches(const TriangleMesh& mesh, const G1Options& options, G1BuildReport* report) {
    Result<LocalBuild> build = buildLocal(mesh, options);
    if (!build) return build.error();
    if (report) *report = build->report;
    return std::move(build->table);
}

} // namespace quintess::g1
