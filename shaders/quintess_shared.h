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
using mat4 = glm::mat4;
#endif

// Points per patch, and patch type ids: the same numbers as PatchType in patch_table.h.
#define QUINTESS_POINTS_QUINTIC_TRIANGLE 21
#define QUINTESS_POINTS_BB_SURFACE 16
#define QUINTESS_POINTS_BB_CURVE 4
#define QUINTESS_POINTS_GREGORY_TRIANGLE 24
#define QUINTESS_MAX_POINTS_PER_PATCH 24
#define QUINTESS_PATCH_QUINTIC_TRIANGLE 1
#define QUINTESS_PATCH_BB_SURFACE 2
#define QUINTESS_PATCH_BB_CURVE 3
#define QUINTESS_PATCH_GREGORY_TRIANGLE 4

// Compute evaluator workgroup size (x).
#define QUINTESS_EVAL_WORKGROUP_SIZE 64

// Specialization constant ids of evaluate.comp and evaluate_texel.comp (uint each). 0, the
// default, means "read it from GpuEvalParams at run time" (one generic pipeline for everything);
// the evaluator specializes one pipeline per patch type and output mask, so that a CPU
// implementation does not execute the other patch types' code and the unrequested outputs.
#define QUINTESS_SPEC_PATCH_TYPE 0   // a QUINTESS_PATCH_* id, or 0
#define QUINTESS_SPEC_OUTPUT_MASK 1  // GpuEvalParams::outputMask, or 0

// Evaluator outputs: bit i of GpuEvalParams::outputMask enables output i, written to
// descriptor binding QUINTESS_BINDING_OUTPUT0 + i.
#define QUINTESS_OUTPUT_POSITION 0
#define QUINTESS_OUTPUT_DU 1
#define QUINTESS_OUTPUT_DV 2
#define QUINTESS_OUTPUT_NORMAL 3
#define QUINTESS_OUTPUT_DUU 4
#define QUINTESS_OUTPUT_DUV 5
#define QUINTESS_OUTPUT_DVV 6
#define QUINTESS_OUTPUT_COUNT 7

// Descriptor bindings (set 0) of the compute evaluator and the tessellation pipelines.
#define QUINTESS_BINDING_CONTROL_POINTS 0   // vec4 controlPoints[]  (homogeneous w*x, w*y, w*z, w)
#define QUINTESS_BINDING_CONTROL_INDICES 1  // uint controlIndices[] (pointsPerPatch per patch)
// evaluate_texel.comp binds the same two buffers as uniform texel buffers instead: bindings 0
// (R32G32B32A32_SFLOAT: one point per texel) and 1 (R32G32B32A32_UINT: four indices per texel;
// the buffer holds QUINTESS_INDEX_TEXEL_PADDING zero indices more, rounded up to whole texels, so
// that the six texels read for the last quintic patch exist).
#define QUINTESS_BINDING_COORDS 2           // GpuPatchCoord coords[]       (compute)
#define QUINTESS_BINDING_CAPTURE 2          // GpuTessCapture capture       (tessellation)
#define QUINTESS_BINDING_OUTPUT0 3          // float out_i[] for i < QUINTESS_OUTPUT_COUNT (compute)
#define QUINTESS_BINDING_COUNT_COMPUTE (QUINTESS_BINDING_OUTPUT0 + QUINTESS_OUTPUT_COUNT)
#define QUINTESS_BINDING_PRIMITIVES 3       // GpuTessPrimitives (tessellation, geometry-stage capture)
#define QUINTESS_BINDING_INSTANCES 4        // GpuTessInstance instances[] (tessellation; gl_InstanceIndex)
#define QUINTESS_INDEX_TEXEL_PADDING 8
// The edge table (shared edges, quintess_edges.glsl) follows the control indices and their
// padding in the same buffer, at the first multiple of 4 from patchCount * pointsPerPatch +
// QUINTESS_INDEX_TEXEL_PADDING: 4 entries per patch, one per local edge (triangles use 3), each
// neighbour patch << QUINTESS_EDGE_PATCH_SHIFT | QUINTESS_EDGE_CREASE (C0 join) | the neighbour's local edge,
// or QUINTESS_EDGE_NONE. The buffer's last two indices are QUINTESS_EDGE_TABLE_MAGIC and the table's first
// index, so that a stage finds it from the buffer's length alone.
#define QUINTESS_EDGE_NONE 0xffffffffu
#define QUINTESS_EDGE_CREASE 4u
#define QUINTESS_EDGE_PATCH_SHIFT 3
#define QUINTESS_EDGE_TABLE_MAGIC 0x45444745u

// Degenerate-normal test on the GPU: cross(du, dv) counts as vanishing when
// |du x dv|^2 <= QUINTESS_DEGENERATE_NORMAL_EPS * (|du|^2 + |dv|^2)^2. The CPU uses 1e-28, below
// float resolution; 1e-10 (sin of the angle between du and dv below ~1e-5) is the smallest
// threshold that float cancellation noise at an exactly collapsed corner reliably stays under.
#define QUINTESS_DEGENERATE_NORMAL_EPS 1e-10

// Gregory triangles: where l1 + l2 (the barycentric coordinates of the two other corners) is at
// most this, corner c's blend terms are 0, their limit there (the second derivatives have none
// and are 0 there by definition, as on the CPU). Far above float's smallest normal number, so
// that nothing in the blend is denormal.
#define QUINTESS_GREGORY_CORNER_EPS 1e-30

// Tessellation levels are clamped to [1, QUINTESS_TESS_MAX_LEVEL] (further clamped by the device).
#define QUINTESS_TESS_MAX_LEVEL 64.0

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
    uint outputOffset[QUINTESS_OUTPUT_COUNT];
    uint pad1;
    uint outputStride[QUINTESS_OUTPUT_COUNT];
    uint pad2;
};

/// Push constants of the compute evaluator's attribute kernel (evaluate_attributes.comp), one
/// dispatch per attribute: coordinate k's `components` values are written at
/// out[outputOffset + k * outputStride + 0..components); the attribute's values of patch p start
/// at values[valueOffset + p * pointsPerPatch * components] (PatchAttribute order).
struct GpuAttributeParams {
    uint coordCount;
    uint patchType;
    uint components;
    uint valueOffset;
    uint outputOffset;
    uint outputStride;
    uint pad0;
    uint pad1;
};

// Descriptor bindings (set 0) of evaluate_attributes.comp; 0 to 2 as the compute evaluator's.
#define QUINTESS_ATTRIBUTE_BINDING_VALUES 3  // float values[]: every attribute, GpuPatchTable::attributeValues
#define QUINTESS_ATTRIBUTE_BINDING_OUTPUT 4  // float out[]
#define QUINTESS_ATTRIBUTE_BINDING_COUNT 5

/// Push constants of the tessellation pipelines (vertex/tess control/tess eval stages).
struct GpuTessParams {
    vec4 viewProjRow0;   // rows of the column-vector matrix clip = M * (x, y, z, 1)
    vec4 viewProjRow1;
    vec4 viewProjRow2;
    vec4 viewProjRow3;
    vec4 viewport;       // width, height in pixels, QUINTESS_TESS_FLAG_* bits (an exact small integer in
                         // a float), displacement bound (world units, 0: none;
                         // GpuDisplacementHeader::bound)
    float uniformLevel;  // used when adaptivePixels <= 0
    float adaptivePixels;// target edge length in pixels; > 0 selects adaptive levels
    uint patchType;
    uint captureCapacity;// records the capture buffer holds; 0 disables capture
};

// Displacement mapping (quintess_displace.glsl) in the tessellation pipelines: set 0 binding
// QUINTESS_BINDING_TESS_ATTRIBUTES holds GpuPatchTable::attributeValues, binding
// QUINTESS_BINDING_DISPLACEMENT a GpuDisplacementHeader followed by width * height float heights
// (rows top to bottom, h = (R + G + B) / (3 * 255)); enabled = 0 draws undisplaced.
#define QUINTESS_BINDING_TESS_ATTRIBUTES 5
#define QUINTESS_BINDING_DISPLACEMENT 6

/// The header of the displacement buffer (displacement.h: a point moves by (h(uv) - mid) *
/// scale along its normal; uv is the attribute at uvOffset in the attribute values).
struct GpuDisplacementHeader {
    float scale;
    float mid;
    uint width;    // texels
    uint height;
    uint uvOffset; // first float of the attribute "uv" in the attribute values
    uint enabled;  // 0: no displacement
    float bound;   // |scale| * max |h - mid|: no point moves farther (adaptive levels)
    uint pad0;
};

// GpuTessParams::viewport.z bits (an exact small integer in a float).
#define QUINTESS_TESS_FLAG_FRUSTUM 1u     // the control stage culls patches outside the view frustum
#define QUINTESS_TESS_FLAG_INSTANCES 2u   // transform by instances[gl_InstanceIndex] (else: identity)
#define QUINTESS_TESS_FLAG_BACK_FACES 4u  // the control stage culls patches facing away from the eye
#define QUINTESS_TESS_FLAG_REVERSE_DEPTH 8u // nearer points have larger depth (reverse Z)
// Bits 8..15 of GpuTessParams::viewport.z: K - 1, for edge levels past 64. Each patch is then
// drawn as K x K sub-patches (K for curves) of level at most 63 each (quintess_tess.glsl).
#define QUINTESS_TESS_SPLIT_SHIFT 8u
#define QUINTESS_TESS_MAX_SPLIT 16u

/// One instance of a tessellated draw (binding QUINTESS_BINDING_INSTANCES, indexed by
/// gl_InstanceIndex): object -> world, and the matrix that maps object normals to world normals
/// (the inverse transpose of model's upper 3x3, in the upper 3x3 of `normal`; the rest unused).
/// Column-major, as glm and GLSL store a mat4.
struct GpuTessInstance {
    mat4 model;
    mat4 normal;
};

// The evaluation stages' outputs to a caller's fragment stage (docs/RENDERER.md). 0 and 1 are
// the world position and unit normal, 4 onwards the caller's own (QUINTESS_TESE_FIRST_FREE_LOCATION),
// these the tangent frame and the patch coordinate (2 and 3 belong to the capture stages).
#define QUINTESS_TESE_LOCATION_POSITION 0     // vec3 world position
#define QUINTESS_TESE_LOCATION_NORMAL 1       // vec3 world unit normal
#define QUINTESS_TESE_LOCATION_DU 12          // vec3 world dP/du
#define QUINTESS_TESE_LOCATION_DV 13          // vec3 world dP/dv (0 for curves)
#define QUINTESS_TESE_LOCATION_PATCH 14       // flat uint patch index
#define QUINTESS_TESE_LOCATION_UV 15          // vec2 (u, v) in the patch (patch_table.h convention)

/// What the tessellation evaluation stage produced for one vertex (one record per TES
/// invocation; an implementation may run the TES more than once per vertex).
struct GpuTessVertex {
    vec4 position;  // xyz, w = 1
    vec4 normal;    // unit geometric normal xyz, w = 0
    vec4 tessCoord; // gl_TessCoord xyz as the hardware gave it, w unused
    vec4 du, dv;        // first partial derivatives xyz (dv = 0 for curves), w = 0
    vec4 duu, duv, dvv; // second partial derivatives xyz (duv, dvv = 0 for curves), w = 0
    uint patchIndex;// gl_PrimitiveID
    float u;        // our patch parameters (patch_table.h convention)
    float v;
    uint pad0;
};

/// One primitive the tessellator produced, as the geometry capture stage saw it
/// (tess_capture.geom: triangles; tess_capture_lines.geom: segments, corner 2 unused). The
/// capture buffer is {uint count; uint capacity; uint pad[2]; GpuTessPrimitive primitives[];}.
struct GpuTessPrimitive {
    vec4 position[3];  // xyz, w = 1
    vec4 normal[3];    // xyz, w = 0
    vec4 tessCoord[3]; // gl_TessCoord of each corner, w = 0
    uint patchIndex;   // the patch the primitive belongs to
    uint pad0, pad1, pad2;
};

// ---- The compute construction of a pose (quintess_pose.glsl, vk_pose.h) ----
// The local G1 construction's five passes, one stage (quintess_pose_<pass>.comp) and dispatch
// each, in this order, one invocation per item: sectors, vertices (the Fitted rule's data and
// the copy of the vertices into the control points), edge ends, edges (boundary curves),
// half-edges (the rows next to the patch edges).
#define QUINTESS_POSE_WORKGROUP_SIZE 64
#define QUINTESS_POSE_PASS_SECTORS 0
#define QUINTESS_POSE_PASS_VERTICES 1
#define QUINTESS_POSE_PASS_ENDS 2
#define QUINTESS_POSE_PASS_CURVES 3
#define QUINTESS_POSE_PASS_ROWS 4
#define QUINTESS_POSE_PASS_COUNT 5
// Specialization constant ids of the passes' stages (uint each).
#define QUINTESS_SPEC_POSE_NORMALS 0  // a QUINTESS_POSE_NORMALS_* id
#define QUINTESS_SPEC_POSE_FITTED 1   // 1: Fitted tangent lengths, 0: Arc
// How a pose's sector normals are obtained (the numbers of g1::PoseNormals).
#define QUINTESS_POSE_NORMALS_ANGLE 0
#define QUINTESS_POSE_NORMALS_AREA 1
#define QUINTESS_POSE_NORMALS_SPHERE 2
#define QUINTESS_POSE_NORMALS_GIVEN 3  // read from the corner normal buffer
// GpuPoseEnd::flags (the bits of g1::EdgeEnd::flags).
#define QUINTESS_POSE_END_G1 1u      // interior, not a crease: the Fitted rule applies
#define QUINTESS_POSE_END_FROZEN 2u  // direction frozen in the sector frame (spread fans)
// GpuPoseSector::firstFoldedCorner of a sector without folds.
#define QUINTESS_POSE_NO_CORNER 0xffffffffu
// Constants of the construction, shared by the CPU passes (g1_local_pose.cpp) and the shader:
// the Fitted rule's noise floor (a fraction of the mean elevation, a multiple of the angle
// between the two normals), its umbilic spread limit and its largest factor; the cross product
// of two unit normals below which an edge end takes the projected chord, not the crease line.
#define QUINTESS_POSE_EPS_FRACTION 0.1
#define QUINTESS_POSE_EPS_DISAGREEMENT 2.0
#define QUINTESS_POSE_SPREAD_LIMIT 0.25
#define QUINTESS_POSE_MAX_FACTOR 1.25
#define QUINTESS_POSE_CREASE_CROSS 1e-10

// Descriptor bindings (set 0) of the passes: the plan (uploaded once), the pose's inputs,
// the scratch of one pose, and the patch table's control points.
#define QUINTESS_POSE_BINDING_PLAN 0            // uint plan[]: LocalPlan's index arrays (GpuPoseParams sections)
#define QUINTESS_POSE_BINDING_TILTS 1           // vec4 sectorTilt[]
#define QUINTESS_POSE_BINDING_ENDS 2            // GpuPoseEnd ends[]
#define QUINTESS_POSE_BINDING_POSITIONS 3       // float positions[] (xyz at offset + i * stride)
#define QUINTESS_POSE_BINDING_NORMALS 4         // float cornerNormals[] (QUINTESS_POSE_NORMALS_GIVEN only)
#define QUINTESS_POSE_BINDING_SECTORS 5         // GpuPoseSector sectors[]
#define QUINTESS_POSE_BINDING_VERTEX_FIT 6      // vec2 vertexFit[] (eps, umbilic weight; Fitted only)
#define QUINTESS_POSE_BINDING_TANGENTS 7        // vec4 tangent[]: per edge end, c1 - c0 (w = 0)
#define QUINTESS_POSE_BINDING_CONTROL_POINTS 8  // vec4 controlPoints[] of the GpuPatchTable
#define QUINTESS_POSE_BINDING_COUNT 9

/// An edge end of the plan (g1::EdgeEnd with its frozen direction).
struct GpuPoseEnd {
    uint vertex;       // this end's vertex
    uint other;        // the curve's other end
    uint sector;       // sector of the corner on the canonical half-edge's side
    uint otherSector;  // the twin's side (== sector unless the edge is a crease)
    uint flags;        // QUINTESS_POSE_END_*
    float frozenX;     // QUINTESS_POSE_END_FROZEN: the direction in the sector's frame
    float frozenY;
    uint pad0;
};

/// A sector of one pose (scratch of the sectors pass, read by the later passes).
struct GpuPoseSector {
    vec4 normal;             // xyz: the sector normal (tilted where planned)
    vec4 x;                  // xyz: the frame's first axis (the first chord, projected)
    vec4 reference;          // xyz: the sphere-exact normal (Fitted rule only)
    uint foldedCorners;      // corners whose triangle faces away from the normal
    uint firstFoldedCorner;  // the first of them (QUINTESS_POSE_NO_CORNER: none)
    uint pad0;
    uint pad1;
};

/// Push constants of the passes. The plan buffer holds LocalPlan's index arrays one
/// after the other; each section member is where its array starts (in uints).
struct GpuPoseParams {
    uint first;           // the first item of this dispatch
    uint count;           // items of this dispatch
    uint vertexCount;
    uint edgeCount;
    uint positionOffset;  // floats, as GpuBufferDescriptor
    uint positionStride;
    uint normalOffset;
    uint normalStride;
    uint triangles;       // 3 per face
    uint edgeOf;          // per half-edge
    uint canonical;       // per edge
    uint cornerSector;    // per corner
    uint sectorStart;     // sectorCount + 1
    uint sectorCorner;    // per corner, grouped by sector
    uint vertexStart;     // vertexCount + 1
    uint vertexCorner;    // per corner, grouped by vertex
    uint vertexExcluded;  // per vertex
    uint pad0;
    uint pad1;
    uint pad2;
};

#ifdef __cplusplus
static_assert(sizeof(GpuPoseEnd) == 32 && offsetof(GpuPoseEnd, frozenX) == 20);
static_assert(sizeof(GpuPoseSector) == 64 && offsetof(GpuPoseSector, foldedCorners) == 48);
static_assert(sizeof(GpuPoseParams) == 80 && offsetof(GpuPoseParams, triangles) == 32);
#endif

#ifdef __cplusplus
static_assert(sizeof(GpuTessPrimitive) == 160 && offsetof(GpuTessPrimitive, patchIndex) == 144);
static_assert(sizeof(GpuPatchCoord) == 16);
static_assert(sizeof(GpuEvalParams) == 80 && offsetof(GpuEvalParams, outputOffset) == 16 &&
              offsetof(GpuEvalParams, outputStride) == 48);
static_assert(sizeof(GpuAttributeParams) == 32);
static_assert(sizeof(GpuTessParams) == 96 && offsetof(GpuTessParams, viewport) == 64 &&
              offsetof(GpuTessParams, uniformLevel) == 80);
static_assert(sizeof(GpuTessInstance) == 128 && offsetof(GpuTessInstance, normal) == 64);
static_assert(sizeof(GpuTessVertex) == 144 && offsetof(GpuTessVertex, du) == 48 &&
              offsetof(GpuTessVertex, dvv) == 112 && offsetof(GpuTessVertex, patchIndex) == 128);
static_assert(sizeof(GpuDisplacementHeader) == 32);
static_assert(sizeof(vec4) == 16);
static_assert(QUINTESS_POINTS_QUINTIC_TRIANGLE == 21 && QUINTESS_POINTS_BB_SURFACE == 16 && QUINTESS_POINTS_BB_CURVE == 4 &&
              QUINTESS_POINTS_GREGORY_TRIANGLE == 24);
} // namespace quintess::gpu
#endif

#endif // QUINTESS_SHARED_H
