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
    /// Patch index into the PatchTable (< patchCount()).
    uint32_t patch = 0;
    /// Parameters on the patch (domain above).
    ///@{
    double u = 0.0, v = 0.0;
    ///@}
};

/// Everything the evaluator can compute at one point. Derivatives are with respect to the
/// patch's own (u, v). `normal` is the unit geometric normal cross(du, dv) (for curves: zero);
/// at a degenerate point (du x dv = 0, e.g. a collapsed corner) it falls back to the normal of
/// the first non-degenerate second-order expansion, and is zero only if everything vanishes.
struct PatchSample {
    /// Point on the surface or curve.
    glm::dvec3 position{0.0};
    /// First partial derivatives (derivatives >= 1; dv is zero for curves).
    ///@{
    glm::dvec3 du{0.0}, dv{0.0};
    ///@}
    /// Second partial derivatives (derivatives >= 2).
    ///@{
    glm::dvec3 duu{0.0}, duv{0.0}, dvv{0.0};
    ///@}
    /// Unit normal (derivatives >= 1; zero for curves).
    glm::dvec3 normal{0.0};
};

/// Evaluates one patch coordinate. `derivatives`: 0 = position (and nothing else),
/// 1 = also du, dv and normal, 2 = also duu, duv, dvv. Precondition: coord.patch < patchCount().
PatchSample evaluatePatch(const PatchTable& table, const PatchCoord& coord, int derivatives = 1);

/// Where one output goes: element i is written to buffer[offset + i*stride .. +length).
/// length must be 3 (x, y, z) for every output. A null buffer skips that output.
struct BufferDescriptor {
    /// Index (in doubles) of element 0 in the buffer.
    size_t offset = 0;
    /// Doubles written per element; must be 3.
    size_t length = 3;
    /// Distance (in doubles) between consecutive elements.
    size_t stride = 3;
};

/// Where the values of one attribute (PatchTable::attributes) go: element i is written to
/// buffer[offset + i*stride .. +length), length = the attribute's components.
struct AttributeOutput {
    /// Index into PatchTable::attributes.
    uint32_t attribute = 0;
    /// The output buffer; null skips this attribute.
    double* buffer = nullptr;
    /// Its layout (length: the attribute's components).
    BufferDescriptor desc{0, 0, 0};
};

/// Output buffers of evaluatePatches: one (buffer, descriptor) pair per quantity; a null
/// buffer is not written (and its derivative order is not computed unless another output needs it).
struct EvalOutputs {
    /// Positions and their layout.
    ///@{
    double* position = nullptr;  BufferDescriptor positionDesc;
    ///@}
    /// First partial d/du and its layout.
    ///@{
    double* du = nullptr;        BufferDescriptor duDesc;
    ///@}
    /// First partial d/dv and its layout.
    ///@{
    double* dv = nullptr;        BufferDescriptor dvDesc;
    ///@}
    /// Second partial d2/du2 and its layout.
    ///@{
    double* duu = nullptr;       BufferDescriptor duuDesc;
    ///@}
    /// Mixed partial d2/dudv and its layout.
    ///@{
    double* duv = nullptr;       BufferDescriptor duvDesc;
    ///@}
    /// Second partial d2/dv2 and its layout.
    ///@{
    double* dvv = nullptr;       BufferDescriptor dvvDesc;
    ///@}
    /// Unit normals and their layout.
    ///@{
    double* normal = nullptr;    BufferDescriptor normalDesc;
    ///@}
    /// Attribute outputs (attributeCount of them; may be null when 0), see evaluatePatchAttributes.
    ///@{
    const AttributeOutput* attributes = nullptr;
    size_t attributeCount = 0;
    ///@}
};

/// Evaluates `count` coordinates into the given outputs (like Osd::CpuEvaluator::EvalPatches).
/// Computes only the derivative orders that some non-null output needs.
/// Preconditions: every coords[i].patch < table.patchCount(); buffers large enough.
void evaluatePatches(const PatchTable& table, const PatchCoord* coords, size_t count,
                     const EvalOutputs& outputs);

/// Instruction sets of evaluatePatchesFast's kernels (x86-64 with GCC; elsewhere only Baseline).
enum class SimdLevel : uint32_t {
    Auto = 0,     ///< the best level this CPU supports
    Baseline = 1, ///< portable: 2 doubles per vector (SSE2 on x86-64)
    Avx2 = 2,     ///< x86-64-v3 (AVX2 + FMA): 4 doubles per vector
    Avx512 = 3,   ///< x86-64-v4 (AVX-512): 8 doubles per vector
};

/// Options of evaluatePatchesFast.
struct FastEvalOptions {
    /// Worker threads (the calling thread is one of them); 0 = std::thread::hardware_concurrency().
    unsigned threads = 0;
    /// Fewer coordinates than this per thread: use fewer threads (starting one costs more than it
    /// saves on fewer).
    size_t minPointsPerThread = 16384;
    /// Kernel instruction set; a level the CPU lacks falls back to the best one below it
    /// (fastEvalSimdLevel). For tests and benchmarks: Auto is always the fastest.
    SimdLevel simd = SimdLevel::Auto;
};

/// The SIMD level evaluatePatchesFast uses on this CPU when asked for `requested`.
SimdLevel fastEvalSimdLevel(SimdLevel requested = SimdLevel::Auto);

/// The throughput version of evaluatePatches: the same outputs, equal to rounding, for every
/// patch type and derivative order (within 1e-12 of each output's magnitude).
/// Coordinates may come in any order; consecutive coordinates on the same patch (a run) share
/// one load of its control points, so patch-by-patch order is fastest. Quintic triangles are
/// evaluated from their power form (converted once per run) by a 2D Horner scheme, BB patches
/// from the basis by Horner's rule; both on 8, 4 or 2 coordinates per instruction (SimdLevel),
/// with the derivative order and the rational/polynomial case fixed at compile time. Work is
/// shared by `options.threads` threads in chunks of the coordinate array.
/// Same preconditions as evaluatePatches; the output ranges must not overlap the inputs.
void evaluatePatchesFast(const PatchTable& table, const PatchCoord* coords, size_t count,
                         const EvalOutputs& outputs, const FastEvalOptions& options = {});

/// Interpolates attributes at `count` coordinates: on triangle patches linearly in the
/// barycentric coordinates (w, u, v) from the patch's 3 corner values, on BB patches with the
/// patch's rational basis (its control point weights), as PatchAttribute describes. A triangle's
/// corner gives that corner's values exactly; along an edge whose corner values the two sides
/// share, they agree to rounding (a UV seam is where they do not). Preconditions: every outputs[k].attribute <
/// table.attributes.size(), its desc.length equals that attribute's components, and those of
/// evaluatePatches. evaluatePatches and evaluatePatchesFast call it for EvalOutputs::attributes.
void evaluatePatchAttributes(const PatchTable& table, const PatchCoord* coords, size_t count,
                             const AttributeOutput* outputs, size_t outputCount);

/// One attribute at one patch coordinate into `out` (components values).
void evaluateAttribute(const PatchTable& table, uint32_t attribute, const PatchCoord& coord, double* out);

/// Low-level: evaluate one patch given its homogeneous control points (pointsPerPatch(type)).
PatchSample evaluateControlPoints(PatchType type, const glm::dvec4* points, double u, double v,
                                  int derivatives);

} // namespace quintess
