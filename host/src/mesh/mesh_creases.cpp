// Crease edges by dihedral angle, creases implied by split file normals, and vertex-fan sectors.
#include <cassert>
#include <cmath>
#include <numbers>

#include "quintess/mesh_normals.h"
#include "quintess/mesh_topology.h"

namespace quintess {
namespace {

// A corner not yet given a sector (every referenced vertex's fan gives all its corners one).
constexpr uint32_t kNoSector = UINT32_MAX;

glm::dvec3 faceNormal(const TriangleMesh& mesh, uint32_t t) {
    const auto& tri = mesh.triangles[t];
    const glm::dvec3 a = mesh.positions[tri[0]];
    return glm::normalize(glm::cross(mesh.positions[tri[1]] - a, mesh.positions[tri[2]] - a));
}

// Angle between unit vectors, accurate near 0 and pi (acos is not).
double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

} // namespace

std::vector<uint8_t> markCreaseEdges(const TriangleMesh& mesh, const MeshTopology& topo,
                                     double creaseAngleDegrees) {
    std::vector<uint8_t> crease(topo.twin.size(), 0);
    if (creaseAngleDegrees < 0) return crease;
    const double threshold = creaseAngleDegrees * std::numbers::pi / 180.0;
    for (uint32_t h = 0; h < topo.twin.size(); ++h) {
        const uint32_t g = topo.twin[h];
        if (g == kNoHalfedge || g < h) continue;
        const bool isCrease = angleBetween(faceNormal(mesh, h / 3), faceNormal(mesh, g / 3)) > threshold;
        crease[h] = crease[g] = isCrease;
    }
    return crease;
}

void markFileNormalCreases(const TriangleMesh& mesh, const MeshTopology& topo, std::vector<uint8_t>& creases,
                           double toleranceRadians) {
    assert(mesh.cornerNormals.size() == 3 * mesh.triangles.size());
    if (creases.empty()) creases.assign(topo.twin.size(), 0);
    for (uint32_t h = 0; h < topo.twin.size(); ++h) {
        const uint32_t g = topo.twin[h];
        if (g == kNoHalfedge || g < h) continue;
        // h runs a -> b in its triangle, g runs b -> a: corner h is a, next(h) is b, and so on.
        const bool differs =
            angleBetween(mesh.cornerNormals[h], mesh.cornerNormals[MeshTopology::next(g)]) > toleranceRadians ||
            angleBetween(mesh.cornerNormals[MeshTopology::next(h)], mesh.cornerNormals[g]) > toleranceRadians;
        if (differs) creases[h] = creases[g] = 1;
    }
}

void markSmoothingGroupCreases(const TriangleMesh& mesh, const MeshTopology& topo, std::vector<uint8_t>& creases) {
    if (creases.empty()) creases.assign(topo.twin.size(), 0);
    if (mesh.smoothingGroups.size() != mesh.triangles.size()) return;
    for (uint32_t h = 0; h < topo.twin.size(); ++h) {
        const uint32_t g = topo.twin[h];
        if (g != kNoHalfedge && mesh.smoothingGroups[h / 3] != mesh.smoothingGroups[g / 3]) creases[h] = 1;
    }
}

std::vector<uint8_t> markCreases(const TriangleMesh& mesh, const MeshTopology& topo, double creaseAngleDegrees,
                                 NormalMode mode) {
    std::vector<uint8_t> creases = markCreaseEdges(mesh, topo, creaseAngleDegrees);
    if (mode != NormalMode::File && mode != NormalMode::Auto) return creases;
    if (mesh.cornerNormals.size() == 3 * mesh.triangles.size() && !mesh.triangles.empty())
        markFileNormalCreases(mesh, topo, creases);
    markSmoothingGroupCreases(mesh, topo, creases);
    return creases;
}

std::vector<uint32_t> computeCornerSectors(const TriangleMesh& mesh, const MeshTopology& topo,
                                           const std::vector<uint8_t>& creases, uint32_t* sectorCount) {
    assert(creases.empty() || creases.size() == topo.twin.size());
    const auto isCrease = [&](uint32_t h) { return !creases.empty() && creases[h]; };
    std::vector<uint32_t> sector(topo.twin.size(), kNoSector);
    uint32_t count = 0;
    for (uint32_t v = 0; v < mesh.positions.size(); ++v) {
        uint32_t start = topo.vertexHalfedge[v];
        if (start == kNoHalfedge) continue;
        if (!topo.isBoundaryVertex[v]) {
            // Begin right after a crease so that every sector is one contiguous run of the walk.
            uint32_t h = start;
            do {
                if (isCrease(MeshTopology::prev(h))) {
                    start = topo.nextAroundOrigin(h);
                    break;
                }
                h = topo.nextAroundOrigin(h);
            } while (h != start);
        }
        uint32_t h = start;
        uint32_t id = count++;
        while (true) {
            sector[h] = id;
            const uint32_t n = topo.nextAroundOrigin(h);
            if (n == kNoHalfedge || n == start) break;
            if (isCrease(MeshTopology::prev(h))) id = count++;
            h = n;
        }
    }
    if (sectorCount) *sectorCount = count;
    return sector;
}

} // namespace quintess
