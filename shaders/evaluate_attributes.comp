// quintess — compute evaluator of one patch attribute (PatchAttribute): one invocation per patch
// coordinate (recordEvaluatePatches, vk_evaluator.h). Triangle patches interpolate their corner
// values linearly (barycentric); BB surfaces and curves with their rational basis, the control
// point weights normalised, as the CPU evaluator (evaluateAttribute) does.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "quintess_shared.h"
#include "quintess_buffers.glsl"
#include "quintess_eval.glsl"

layout(local_size_x = QT_EVAL_WORKGROUP_SIZE) in;

layout(push_constant) uniform QtAttributePush {
    GpuAttributeParams params;
};

// GpuPatchCoord {uint patchIndex; float u, v; uint pad;} read as one uvec4.
layout(std430, set = 0, binding = QT_BINDING_COORDS) readonly buffer QtCoords { uvec4 qtCoords[]; };
layout(std430, set = 0, binding = QT_ATTRIBUTE_BINDING_VALUES) readonly buffer QtValues { float qtValues[]; };
layout(std430, set = 0, binding = QT_ATTRIBUTE_BINDING_OUTPUT) writeonly buffer QtOut { float qtOut[]; };

void main() {
    uint k = gl_GlobalInvocationID.x;
    if (k >= params.coordCount) return;
    uvec4 c = qtCoords[k];
    uint patchIndex = c.x;
    float u = uintBitsToFloat(c.y), v = uintBitsToFloat(c.z);
    float weights[16];
    uint n;
    if (params.patchType == QT_PATCH_QUINTIC_TRIANGLE || params.patchType == QT_PATCH_GREGORY_TRIANGLE) {
        n = 3u;
        weights[0] = 1.0 - u - v;
        weights[1] = u;
        weights[2] = v;
    } else {
        vec4 bu, bu1, bu2, bv, bv1, bv2;
        qtBBBasis(u, bu, bu1, bu2);
        n = params.patchType == QT_PATCH_BB_CURVE ? 4u : 16u;
        if (n == 4u) {
            for (int i = 0; i < 4; ++i) weights[i] = bu[i];
        } else {
            qtBBBasis(v, bv, bv1, bv2);
            for (int row = 0; row < 4; ++row)
                for (int col = 0; col < 4; ++col) weights[4 * row + col] = bv[row] * bu[col];
        }
        // Rational: the control point weights, normalised, as for the positions.
        float sum = 0.0;
        for (uint i = 0u; i < n; ++i) {
            weights[i] *= qtControlPoints[qtControlIndices[patchIndex * n + i]].w;
            sum += weights[i];
        }
        for (uint i = 0u; i < n; ++i) weights[i] /= sum;
    }
    uint base = params.valueOffset + patchIndex * n * params.components;
    uint at = params.outputOffset + k * params.outputStride;
    for (uint j = 0u; j < params.components; ++j) {
        float value = 0.0;
        for (uint i = 0u; i < n; ++i) value += weights[i] * qtValues[base + i * params.components + j];
        qtOut[at + j] = value;
    }
}
