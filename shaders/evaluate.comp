// quintess — compute evaluator, control points through the patch table's storage buffers
// (quintess_buffers.glsl): one invocation per patch coordinate (recordEvaluatePatches,
// vk_evaluator.h, which prefers evaluate_texel.comp when the table has texel views).
// Specialization constants QUINTESS_SPEC_PATCH_TYPE / QUINTESS_SPEC_OUTPUT_MASK (quintess_shared.h); unset,
// one pipeline reads the patch type and the outputs from the push constants.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "quintess_shared.h"
#include "quintess_buffers.glsl"
#include "quintess_eval.glsl"

// One vec4 load per control point, at constant indices of cp.
void qtComputeFetch(uint patchType, uint patchIndex, out vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH]) {
#define QUINTESS_LOAD(i) cp[i] = qtControlPoints[qtControlIndices[base + uint(i)]];
    for (int i = 0; i < QUINTESS_MAX_POINTS_PER_PATCH; ++i) cp[i] = vec4(0.0);
    if (patchType == QUINTESS_PATCH_QUINTIC_TRIANGLE) {
        uint base = patchIndex * uint(QUINTESS_POINTS_QUINTIC_TRIANGLE);
        QUINTESS_LOAD(0) QUINTESS_LOAD(1) QUINTESS_LOAD(2) QUINTESS_LOAD(3) QUINTESS_LOAD(4) QUINTESS_LOAD(5) QUINTESS_LOAD(6)
        QUINTESS_LOAD(7) QUINTESS_LOAD(8) QUINTESS_LOAD(9) QUINTESS_LOAD(10) QUINTESS_LOAD(11) QUINTESS_LOAD(12) QUINTESS_LOAD(13)
        QUINTESS_LOAD(14) QUINTESS_LOAD(15) QUINTESS_LOAD(16) QUINTESS_LOAD(17) QUINTESS_LOAD(18) QUINTESS_LOAD(19) QUINTESS_LOAD(20)
    } else if (patchType == QUINTESS_PATCH_BB_SURFACE) {
        uint base = patchIndex * uint(QUINTESS_POINTS_BB_SURFACE);
        QUINTESS_LOAD(0) QUINTESS_LOAD(1) QUINTESS_LOAD(2) QUINTESS_LOAD(3) QUINTESS_LOAD(4) QUINTESS_LOAD(5) QUINTESS_LOAD(6) QUINTESS_LOAD(7)
        QUINTESS_LOAD(8) QUINTESS_LOAD(9) QUINTESS_LOAD(10) QUINTESS_LOAD(11) QUINTESS_LOAD(12) QUINTESS_LOAD(13) QUINTESS_LOAD(14) QUINTESS_LOAD(15)
    } else if (patchType == QUINTESS_PATCH_GREGORY_TRIANGLE) {
        uint base = patchIndex * uint(QUINTESS_POINTS_GREGORY_TRIANGLE);
        QUINTESS_LOAD(0) QUINTESS_LOAD(1) QUINTESS_LOAD(2) QUINTESS_LOAD(3) QUINTESS_LOAD(4) QUINTESS_LOAD(5) QUINTESS_LOAD(6) QUINTESS_LOAD(7)
        QUINTESS_LOAD(8) QUINTESS_LOAD(9) QUINTESS_LOAD(10) QUINTESS_LOAD(11) QUINTESS_LOAD(12) QUINTESS_LOAD(13) QUINTESS_LOAD(14) QUINTESS_LOAD(15)
        QUINTESS_LOAD(16) QUINTESS_LOAD(17) QUINTESS_LOAD(18) QUINTESS_LOAD(19) QUINTESS_LOAD(20) QUINTESS_LOAD(21) QUINTESS_LOAD(22) QUINTESS_LOAD(23)
    } else {
        uint base = patchIndex * uint(QUINTESS_POINTS_BB_CURVE);
        QUINTESS_LOAD(0) QUINTESS_LOAD(1) QUINTESS_LOAD(2) QUINTESS_LOAD(3)
    }
#undef QUINTESS_LOAD
}

#include "quintess_compute_main.glsl"
