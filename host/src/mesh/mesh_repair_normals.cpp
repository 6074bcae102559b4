// File normal repairs: zero-length or non-finite normals replaced, and normals that would fold a
// patch corner (a triangle of the vertex's sector facing more than 88 deg away) tilted as the
// G1 builder tilts estimated ones (mesh_unfold.cpp). Sectors are those of the file's own hard
// edges (split normals): the builder's sectors refine them (dihedral creases, smoothing groups),
// and a refined sector's normal is then the same tilted normal, which all its triangles face.
#include <cmath>
#include <cstdio>
#include <string>

#include "mesh_describe.h"
#include "mesh_repair_stages.h"
#include "mesh_unfold.h"
#include "quintess/mesh_topology.h"
#include "quintess/mesh_normals.h"

namespace quintess::mesh {
namespace {

// File normals that agree to this (radians) are one normal.
constexpr double kSameNormal = 1e-6;

bool isBadNormal(const glm::dvec3& n) {
    const double len = glm::length(n);
    return !std::isfinite(len) || !(len > 1e-30);
}

double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// The angle-weighted normal of a vertex from all its corners (`corners` of one vertex).
glm::dvec3 estimatedNormal(const TriangleMesh& mesh, const std::vector<uint32_t>& corners) {
    glm::dvec3 sum(0.0);
    for (uint32_t c : corners) {
        const auto& tri = mesh.triangles[c / 3];
        const glm::dvec3 p = mesh.positions[tri[c % 3]];
        const glm::dvec3 e1 = mesh.positions[tri[(c % 3 + 1) % 3]] - p, e2 = mesh.positions[tri[(c % 3 + 2) % 3]] - p;
        const glm::dvec3 cross = glm::cross(e1, e2);
        if (glm::length(cross) > 0) sum += std::atan2(glm::length(cross), glm::dot(e1, e2)) * glm::normalize(cross);
    }
    return glm::length(sum) > 0 ? glm::normalize(sum) : glm::dvec3(0, 0, 1);
}

// Every bad normal at a vertex takes the one normal its other corners agree on, or the
// vertex's angle-weighted normal.
void replaceBadNormals(TriangleMesh& mesh, RepairReport& report) {
    std::vector<std::vector<uint32_t>> cornersAt(mesh.positions.size());
    bool anyBad = false;
    for (uint32_t c = 0; c < mesh.cornerNormals.size(); ++c) {
        cornersAt[mesh.triangles[c / 3][c % 3]].push_back(c);
        anyBad |= isBadNormal(mesh.cornerNormals[c]);
    }
    if (!anyBad) return;
    for (uint32_t v = 0; v < cornersAt.size(); ++v) {
        const std::vector<uint32_t>& corners = cornersAt[v];
        uint32_t firstBad = UINT32_MAX, firstGood = UINT32_MAX;
        bool agree = true;
        for (uint32_t c : corners) {
            const glm::dvec3& n = mesh.cornerNormals[c];
            if (isBadNormal(n)) {
                firstBad = std::min(firstBad, c);
            } else if (firstGood == UINT32_MAX) {
                firstGood = c;
            } else {
                agree &= angleBetween(n, mesh.cornerNormals[firstGood]) <= kSameNormal;
            }
        }
        if (firstBad == UINT32_MAX) continue;
        const bool fromOthers = firstGood != UINT32_MAX && agree;
        const glm::dvec3 replacement = fromOthers ? mesh.cornerNormals[firstGood] : estimatedNormal(mesh, corners);
        const bool finite = std::isfinite(glm::length(mesh.cornerNormals[firstBad]));
        for (uint32_t c : corners)
            if (isBadNormal(mesh.cornerNormals[c])) mesh.cornerNormals[c] = replacement;
        ++report.replacedNormals;
        report.warnings.push_back(meshPrefix(mesh) + "vertex " + std::to_string(v) + ": " +
                                  (finite ? "zero-length" : "non-finite") + " file normal (at " +
                                  describeTriangle(mesh, firstBad / 3) + ") replaced by " +
                                  (fromOthers ? "the normal of its other corners" : "the estimated (angle-weighted) normal"));
    }
}

glm::dvec3 faceNormal(const TriangleMesh& mesh, uint32_t corner) {
    const auto& tri = mesh.triangles[corner / 3];
    return glm::normalize(glm::cross(mesh.positions[tri[1]] - mesh.positions[tri[0]], mesh.positions[tri[2]] - mesh.positions[tri[0]]));
}

// A sector whose triangles face no common direction: its corners (in fan order) in runs that
// each have one (greedily, the mean face normal within 80 deg of every face of the run), each run
// given that normal. The runs' different normals make creases between them (split normals).
uint32_t splitFoldedSector(TriangleMesh& mesh, const MeshTopology& topo, const std::vector<uint32_t>& sector, uint32_t s,
                           uint32_t v) {
    const double kRunFacing = std::sin(10.0 * M_PI / 180.0);
    std::vector<uint32_t> fan;
    uint32_t h = topo.vertexHalfedge[v];
    do {
        if (sector[h] == s) fan.push_back(h);
        h = topo.nextAroundOrigin(h);
    } while (h != kNoHalfedge && h != topo.vertexHalfedge[v]);
    std::vector<std::vector<uint32_t>> runs;
    glm::dvec3 sum(0.0);
    for (uint32_t c : fan) {
        const glm::dvec3 f = faceNormal(mesh, c);
        bool fits = !runs.empty();
        if (fits) {
            const glm::dvec3 n = glm::normalize(sum + f);
            fits = glm::dot(f, n) >= kRunFacing;
            for (uint32_t r : runs.back()) fits = fits && glm::dot(faceNormal(mesh, r), n) >= kRunFacing;
        }
        if (!fits) {
            runs.emplace_back();
            sum = glm::dvec3(0.0);
        }
        runs.back().push_back(c);
        sum += f;
    }
    for (const auto& run : runs) {
        glm::dvec3 n(0.0);
        for (uint32_t c : run) n += faceNormal(mesh, c);
        for (uint32_t c : run) mesh.cornerNormals[c] = glm::normalize(n);
    }
    return uint32_t(runs.size());
}

// The tilt accepts normals within 1e-6 of its last target, 2 deg, where the builder's check
// has no tolerance: such a sector's normal is turned on towards its worst triangle.
bool nudge(const TriangleMesh& mesh, const std::vector<uint32_t>& corners, glm::dvec3& n) {
    for (int step = 0; step < 64; ++step) {
        uint32_t worst = corners[0];
        double facing = HUGE_VAL;
        for (uint32_t c : corners)
            if (const double f = glm::dot(faceNormal(mesh, c), n); f < facing) facing = f, worst = c;
        if (facing >= kFoldFacing * (1.0 + 1e-9)) return true;
        if (facing < kFoldFacing * (1.0 - 1e-5)) return false;
        n = glm::normalize(n + 1e-5 * faceNormal(mesh, worst));
    }
    return false;
}

// Sectors that still fold after the tilt: nudged when just short of the builder's limit, else
// (fans folded over themselves) split.
void splitFoldedSectors(TriangleMesh& mesh, const MeshTopology& topo, const std::vector<uint8_t>& creases,
                        const std::vector<glm::dvec3>& normals, RepairReport& report) {
    uint32_t sectorCount = 0;
    const std::vector<uint32_t> sector = computeCornerSectors(mesh, topo, creases, &sectorCount);
    std::vector<std::vector<uint32_t>> cornersOf(sectorCount);
    for (uint32_t c = 0; c < sector.size(); ++c) cornersOf[sector[c]].push_back(c);
    for (uint32_t s = 0; s < sectorCount; ++s) {
        glm::dvec3 n = normals[cornersOf[s][0]];
        if (nudge(mesh, cornersOf[s], n)) {
            for (uint32_t c : cornersOf[s])
                if (n != normals[c]) mesh.cornerNormals[c] = n;
            continue;
        }
        const uint32_t v = mesh.triangles[cornersOf[s][0] / 3][cornersOf[s][0] % 3];
        const uint32_t runs = splitFoldedSector(mesh, topo, sector, s, v);
        ++report.creasedFans;
        report.warnings.push_back(meshPrefix(mesh) + "vertex " + std::to_string(v) +
                                  ": its fan folds over itself (no normal is within 88 deg of all its triangles): its "
                                  "file normals are split into " + std::to_string(runs) + " sectors with creases between");
    }
}

} // namespace

Status repairFileNormals(TriangleMesh& mesh, const MeshTopology& topo, RepairReport& report) {
    if (mesh.cornerNormals.empty()) return {};
    replaceBadNormals(mesh, report);
    std::vector<uint8_t> creases;
    markFileNormalCreases(mesh, topo, creases);
    Result<std::vector<glm::dvec3>> sectorNormals = computeCornerNormals(mesh, topo, NormalMode::File, creases);
    if (!sectorNormals) return sectorNormals.error();
    std::vector<glm::dvec3> tilted = *sectorNormals;
    std::vector<uint32_t> folded;  // fans no normal works for: left to the builder's error
    Result<uint32_t> count = unfoldCornerNormals(mesh, topo, creases, true, tilted, &folded);
    if (!count) return count.error();
    if (*count == 0 && folded.empty()) return {};
    std::vector<double> tilt(mesh.positions.size(), -1.0);
    for (uint32_t c = 0; c < tilted.size(); ++c) {
        if (tilted[c] == (*sectorNormals)[c]) continue;
        const uint32_t v = mesh.triangles[c / 3][c % 3];
        tilt[v] = std::max(tilt[v], angleBetween(tilted[c], (*sectorNormals)[c]));
        mesh.cornerNormals[c] = tilted[c];
    }
    for (uint32_t v = 0; v < tilt.size(); ++v) {
        if (tilt[v] < 0) continue;
        char degrees[32];
        std::snprintf(degrees, sizeof degrees, "%.1f", tilt[v] * 180.0 / M_PI);
        ++report.tiltedNormals;
        report.warnings.push_back(meshPrefix(mesh) + "vertex " + std::to_string(v) + ": file normal tilted by " + degrees +
                                  " deg so that no triangle around it faces more than 88 deg away (its patch corner "
                                  "would fold over)");
    }
    splitFoldedSectors(mesh, topo, creases, tilted, report);
    return {};
}

} // namespace quintess::mesh
