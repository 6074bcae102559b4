// Per-corner normals, split into sectors at creases: file, angle-weighted, area-weighted, Loop,
// sphere-exact.
//
// Angle weighting: G. Thuermer, C. A. Wuethrich, "Computing vertex normals from polygonal
// facets", JGT 3(1), 1998. Area weighting: the sum of the unnormalized face normals (cross
// products), i.e. weights proportional to the triangle areas. Loop: mesh_normals_loop.cpp.
// Sphere: N. Max, "Weights for computing vertex normals from facet normals", JGT 4(2), 1999:
// the cross product of the corner's edges e1, e2 over |e1|^2 |e2|^2, which is exact when the
// vertex and its fan neighbours lie on a common sphere (the G1 tangent rule uses it as a
// curvature-consistent reference, g1_tangents.cpp).
#include <cmath>
#include <string>
#include <utility>

#include "mesh_describe.h"
#include "mesh_normals_loop.h"
#include "quintess/mesh_normals.h"
#include "quintess/mesh_topology.h"

namespace quintess {

namespace {
constexpr std::pair<NormalMode, const char*> kModeNames[] = {
    {NormalMode::Auto, "auto"}, {NormalMode::File, "file"}, {NormalMode::Angle, "angle"},
    {NormalMode::Area, "area"}, {NormalMode::Loop, "loop"}, {NormalMode::Sphere, "sphere"}};
} // namespace

Result<NormalMode> parseNormalMode(std::string_view name) {
    for (const auto& [mode, text] : kModeNames)
        if (name == text) return mode;
    return Error{"unknown normal mode '" + std::string(name) + "' (expected auto, file, angle, area, loop or sphere)"};
}

const char* normalModeName(NormalMode mode) {
    for (const auto& [m, text] : kModeNames)
        if (m == mode) return text;
    return "?";
}

Result<std::vector<glm::dvec3>> computeCornerNormals(const TriangleMesh& mesh, const MeshTopology& topo,
                                                     NormalMode mode, const std::vector<uint8_t>& creases) {
    const size_t cornerCount = 3 * mesh.triangles.size();
    if (topo.twin.size() != cornerCount || topo.vertexHalfedge.size() != mesh.positions.size())
        return Error{mesh::meshPrefix(mesh) + "the topology does not belong to this mesh"};
    if (!creases.empty() && creases.size() != cornerCount)
        return Error{mesh::meshPrefix(mesh) + "crease flags must be given per half-edge (" +
                     std::to_string(cornerCount) + "), got " + std::to_string(creases.size())};
    if (mode == NormalMode::Auto) mode = mesh.cornerNormals.empty() ? NormalMode::Angle : NormalMode::File;
    if (mode == NormalMode::File && mesh.cornerNormals.size() != cornerCount)
        return Error{mesh::meshPrefix(mesh) + "normals from the file were requested, but the file has none "
                                                "(OBJ: vn with v//vn or v/vt/vn corners; PLY: nx ny nz; OFF: NOFF)"};

    uint32_t sectorCount = 0;
    const std::vector<uint32_t> sector = computeCornerSectors(mesh, topo, creases, &sectorCount);
    if (mode == NormalMode::Loop) return mesh::loopCornerNormals(mesh, sector, sectorCount);

    std::vector<glm::dvec3> sum(sectorCount, glm::dvec3(0.0));
    for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        const glm::dvec3 p[3] = {mesh.positions[tri[0]], mesh.positions[tri[1]], mesh.positions[tri[2]]};
        const glm::dvec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]);
        const glm::dvec3 unit = glm::normalize(cross);
        for (int c = 0; c < 3; ++c) {
            const uint32_t corner = 3 * t + c;
            switch (mode) {
            case NormalMode::File: sum[sector[corner]] += mesh.cornerNormals[corner]; break;
            case NormalMode::Area: sum[sector[corner]] += cross; break;
            case NormalMode::Sphere: {
                const glm::dvec3 e1 = p[(c + 1) % 3] - p[c], e2 = p[(c + 2) % 3] - p[c];
                sum[sector[corner]] += cross / (glm::dot(e1, e1) * glm::dot(e2, e2));
                break;
            }
            default: {
                const glm::dvec3 e1 = p[(c + 1) % 3] - p[c], e2 = p[(c + 2) % 3] - p[c];
                const double angle = std::atan2(glm::length(glm::cross(e1, e2)), glm::dot(e1, e2));
                sum[sector[corner]] += angle * unit;
            }
            }
        }
    }
    std::vector<glm::dvec3> normals(cornerCount);
    for (uint32_t corner = 0; corner < cornerCount; ++corner) {
        const glm::dvec3 n = sum[sector[corner]];
        const double len = glm::length(n);
        if (!(len > 0.0)) {
            // File normals can cancel, and so can the triangles of a fan folded flat onto itself
            // (a grid vertex pushed past its neighbour within the plane).
            const std::string what = mode == NormalMode::File ? "the file normals around vertex "
                                                              : "the triangle normals around vertex ";
            return Error{mesh::meshPrefix(mesh) + what +
                         std::to_string(mesh.triangles[corner / 3][corner % 3]) + " cancel out (at " +
                         mesh::describeTriangle(mesh, corner / 3) +
                         (mode == NormalMode::File ? std::string(")") : std::string("; is the fan folded flat onto itself?)"))};
        }
        normals[corner] = n / len;
    }
    return normals;
}

} // namespace quintess
