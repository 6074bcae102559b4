// The CPU reference path of `quintess tessellate --device cpu`: a uniform integer level,
// evaluated with the CPU reference evaluator, optionally displaced along the normal by a
// height texture (docs/CLI.md, docs/CONCEPTS.md "Displacement").
#pragma once

#include <cstdint>

#include "quintess/displacement.h"
#include "quintess/status.h"
#include "quintess/vk_tessellation.h"

namespace quintess::cli {

/// Every patch tessellated regularly with `level` segments per edge (triangles: level^2
/// triangles of the barycentric grid (i, j) / level; BB surfaces: a level x level grid of
/// cells, two triangles each; curves: level segments), vertices shared by topology as
/// tessellateToMesh shares them (corners by control point, edge points by their rank along the
/// edge), each evaluated once, at the parameters of the first patch that reaches it. With
/// `displace`, every vertex moves by (h(uv) - M) * S along the unit normal, uv being the
/// attribute "uv" of that first patch (so a seam vertex moves once and the seam stays closed),
/// and its normal is the displaced surface's (from the height field's derivatives).
/// Errors: those of displacementAttribute.
Result<TessellatedMesh> tessellateOnCpu(const PatchTable& table, uint32_t level, const Displacement* displace);

} // namespace quintess::cli
