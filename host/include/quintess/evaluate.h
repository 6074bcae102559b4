// quintess — CPU reference evaluator (double precision) for every patch type.
//
// OpenSubdiv-style: a PatchTable, an array of PatchCoords, and output buffers described by
// (offset, stride) in doubles, so results can be written straight into a caller's interleaved
// vertex buffer. The GPU evaluators are tested against these functions.
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "quintess/patch_table.h"

namespace quintess {

/// A location on a patch. QuinticTriangle: u, v >= 0, u + v <= 1. BB: u, v in [0, 1].
/// BBCurve: t = u; v is ignored.
struct PatchCoord {
    uint32_t patch = 0;
    double u = 0.0, v = 0.0;
};

/// Everything the evaluator can compute at one point. Derivatives are with respect to the
/// patch's own (u, v). `normal` is the unit geometric normal cross(du, dv) (for curves: zero);
/// at a degenerate point (du x dv = 0, e.g. a collapsed corner) it falls back to the normal of
/// the first non-degenerate second-order expansion, and is zero only if everything vanishes.
struct PatchSample {
    glm::dvec3 position{0.0};
    glm::dvec3 du{0.0}, dv{0.0};
    glm::dvec3 duu{0.0}, duv{0.0}, dvv{0.0};
    glm::dvec3 normal{0.0};
};

/// Evaluates one patch coordinate. `derivatives`: 0 = position (and nothing else),
/// 1 = also du, dv and normal, 2 = also duu, duv, dvv. Precondition: coord.patch < patchCount().
PatchSample evaluatePatch(const PatchTable& table, const PatchCoord& coord, int derivatives = 1);

/// Where one output goes: element i is written to buffer[offset + i*stride .. +length).
/// length must be 3 (x, y, z) for every output. A null buffer skips that output.
struct BufferDescriptor {
    size_t offset = 0;
    size_t length = 3;
    size_t stride = 3;
};

struct EvalOutputs {
    double* position = nullptr;  BufferDescriptor positionDesc;
    double* du = nullptr;        BufferDescriptor duDesc;
    double* dv = nullptr;        BufferDescriptor dvDesc;
    double* duu = nullptr;       BufferDescriptor duuDesc;
    double* duv = nullptr;       BufferDescriptor duvDesc;
    double* dvv = nullptr;       BufferDescriptor dvvDesc;
    double* normal = nullptr;    BufferDescriptor normalDesc;
};

/// Evaluates `count` coordinates into the given outputs (like Osd::CpuEvaluator::EvalPatches).
/// Computes only the derivative orders that some non-null output needs.
/// Preconditions: every coords[i].patch < table.patchCount(); buffers large enough.
void evaluatePatches(const PatchTable& table, const PatchCoord* coords, size_t count,
                     const EvalOutputs& outputs);

/// Low-level: evaluate one patch given its homogeneous control points (pointsPerPatch(type)).
PatchSample evaluateControlPoints(PatchType type, const glm::dvec4* points, double u, double v,
                                  int derivatives);

} // namespace quintess
