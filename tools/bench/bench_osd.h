// quintess-bench's OpenSubdiv side (bench_osd.cpp): a TriangleMesh as a Loop topology refiner,
// its adaptive patch table with Gregory end caps, and the stencils of that table's points.
#pragma once

#include <vector>

#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/topologyRefiner.h>

#include "quintess/mesh.h"

namespace quintess::bench {

/// A mesh in OpenSubdiv's input layout (float positions, 3 indices per face).
struct OsdMesh {
    std::vector<int> vertsPerFace, indices;
    std::vector<float> positions;
};
OsdMesh toOsd(const TriangleMesh& m);

/// Loop refiner of `m` (`o` = toOsd(m), which must outlive it). The mesh must have passed
/// buildTopology: OpenSubdiv corrupts memory on bad indices.
OpenSubdiv::Far::TopologyRefiner* osdRefiner(const TriangleMesh& m, const OsdMesh& o);

/// RefineAdaptive(level), then the patch table with Gregory basis end caps.
OpenSubdiv::Far::PatchTable* osdPatchTable(OpenSubdiv::Far::TopologyRefiner& refiner, int level);

/// The stencils of every point the patch table refers to beyond the coarse vertices: the
/// refined points of every level, then the end caps' local points (appended as OpenSubdiv's
/// examples do), all factorised to the coarse vertices. Applying it is OpenSubdiv's per-frame
/// work for an animated mesh.
const OpenSubdiv::Far::StencilTable* osdPatchPointStencils(const OpenSubdiv::Far::TopologyRefiner& refiner,
                                                           const OpenSubdiv::Far::PatchTable& table);

} // namespace quintess::bench
