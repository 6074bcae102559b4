// quintess — compute evaluator, control points through the patch table's storage buffers
// (quintess_buffers.glsl): one invocation per patch coordinate (recordEvaluatePatches,
// vk_evaluator.h, which prefers evaluate_texel.comp when the table has texel views).
// Specialization constants QT_SPEC_PATCH_TYPE / QT_SPEC_OUTPUT_MASK (quintess_shared.h); unset,
// one pipeline reads the patch type and the outputs from the push constants.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "quintess_shared.h"
#include "quintess_buffers.glsl"
#include "quintess_eval.glsl"

// One vec4 load per control point, at constant indices of cp.
void qtComputeFetch(uint patchType, uint patchIndex, out vec4 cp[QT_MAX_POINTS_PER_PATCH]) {
#define QT_LOAD(i) cp[i] = qtControlPoints[qtControlIndices[base + uint(i)]];
    for (int i = 0; i < QT_MAX_POINTS_PER_PATCH; ++i) cp[i] = vec4(0.0);
    if (patchType == QT_PATCH_QUINTIC_TRIANGLE) {
        uint base = patchIndex * uint(QT_POINTS_QUINTIC_TRIANGLE);
        QT_LOAD(0) QT_LOAD(1) QT_LOAD(2) QT_LOAD(3) QT_LOAD(4) QT_LOAD(5) QT_LOAD(6)
        QT_LOAD(7) QT_LOAD(8) QT_LOAD(9) QT_LOAD(10) QT_LOAD(11) QT_LOAD(12) QT_LOAD(13)
        QT_LOAD(14) QT_LOAD(15) QT_LOAD(16) QT_LOAD(17) QT_LOAD(18) QT_LOAD(19) QT_LOAD(20)
    } else if (patchType == QT_PATCH_BB_SURFACE) {
        uint base = patchIndex * uint(QT_POINTS_BB_SURFACE);
        QT_LOAD(0) QT_LOAD(1) QT_LOAD(2) QT_LOAD(3) QT_LOAD(4) QT_LOAD(5) QT_LOAD(6) QT_LOAD(7)
        QT_LOAD(8) QT_LOAD(9) QT_LOAD(10) QT_LOAD(11) QT_LOAD(12) QT_LOAD(13) QT_LOAD(14) QT_LOAD(15)
    } else if (patchType == QT_PATCH_GREGORY_TRIANGLE) {
        uint base = patchIndex * uint(QT_POINTS_GREGORY_TRIANGLE);
        QT_LOAD(0) QT_LOAD(1) QT_LOAD(2) QT_LOAD(3) QT_LOAD(4) QT_LOAD(5) QT_LOAD(6) QT_LOAD(7)
        QT_LOAD(8) QT_LOAD(9) QT_LOAD(10) QT_LOAD(11) QT_LOAD(12) QT_LOAD(13) QT_LOAD(14) QT_LOAD(15)
        QT_LOAD(16) QT_LOAD(17) QT_LOAD(18) QT_LOAD(19) QT_LOAD(20) QT_LOAD(21) QT_LOAD(22) QT_LOAD(23)
    } else {
        uint base = patchIndex * uint(QT_POINTS_BB_CURVE);
        QT_LOAD(0) QT_LOAD(1) QT_LOAD(2) QT_LOAD(3)
    }
#undef QT_LOAD
}

#include "quintess_compute_main.glsl"
