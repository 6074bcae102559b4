// The CPU reference path of `quintess tessellate --device cpu`: a uniform integer level,
// evaluated with the CPU reference evaluator, optionally displaced along the normal by a
// height texture (docs/CLI.md, docs/CONCEPTS.md "Displacement").
#pragma once

#include <cstdint>

#include "quintess/image.h"
#include "quintess/status.h"
#include "quintess/vk_tessellation.h"

namespace quintess::cli {

/// --displace HEIGHT.png --displace-scale S --displace-mid M.
struct Displacement {
    const Image* height = nullptr; ///< h = (R + G + B) / (3 * 255), bilinear, repeating, v = 0 at the bottom row
    double scale = 0.0;            ///< S
    double mid = 0.5;              ///< M
};

/// Every patch tessellated regularly with `level` segments per edge (triangles: level^2
/// triangles of the barycentric grid (i, j) / level; BB surfaces: a level x level grid of
/// cells, two triangles each; curves: level segments), vertices shared by topology as
/// tessellateToMesh shares them (corners by control point, edge points by their rank along the
/// edge), each evaluated once, at the parameters of the first patch that reaches it. With
/// `displace`, every vertex moves by (h(uv) - M) * S along the unit normal, uv being the
/// attribute "uv" of that first patch (so a seam vertex moves once and the seam stays closed),
/// and its normal is the displaced surface's (from the height field's derivatives).
/// Errors: displacement of curves, or of a table without "uv" (2 components).
Result<TessellatedMesh> tessellateOnCpu(const PatchTable& table, uint32_t level, const Displacement* displace);

} // namespace quintess::cli
