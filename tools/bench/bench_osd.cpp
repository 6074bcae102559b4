#include "bench_osd.h"

#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>

namespace quintess::bench {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

OsdMesh toOsd(const TriangleMesh& m) {
    OsdMesh o;
    o.vertsPerFace.assign(m.triangles.size(), 3);
    for (const auto& t : m.triangles)
        for (uint32_t v : t) o.indices.push_back(int(v));
    for (const auto& p : m.positions) {
        o.positions.push_back(float(p.x));
        o.positions.push_back(float(p.y));
        o.positions.push_back(float(p.z));
    }
    return o;
}

Far::TopologyRefiner* osdRefiner(const TriangleMesh& m, const OsdMesh& o) {
    Far::TopologyDescriptor desc;
    desc.numVertices = int(m.positions.size());
    desc.numFaces = int(m.triangles.size());
    desc.numVertsPerFace = o.vertsPerFace.data();
    desc.vertIndicesPerFace = o.indices.data();
    Sdc::Options sdc;
    sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    return Factory::Create(desc, Factory::Options(Sdc::SCHEME_LOOP, sdc));
}

Far::PatchTable* osdPatchTable(Far::TopologyRefiner& refiner, int level) {
    refiner.RefineAdaptive(Far::TopologyRefiner::AdaptiveOptions(level));
    Far::PatchTableFactory::Options po(level);
    po.endCapType = Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS;
    return Far::PatchTableFactory::Create(refiner, po);
}

const Far::StencilTable* osdPatchPointStencils(const Far::TopologyRefiner& refiner, const Far::PatchTable& table) {
    Far::StencilTableFactory::Options so;
    so.generateOffsets = true;
    so.generateIntermediateLevels = true; // adaptive patches refer to points of every level
    const Far::StencilTable* st = Far::StencilTableFactory::Create(refiner, so);
    if (const Far::StencilTable* local = table.GetLocalPointStencilTable()) {
        const Far::StencilTable* all = Far::StencilTableFactory::AppendLocalPointStencilTable(refiner, st, local);
        delete st;
        st = all;
    }
    return st;
}

} // namespace quintess::bench
