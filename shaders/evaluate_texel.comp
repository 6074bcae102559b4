// quintess — compute evaluator, control points and indices through uniform texel buffers (the
// views GpuPatchTable::controlPointTexels / controlIndexTexels; quintess_shared.h describes
// them). The same interface and results as evaluate.comp otherwise. Why a second stage: a CPU
// implementation fetches texels with plain vector loads, while it reads storage buffers one lane
// at a time with bounds checks (docs/PERFORMANCE.md: the gain on lavapipe).
#version 450
#extension GL_GOOGLE_include_directive : require
#include "quintess_shared.h"
#include "quintess_eval.glsl"

layout(set = 0, binding = QUINTESS_BINDING_CONTROL_POINTS) uniform samplerBuffer qtControlPointTexels;
layout(set = 0, binding = QUINTESS_BINDING_CONTROL_INDICES) uniform usamplerBuffer qtControlIndexTexels;

// Four consecutive indices from index 4 * q + r (r < 4): texels q and q + 1 shifted by r.
uvec4 qtIndices4(uvec4 a, uvec4 b, uint r) {
    return r == 0u ? a : r == 1u ? uvec4(a.yzw, b.x) : r == 2u ? uvec4(a.zw, b.xy) : uvec4(a.w, b.xyz);
}

void qtComputeFetch(uint patchType, uint patchIndex, out vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH]) {
#define QUINTESS_TEXEL(q) texelFetch(qtControlIndexTexels, int(q))
#define QUINTESS_POINT(i, index) cp[i] = texelFetch(qtControlPointTexels, int(index));
#define QUINTESS_POINTS4(i, ids) QUINTESS_POINT(i, ids.x) QUINTESS_POINT(i + 1, ids.y) QUINTESS_POINT(i + 2, ids.z) QUINTESS_POINT(i + 3, ids.w)
    for (int i = 0; i < QUINTESS_MAX_POINTS_PER_PATCH; ++i) cp[i] = vec4(0.0);
    if (patchType == QUINTESS_PATCH_QUINTIC_TRIANGLE) {
        // 21 indices from 21 * patchIndex = 4 * q + r: texels q .. q + 5 (index 20 is component r
        // of texel q + 5; the last patch's may lie in the padding).
        uint first = patchIndex * uint(QUINTESS_POINTS_QUINTIC_TRIANGLE);
        uint q = first >> 2u, r = first & 3u;
        uvec4 t0 = QUINTESS_TEXEL(q), t1 = QUINTESS_TEXEL(q + 1u), t2 = QUINTESS_TEXEL(q + 2u), t3 = QUINTESS_TEXEL(q + 3u),
              t4 = QUINTESS_TEXEL(q + 4u), t5 = QUINTESS_TEXEL(q + 5u);
        uvec4 i0 = qtIndices4(t0, t1, r), i1 = qtIndices4(t1, t2, r), i2 = qtIndices4(t2, t3, r),
              i3 = qtIndices4(t3, t4, r), i4 = qtIndices4(t4, t5, r);
        uint i20 = qtIndices4(t5, t5, r).x;
        QUINTESS_POINTS4(0, i0) QUINTESS_POINTS4(4, i1) QUINTESS_POINTS4(8, i2) QUINTESS_POINTS4(12, i3) QUINTESS_POINTS4(16, i4)
        QUINTESS_POINT(20, i20)
    } else if (patchType == QUINTESS_PATCH_BB_SURFACE) {
        uint q = patchIndex * uint(QUINTESS_POINTS_BB_SURFACE / 4); // 16 indices: four whole texels
        uvec4 i0 = QUINTESS_TEXEL(q), i1 = QUINTESS_TEXEL(q + 1u), i2 = QUINTESS_TEXEL(q + 2u), i3 = QUINTESS_TEXEL(q + 3u);
        QUINTESS_POINTS4(0, i0) QUINTESS_POINTS4(4, i1) QUINTESS_POINTS4(8, i2) QUINTESS_POINTS4(12, i3)
    } else if (patchType == QUINTESS_PATCH_GREGORY_TRIANGLE) {
        uint q = patchIndex * uint(QUINTESS_POINTS_GREGORY_TRIANGLE / 4); // 24 indices: six whole texels
        uvec4 i0 = QUINTESS_TEXEL(q), i1 = QUINTESS_TEXEL(q + 1u), i2 = QUINTESS_TEXEL(q + 2u), i3 = QUINTESS_TEXEL(q + 3u),
              i4 = QUINTESS_TEXEL(q + 4u), i5 = QUINTESS_TEXEL(q + 5u);
        QUINTESS_POINTS4(0, i0) QUINTESS_POINTS4(4, i1) QUINTESS_POINTS4(8, i2) QUINTESS_POINTS4(12, i3) QUINTESS_POINTS4(16, i4)
        QUINTESS_POINTS4(20, i5)
    } else {
        uvec4 i0 = QUINTESS_TEXEL(patchIndex); // 4 indices: one texel
        QUINTESS_POINTS4(0, i0)
    }
#undef QUINTESS_POINTS4
#undef QUINTESS_POINT
#undef QUINTESS_TEXEL
}

#include "quintess_compute_main.glsl"
