// quintess — displacement mapping: a height texture moves every point of a surface along its
// unit normal (docs/CONCEPTS.md "Displacement"). The CPU reference here is what the GPU
// tessellation evaluation stages (shaders/quintess_displace.glsl) compute in float.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "quintess/evaluate.h"
#include "quintess/image.h"
#include "quintess/patch_table.h"
#include "quintess/status.h"

namespace quintess {

/// A height texture and how far it moves the surface (the CLI's --displace HEIGHT.png
/// --displace-scale S --displace-mid M): a point moves by (h(uv) - mid) * scale along its unit
/// normal, uv being the patch table's attribute "uv" (2 components).
struct Displacement {
    /// h = (R + G + B) / (3 * 255) per texel, bilinear between texel centres, repeating in
    /// both directions, t = 0 at the bottom row (not owned).
    const Image* height = nullptr;
    double scale = 0.0; ///< S, in world units
    double mid = 0.5;   ///< M: the height that does not move
};

/// The height texture at (s, t) and its derivatives in s and t.
struct HeightSample {
    double h = 0.0;  ///< in [0, 1]
    double hs = 0.0; ///< dh/ds
    double ht = 0.0; ///< dh/dt
};

/// The height of texel (x, y) (rows top to bottom): (R + G + B) / (3 * 255).
double heightTexel(const Image& height, uint32_t x, uint32_t y);

/// The bilinear height at texture coordinate (s, t), with its derivatives (those of the
/// bilinear cell the point lies in). Precondition: the image has pixels.
HeightSample sampleHeight(const Image& height, double s, double t);

/// The index of the attribute "uv" that `d` displaces with, or an Error: curves (no normal),
/// no "uv" with 2 components, a height texture without pixels, a non-finite scale or mid.
Result<uint32_t> displacementAttribute(const PatchTable& table, const Displacement& d);

/// |S| * max |h - M| over the texels: no point moves farther than this.
double displacementBound(const Displacement& d);

/// A displaced point and the unit normal of the displaced surface.
struct DisplacedPoint {
    glm::dvec3 position{0.0}; ///< P + d N
    glm::dvec3 normal{0.0};   ///< unit normal of the displaced surface
};

/// `sample` (evaluatePatch at `coord`, derivatives >= 1) displaced: position + d N with
/// d = (h(uv) - M) S, N = sample.normal; the normal is that of P_u + d_u N and P_v + d_v N (the
/// terms d N_u, d N_v dropped, as displacement shaders do), with d_u, d_v by the chain rule
/// through the attribute `uvAttribute` and the bilinear height; where that cross product
/// vanishes, N. Precondition: displacementAttribute(table, d) returned uvAttribute.
DisplacedPoint displacePoint(const PatchTable& table, uint32_t uvAttribute, const PatchCoord& coord,
                             const PatchSample& sample, const Displacement& d);

} // namespace quintess
