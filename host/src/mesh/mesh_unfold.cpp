// Fold-free corner normals: every triangle of a sector must face the sector's normal.
//
// A patch corner's tangent vectors are the triangle's two edges projected onto the corner's
// tangent plane, so the patch normal there is cross(du, dv) ~ ((b - a) x (c - a)) . n n: it is the
// interpolated normal only when the triangle's own normal f has f . n > 0. Where it does not
// (a triangle that faces away from its vertex's normal, e.g. on the fins and folds of a scan),
// the patch turns over at the corner: the surface is G1 to rounding and still wrong, with the
// normal flipped (`quintess check` then reports normal and G1 angles of pi).
//
// Estimated normals are estimates, so they are tilted: to a nearby direction (cyclic projection
// onto the caps f . n >= sin(target) of the offending triangles, each step the geodesically
// nearest point of one cap) that every triangle of the sector faces. Normals from the file are
// the user's data and are not changed by the G1 builder: an error names the vertex and the
// triangle (repairMesh tilts them here first, and says so). A sector
// whose triangles face no common direction (a fan folded over itself) keeps its estimate and is
// reported (G1BuildReport::foldedVertices); the tangent rule spreads its directions out around
// that normal (host/src/g1/g1_tangents.cpp), so the patches twist but do not turn over. docs/CONCEPTS.md,
// "Folded fans", has the measurements and what was tried instead.
#include <cmath>
#include <cstdio>
#include <string>

#include "mesh_describe.h"
#include "mesh_unfold.h"
#include "quintess/mesh_normals.h"
#include "quintess/mesh_topology.h"

namespace quintess::mesh {

namespace {
// A sector is tilted when one of its triangles is less than 2 deg from edge-on to its normal
// (or faces away): steep but unfolded fans of coarse meshes stay as they are.
// It is tilted until every triangle faces it by 10 deg if that is possible, else by 5, else by
// 2: tuned for the control points next to the armadillo's folds (docs/CONCEPTS.md).
const double kFoldTrigger = kFoldFacing;
const double kTargets[] = {std::sin(10.0 * M_PI / 180.0), std::sin(5.0 * M_PI / 180.0), kFoldTrigger};
constexpr int kMaxProjections = 200;

double degrees(double cosine) { return std::acos(std::max(-1.0, std::min(1.0, cosine))) * 180.0 / M_PI; }
} // namespace

Result<uint32_t> unfoldCornerNormals(const TriangleMesh& mesh, const MeshTopology& topo,
                                     const std::vector<uint8_t>& creases, bool mayTilt,
                                     std::vector<glm::dvec3>& normals,
                                     std::vector<uint32_t>* foldedVertices) {
    uint32_t sectorCount = 0;
    const std::vector<uint32_t> sector = computeCornerSectors(mesh, topo, creases, &sectorCount);
    std::vector<uint32_t> first(sectorCount, UINT32_MAX);  // a corner of every sector
    std::vector<uint32_t> start(sectorCount + 1, 0), corners(sector.size());
    for (uint32_t c = 0; c < sector.size(); ++c) ++start[sector[c] + 1];
    for (uint32_t s = 0; s < sectorCount; ++s) start[s + 1] += start[s];
    {
        std::vector<uint32_t> fill(start.begin(), start.end() - 1);
        for (uint32_t c = 0; c < sector.size(); ++c) corners[fill[sector[c]]++] = c;
    }
    auto faceNormal = [&](uint32_t corner) {
        const auto& tri = mesh.triangles[corner / 3];
        const glm::dvec3 p0 = mesh.positions[tri[0]], p1 = mesh.positions[tri[1]], p2 = mesh.positions[tri[2]];
        return glm::normalize(glm::cross(p1 - p0, p2 - p0));
    };
    auto where = [&](uint32_t corner, double cosine) {
        char angle[32];
        std::snprintf(angle, sizeof angle, "%.1f", degrees(cosine));
        return "vertex " + std::to_string(mesh.triangles[corner / 3][corner % 3]) + ": the normal of " +
               mesh::describeTriangle(mesh, corner / 3) + " is " + angle + " deg from the vertex normal";
    };
    uint32_t tilted = 0;
    for (uint32_t s = 0; s < sectorCount; ++s) {
        const uint32_t* begin = corners.data() + start[s];
        const uint32_t* end = corners.data() + start[s + 1];
        glm::dvec3 n = normals[*begin];
        auto worst = [&](double& facing) {
            uint32_t w = *begin;
            facing = HUGE_VAL;
            for (const uint32_t* c = begin; c != end; ++c) {
                const double f = glm::dot(faceNormal(*c), n);
                if (f < facing) facing = f, w = *c;
            }
            return w;
        };
        double facing;
        uint32_t w = worst(facing);
        if (facing >= kFoldTrigger) continue;
        if (!mayTilt)
            return Error{mesh::meshPrefix(mesh) + "G1 construction: the file normal of " + where(w, facing) +
                         " (more than 88), so its patch would fold over at that corner; fix the normal or use --normals angle"};
        const double original = facing;
        const uint32_t originalCorner = w;
        const glm::dvec3 estimate = n;
        bool unfolded = false;
        for (const double target : kTargets) {
            n = estimate;
            w = worst(facing);
            for (int it = 0; it < kMaxProjections && facing < target * (1.0 - 1e-9); ++it) {
                // the nearest direction on the cap f . n >= target: rotate n towards f
                const glm::dvec3 f = faceNormal(w);
                const double c = facing;
                const double t = -c + target * std::sqrt((1.0 - c * c) / (1.0 - target * target));
                const glm::dvec3 next = n + (t + 1e-12) * f;
                if (!(glm::length(next) > 1e-12)) break;
                n = glm::normalize(next);
                w = worst(facing);
            }
            if (facing >= target * (1.0 - 1e-6)) {
                unfolded = true;
                break;
            }
        }
        if (!unfolded) {
            if (foldedVertices) {
                foldedVertices->push_back(mesh.triangles[originalCorner / 3][originalCorner % 3]);
                continue;
            }
            return Error{mesh::meshPrefix(mesh) + "G1 construction: at " + where(originalCorner, original) +
                         ", and no normal direction is within 88 deg of all the triangles around it (a fan "
                         "folded over itself)"};
        }
        for (const uint32_t* c = begin; c != end; ++c) normals[*c] = n;
        ++tilted;
    }
    return tilted;
}

} // namespace quintess::mesh
