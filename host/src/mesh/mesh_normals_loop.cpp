// Loop limit-surface normals with OpenSubdiv Far.
//
// C. Loop, "Smooth subdivision surfaces based on triangles", MS thesis, Utah 1987; the limit
// masks (and the boundary/crease rules of Hoppe et al., "Piecewise smooth surface
// reconstruction", SIGGRAPH 1994) are OpenSubdiv's Sdc::Scheme<SCHEME_LOOP>.
//
// Sectors: instead of tagging crease edges infinitely sharp — which gives one tangent pair per
// vertex, not one per side — the mesh handed to OpenSubdiv is cut along the creases: every
// (vertex, sector) becomes its own vertex, so a crease edge becomes two boundary edges. An
// infinitely sharp Loop crease uses the boundary rules, so each piece's boundary limit normal is
// the creased surface's normal on that side. No refinement is needed: PrimvarRefiner::Limit
// applies the limit masks at level 0.
#include <cmath>
#include <memory>
#include <string>

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include "mesh_describe.h"
#include "mesh_normals_loop.h"

namespace quintess::detail {
namespace {

using namespace OpenSubdiv;

// A primvar OpenSubdiv can accumulate into (Clear / AddWithWeight), in double precision.
struct Vec3 {
    glm::dvec3 p{0.0};
    void Clear() { p = glm::dvec3(0.0); }
    void AddWithWeight(const Vec3& src, double w) { p += w * src.p; }
};

} // namespace

Result<std::vector<glm::dvec3>> loopCornerNormals(const TriangleMesh& mesh, const std::vector<uint32_t>& sector,
                                                  uint32_t sectorCount) {
    const size_t cornerCount = 3 * mesh.triangles.size();
    if (sectorCount > uint32_t(INT32_MAX) || cornerCount > size_t(INT32_MAX))
        return Error{meshPrefix(mesh) + "mesh too large for OpenSubdiv (int indices)"};

    std::vector<int> vertsPerFace(mesh.triangles.size(), 3);
    std::vector<Far::Index> indices(cornerCount);
    std::vector<Vec3> points(sectorCount);
    for (size_t corner = 0; corner < cornerCount; ++corner) {
        // sector ids are validated here rather than trusted: OpenSubdiv does not check them.
        if (sector[corner] >= sectorCount) return Error{meshPrefix(mesh) + "internal error: corner without a sector"};
        indices[corner] = Far::Index(sector[corner]);
        points[sector[corner]].p = mesh.positions[mesh.triangles[corner / 3][corner % 3]];
    }

    Far::TopologyDescriptor desc;
    desc.numVertices = int(sectorCount);
    desc.numFaces = int(mesh.triangles.size());
    desc.numVertsPerFace = vertsPerFace.data();
    desc.vertIndicesPerFace = indices.data();

    Sdc::Options sdcOptions;
    sdcOptions.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    Factory::Options options(Sdc::SCHEME_LOOP, sdcOptions);
    options.validateFullTopology = false;
    std::unique_ptr<Far::TopologyRefiner> refiner(Factory::Create(desc, options));
    if (!refiner) return Error{meshPrefix(mesh) + "OpenSubdiv could not build the Loop topology"};

    std::vector<Vec3> limit(sectorCount), tan1(sectorCount), tan2(sectorCount);
    Far::PrimvarRefinerReal<double>(*refiner).Limit(points, limit, tan1, tan2);

    std::vector<glm::dvec3> sectorNormal(sectorCount);
    for (uint32_t s = 0; s < sectorCount; ++s) {
        const glm::dvec3 n = glm::cross(tan1[s].p, tan2[s].p);
        const double len = glm::length(n);
        if (!(len > 0.0) || !std::isfinite(len)) {
            for (size_t corner = 0; corner < cornerCount; ++corner)
                if (sector[corner] == s)
                    return Error{meshPrefix(mesh) + "the Loop limit tangents at vertex " +
                                 std::to_string(mesh.triangles[corner / 3][corner % 3]) + " are parallel (at " +
                                 describeTriangle(mesh, uint32_t(corner / 3)) + ")"};
        }
        sectorNormal[s] = n / len;
    }
    std::vector<glm::dvec3> normals(cornerCount);
    for (size_t corner = 0; corner < cornerCount; ++corner) normals[corner] = sectorNormal[sector[corner]];
    return normals;
}

} // namespace quintess::detail
