// quintess — the renderer's constants and push-constant layout, shared by C++
// (host/src/render) and the render_* shaders. Included after quintess_shared.h.
//
// Push constants: GpuTessParams (quintess_shared.h, what tess.tesc reads) at offset 0, then
// GpuRenderParams at offset QUINTESS_RENDER_PARAMS_OFFSET; one range for every stage.
//
// Descriptor set 0 of the render pipelines (storage buffers only):
//   0 QUINTESS_BINDING_CONTROL_POINTS   vec4 controlPoints[]  (patch table)
//   1 QUINTESS_BINDING_CONTROL_INDICES  uint controlIndices[] (patch table)
//   2 QUINTESS_RENDER_BINDING_EDGE_JUMP float edgeJump[patch][3 edges][QUINTESS_RENDER_EDGE_SAMPLES]:
//                                 angle (radians) between the normals of the two patches along
//                                 each edge, from the CPU reference evaluator; < 0: no
//                                 neighbour (boundary) or a crease
//   3 QUINTESS_RENDER_BINDING_LINES     vec4 lineVertices[] (control net, LINE_LIST, homogeneous)
//   4 QUINTESS_RENDER_BINDING_ATTRIBUTES float attributeValues[] (GpuPatchTable::attributeValues;
//                                 quintess_attributes.glsl)
//   5 QUINTESS_RENDER_BINDING_TEXTURE   uint texels[] (RGBA8, r in the low byte, rows top to bottom)
//   6 QUINTESS_RENDER_BINDING_DISPLACEMENT GpuDisplacementHeader, float heights[] (quintess_displace.glsl)
#ifndef QUINTESS_RENDER_SHARED_GLSL
#define QUINTESS_RENDER_SHARED_GLSL

#ifdef __cplusplus
namespace quintess::gpu {
#endif

#define QUINTESS_RENDER_BINDING_EDGE_JUMP 2
#define QUINTESS_RENDER_BINDING_LINES 3
#define QUINTESS_RENDER_BINDING_ATTRIBUTES 4
#define QUINTESS_RENDER_BINDING_TEXTURE 5
#define QUINTESS_RENDER_BINDING_DISPLACEMENT 6
#define QUINTESS_RENDER_BINDING_COUNT 7

// Samples of the normal jump along each triangle patch edge (edge parameter t = i / (N - 1)
// from corner e to corner (e+1)%3, patch_table.h numbering).
#define QUINTESS_RENDER_EDGE_SAMPLES 17

// Shading modes (RenderShading in render.h has the same numbers, checked by static_asserts).
#define QUINTESS_SHADE_LIT 0
#define QUINTESS_SHADE_NORMALS 1
#define QUINTESS_SHADE_ZEBRA 2
#define QUINTESS_SHADE_ISOPHOTES 3
#define QUINTESS_SHADE_MEAN_CURVATURE 4
#define QUINTESS_SHADE_GAUSSIAN_CURVATURE 5
#define QUINTESS_SHADE_G1_ERROR 6
#define QUINTESS_SHADE_PATCH_ID 7
#define QUINTESS_SHADE_FLAT_COLOR 8 // overlays: GpuRenderParams::color, unlit
#define QUINTESS_SHADE_UV 9         // a checker of the attribute "uv", lit
#define QUINTESS_SHADE_COLOR 10     // the attribute "color", lit
#define QUINTESS_SHADE_TEXTURE 11   // the texture's colour through "uv", lit

// GpuRenderParams::flags
#define QUINTESS_RENDER_FLAG_PATCH_EDGES 1u // darken the patch boundaries (the mesh edges)

#define QUINTESS_RENDER_PARAMS_OFFSET 96

// Stripe counts over 180 degrees of the zebra and isophote modes.
#define QUINTESS_ZEBRA_STRIPES 6.0
#define QUINTESS_ISOPHOTE_LINES 10.0

// 32 bytes, so that GpuTessParams + GpuRenderParams fit the 128 bytes of push constants every
// device offers (lavapipe offers no more). Everything camera-dependent (eye, light, the zebra
// environment) is derived from GpuTessParams' matrix in the shaders (render_camera.glsl).
struct GpuRenderParams {
    vec4 value;        // QUINTESS_SHADE_FLAT_COLOR: rgba; curvature modes: (value at the map's low
                       // end, at its high end, 0, 0); g1-error: (log10 angle at the low end,
                       // at the high end, band width in pixels, 0); uv, color, texture:
                       // uint bits of (uv offset, colour offset, colour components,
                       // texture width | height << 16), offsets into attributeValues
    uint shading;      // QUINTESS_SHADE_*
    uint flags;        // QUINTESS_RENDER_FLAG_*
    float depthOffset; // subtracted from clip z * w: pulls overlays towards the eye
    uint baseColor;    // RGBA8 (r in the low byte) of the lit modes
};

#ifdef __cplusplus
static_assert(sizeof(GpuRenderParams) == 32);
static_assert(QUINTESS_RENDER_PARAMS_OFFSET == sizeof(GpuTessParams));
} // namespace quintess::gpu
#endif

#endif // QUINTESS_RENDER_SHARED_GLSL
