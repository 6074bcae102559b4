// quintess — constants and GPU buffer layouts shared by C++ and GLSL.
//
// Included by host/src/vk/*.cpp and by every shader under shaders/, so the two sides cannot
// drift. Layouts are std430 with 4-byte scalars and vec4 only (no vec3: its std430 alignment
// differs from C++), vec4 members first; the C++ side static_asserts every size and offset.
// All GPU data is float (the CPU reference evaluator is double).
#ifndef QUINTESS_SHARED_H
#define QUINTESS_SHARED_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
namespace quintess::gpu {
using uint = uint32_t;
using vec4 = glm::vec4;
#endif

// Points per patch, and patch type ids: the same numbers as PatchType in patch_table.h.
#define QT_POINTS_QUINTIC_TRIANGLE 21
#define QT_POINTS_BB_SURFACE 16
#define QT_POINTS_BB_CURVE 4
#define QT_POINTS_GREGORY_TRIANGLE 24
#define QT_MAX_POINTS_PER_PATCH 24
#define QT_PATCH_QUINTIC_TRIANGLE 1
#define QT_PATCH_BB_SURFACE 2
#define QT_PATCH_BB_CURVE 3
#define QT_PATCH_GREGORY_TRIANGLE 4

// Compute evaluator workgroup size (x).
#define QT_EVAL_WORKGROUP_SIZE 64

// Specialization constant ids of evaluate.comp and evaluate_texel.comp (uint each). 0, the
// default, means "read it from GpuEvalParams at run time" (one generic pipeline for everything);
// the evaluator specializes one pipeline per patch type and output mask, so that a CPU
// implementation does not execute the other patch types' code and the unrequested outputs.
#define QT_SPEC_PATCH_TYPE 0   // a QT_PATCH_* id, or 0
#define QT_SPEC_OUTPUT_MASK 1  // GpuEvalParams::outputMask, or 0

// Evaluator outputs: bit i of GpuEvalParams::outputMask enables output i, written to
// descriptor binding QT_BINDING_OUTPUT0 + i.
#define QT_OUTPUT_POSITION 0
#define QT_OUTPUT_DU 1
#define QT_OUTPUT_DV 2
#define QT_OUTPUT_NORMAL 3
#define QT_OUTPUT_DUU 4
#define QT_OUTPUT_DUV 5
#define QT_OUTPUT_DVV 6
#define QT_OUTPUT_COUNT 7

// Descriptor bindings (set 0) of the compute evaluator and the tessellation pipelines.
#define QT_BINDING_CONTROL_POINTS 0   // vec4 controlPoints[]  (homogeneous w*x, w*y, w*z, w)
#define QT_BINDING_CONTROL_INDICES 1  // uint controlIndices[] (pointsPerPatch per patch)
// evaluate_texel.comp binds the same two buffers as uniform texel buffers instead: bindings 0
// (R32G32B32A32_SFLOAT: one point per texel) and 1 (R32G32B32A32_UINT: four indices per texel;
// the buffer holds QT_INDEX_TEXEL_PADDING zero indices more, rounded up to whole texels, so
// that the six texels read for the last quintic patch exist).
#define QT_BINDING_COORDS 2           // GpuPatchCoord coords[]       (compute)
#define QT_BINDING_CAPTURE 2          // GpuTessCapture capture       (tessellation)
#define QT_BINDING_OUTPUT0 3          // float out_i[] for i < QT_OUTPUT_COUNT (compute)
#define QT_BINDING_COUNT_COMPUTE (QT_BINDING_OUTPUT0 + QT_OUTPUT_COUNT)
#define QT_BINDING_PRIMITIVES 3       // GpuTessPrimitives (tessellation, geometry-stage capture)
#define QT_INDEX_TEXEL_PADDING 8

// Degenerate-normal test on the GPU: cross(du, dv) counts as vanishing when
// |du x dv|^2 <= QT_DEGENERATE_NORMAL_EPS * (|du|^2 + |dv|^2)^2. The CPU uses 1e-28, below
// float resolution; 1e-10 (sin of the angle between du and dv below ~1e-5) is the smallest
// threshold that float cancellation noise at an exactly collapsed corner reliably stays under.
#define QT_DEGENERATE_NORMAL_EPS 1e-10

// Gregory triangles: where l1 + l2 (the barycentric coordinates of the two other corners) is at
// most this, corner c's blend terms are 0, their limit there (the second derivatives have none
// and are 0 there by definition, as on the CPU). Far above float's smallest normal number, so
// that nothing in the blend is denormal.
#define QT_GREGORY_CORNER_EPS 1e-30

// Tessellation levels are clamped to [1, QT_TESS_MAX_LEVEL] (further clamped by the device).
#define QT_TESS_MAX_LEVEL 64.0

/// One patch coordinate (evaluate.h PatchCoord, in float).
struct GpuPatchCoord {
    uint patchIndex; // GLSL reserves "patch"
    float u;
    float v;
    uint pad0;
};

/// Push constants of the compute evaluator. Output i is written at
/// out_i[outputOffset[i] + k * outputStride[i] + 0..2] for coordinate k (in floats, like
/// Osd's BufferDescriptor; length is always 3).
struct GpuEvalParams {
    uint coordCount;
    uint patchType;
    uint outputMask;
    uint pad0;
    uint outputOffset[QT_OUTPUT_COUNT];
    uint pad1;
    uint outputStride[QT_OUTPUT_COUNT];
    uint pad2;
};

/// Push constants of the tessellation pipelines (vertex/tess control/tess eval stages).
struct GpuTessParams {
    vec4 viewProjRow0;   // rows of the column-vector matrix clip = M * (x, y, z, 1)
    vec4 viewProjRow1;
    vec4 viewProjRow2;
    vec4 viewProjRow3;
    vec4 viewport;       // width, height in pixels, 0, 0
    float uniformLevel;  // used when adaptivePixels <= 0
    float adaptivePixels;// target edge length in pixels; > 0 selects adaptive levels
    uint patchType;
    uint captureCapacity;// records the capture buffer holds; 0 disables capture
};

/// What the tessellation evaluation stage produced for one vertex (one record per TES
/// invocation; an implementation may run the TES more than once per vertex).
struct GpuTessVertex {
    vec4 position;  // xyz, w = 1
    vec4 normal;    // unit geometric normal xyz, w = 0
    vec4 tessCoord; // gl_TessCoord xyz as the hardware gave it, w unused
    uint patchIndex;// gl_PrimitiveID
    float u;        // our patch parameters (patch_table.h convention)
    float v;
    uint pad0;
};

/// One primitive the tessellator produced, as the geometry capture stage saw it
/// (tess_capture.geom: triangles; tess_capture_lines.geom: segments, corner 2 unused). The
/// capture buffer is {uint count; uint capacity; uint pad[2]; GpuTessPrimitive primitives[];}.
struct GpuTessPrimitive {
    vec4 position[3]; // xyz, w = 1
    vec4 normal[3];   // xyz, w = 0
};

#ifdef __cplusplus
static_assert(sizeof(GpuTessPrimitive) == 96);
static_assert(sizeof(GpuPatchCoord) == 16);
static_assert(sizeof(GpuEvalParams) == 80 && offsetof(GpuEvalParams, outputOffset) == 16 &&
              offsetof(GpuEvalParams, outputStride) == 48);
static_assert(sizeof(GpuTessParams) == 96 && offsetof(GpuTessParams, viewport) == 64 &&
              offsetof(GpuTessParams, uniformLevel) == 80);
static_assert(sizeof(GpuTessVertex) == 64 && offsetof(GpuTessVertex, patchIndex) == 48);
static_assert(sizeof(vec4) == 16);
static_assert(QT_POINTS_QUINTIC_TRIANGLE == 21 && QT_POINTS_BB_SURFACE == 16 && QT_POINTS_BB_CURVE == 4 &&
              QT_POINTS_GREGORY_TRIANGLE == 24);
} // namespace quintess::gpu
#endif

#endif // QUINTESS_SHARED_H
