// Loop limit-surface normals with OpenSubdiv Far.
//
// C. Loop, "Smooth subdivision surfaces based on triangles", MS thesis, Utah 1987; the limit
// masks (and the boundary/crease rules of Hoppe et al., "Piecewise smooth surface
// reconstruction", SIGGRAPH 1994) are OpenSubdiv's Sdc::Scheme<SCHEME_LOOP>.
//
// Sectors: instead of tagging crease edges infinitely sharp — which gives one tangent pair per
// vertex, not one per side — the sectors of vertices with several are taken from the mesh cut
// along the creases: every (vertex, sector) becomes its own vertex, so a crease edge becomes two
// boundary edges. An infinitely sharp Loop crease uses the boundary rules, so each piece's
// boundary limit normal is the creased surface's normal on that side. No refinement is needed:
// PrimvarRefiner::Limit applies the limit masks at level 0.
#include <cmath>
#include <memory>
#include <string>

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include "mesh_describe.h"
#include "mesh_normals_loop.h"

namespace quintess::mesh {
namespace {

using namespace OpenSubdiv;

// A primvar OpenSubdiv can accumulate into (Clear / AddWithWeight), in double precision.
struct Vec3 {
    glm::dvec3 p{0.0};
    void Clear() { p = glm::dvec3(0.0); }
    void AddWithWeight(const Vec3& src, double w) { p += w * src.p; }
};

// Limit normals (cross(tan1, tan2), not normalized; zero where the tangents are parallel) of a
// triangle mesh given as per-corner point ids into `points`.
std::vector<glm::dvec3> limitNormals(const std::vector<Far::Index>& cornerPoint, const std::vector<Vec3>& points) {
    std::vector<int> vertsPerFace(cornerPoint.size() / 3, 3);
    Far::TopologyDescriptor desc;
    desc.numVertices = int(points.size());
    desc.numFaces = int(vertsPerFace.size());
    desc.numVertsPerFace = vertsPerFace.data();
    desc.vertIndicesPerFace = cornerPoint.data();

    Sdc::Options sdcOptions;
    sdcOptions.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    Factory::Options options(Sdc::SCHEME_LOOP, sdcOptions);
    options.validateFullTopology = false;
    std::unique_ptr<Far::TopologyRefiner> refiner(Factory::Create(desc, options));
    if (!refiner) return {};

    std::vector<Vec3> limit(points.size()), tan1(points.size()), tan2(points.size());
    Far::PrimvarRefinerReal<double>(*refiner).Limit(points, limit, tan1, tan2);
    std::vector<glm::dvec3> normals(points.size());
    for (size_t i = 0; i < points.size(); ++i) normals[i] = glm::cross(tan1[i].p, tan2[i].p);
    return normals;
}

} // namespace

Result<std::vector<glm::dvec3>> loopCornerNormals(const TriangleMesh& mesh, const std::vector<uint32_t>& sector,
                                                  uint32_t sectorCount) {
    const size_t cornerCount = 3 * mesh.triangles.size();
    if (sectorCount > uint32_t(INT32_MAX) || cornerCount > size_t(INT32_MAX))
        return Error{meshPrefix(mesh) + "mesh too large for OpenSubdiv (int indices)"};

    // Two OpenSubdiv meshes: (A) the mesh itself, for every vertex with one sector — no crease, a
    // boundary, or a dart (a single crease edge ends there, and Loop's dart rule is the smooth
    // rule); (B) the mesh cut along the creases, for the sectors of vertices with several. (B)
    // alone is wrong at darts: cutting at the dart's creased neighbour opens the dart's fan into a
    // boundary whose two ends coincide. The limit masks at a vertex depend only on its 1-ring
    // and rule, so in (A) creases need no tags and in (B) each sector sees just its own faces.
    std::vector<uint32_t> sectorsOfVertex(mesh.positions.size(), 0);
    std::vector<uint32_t> vertexOfSector(sectorCount, UINT32_MAX);
    for (size_t corner = 0; corner < cornerCount; ++corner) {
        // sector ids are checked rather than trusted: OpenSubdiv does not check its indices.
        if (sector[corner] >= sectorCount) return Error{meshPrefix(mesh) + "internal error: corner without a sector"};
        const uint32_t v = mesh.triangles[corner / 3][corner % 3];
        if (vertexOfSector[sector[corner]] == UINT32_MAX) {
            vertexOfSector[sector[corner]] = v;
            ++sectorsOfVertex[v];
        }
    }

    // (A): referenced vertices, renumbered densely (OpenSubdiv is not given isolated vertices).
    std::vector<Far::Index> densePoint(mesh.positions.size(), -1);
    std::vector<Vec3> points;
    std::vector<Far::Index> cornerPoint(cornerCount);
    for (size_t corner = 0; corner < cornerCount; ++corner) {
        const uint32_t v = mesh.triangles[corner / 3][corner % 3];
        if (densePoint[v] < 0) {
            densePoint[v] = Far::Index(points.size());
            points.push_back({mesh.positions[v]});
        }
        cornerPoint[corner] = densePoint[v];
    }
    const std::vector<glm::dvec3> vertexNormal = limitNormals(cornerPoint, points);
    if (vertexNormal.empty()) return Error{meshPrefix(mesh) + "OpenSubdiv could not build the Loop topology"};

    // (B): only when some vertex has several sectors.
    std::vector<glm::dvec3> sectorNormal;
    if (sectorCount > points.size()) {
        std::vector<Vec3> sectorPoints(sectorCount);
        std::vector<Far::Index> cornerSector(cornerCount);
        for (size_t corner = 0; corner < cornerCount; ++corner) {
            cornerSector[corner] = Far::Index(sector[corner]);
            sectorPoints[sector[corner]].p = mesh.positions[vertexOfSector[sector[corner]]];
        }
        sectorNormal = limitNormals(cornerSector, sectorPoints);
        if (sectorNormal.empty()) return Error{meshPrefix(mesh) + "OpenSubdiv could not build the creased Loop topology"};
    }

    // Where the two limit tangents are parallel (their cross product vanishes: the apex of
    // CGAL's mask_cone.off, vertex 0 of corner_with_sharp_edge.off) the limit surface has no
    // tangent plane from these masks; the sector's angle-weighted normal stands in.
    std::vector<glm::dvec3> normals(cornerCount);
    std::vector<glm::dvec3> fallback;  // per sector, summed on first use
    for (size_t corner = 0; corner < cornerCount; ++corner) {
        const uint32_t v = mesh.triangles[corner / 3][corner % 3];
        const glm::dvec3 n = sectorsOfVertex[v] > 1 ? sectorNormal[sector[corner]] : vertexNormal[densePoint[v]];
        const double len = glm::length(n);
        if (len > 0.0 && std::isfinite(len)) {
            normals[corner] = n / len;
            continue;
        }
        if (fallback.empty()) {
            fallback.assign(sectorCount, glm::dvec3(0.0));
            for (size_t c = 0; c < cornerCount; ++c) {
                const auto& tri = mesh.triangles[c / 3];
                const glm::dvec3 p = mesh.positions[tri[c % 3]];
                const glm::dvec3 a = mesh.positions[tri[(c + 1) % 3]] - p, b = mesh.positions[tri[(c + 2) % 3]] - p;
                const glm::dvec3 f = glm::cross(a, b);
                const double fl = glm::length(f);
                if (fl > 0.0) fallback[sector[c]] += std::atan2(fl, glm::dot(a, b)) * f / fl;
            }
        }
        const glm::dvec3 m = fallback[sector[corner]];
        const double ml = glm::length(m);
        if (!(ml > 0.0) || !std::isfinite(ml))
            return Error{meshPrefix(mesh) + "the Loop limit tangents at vertex " + std::to_string(v) +
                         " are parallel and its triangle normals cancel out (at " +
                         describeTriangle(mesh, uint32_t(corner / 3)) + ")"};
        normals[corner] = m / ml;
    }
    return normals;
}

} // namespace quintess::mesh
