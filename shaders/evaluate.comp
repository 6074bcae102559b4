// quintess — compute evaluator: one invocation per patch coordinate (host/src/vk/gpu_evaluator.cpp).
#version 450
#extension GL_GOOGLE_include_directive : require
#include "quintess_shared.h"
#include "quintess_buffers.glsl"
#include "quintess_eval.glsl"

layout(local_size_x = QT_EVAL_WORKGROUP_SIZE) in;

layout(push_constant) uniform QtEvalPush {
    GpuEvalParams params;
};

layout(std430, set = 0, binding = QT_BINDING_COORDS) readonly buffer QtCoords {
    GpuPatchCoord coords[];
};
layout(std430, set = 0, binding = QT_BINDING_OUTPUT0) writeonly buffer QtOut0 { float out0[]; };
layout(std430, set = 0, binding = QT_BINDING_OUTPUT0 + 1) writeonly buffer QtOut1 { float out1[]; };
layout(std430, set = 0, binding = QT_BINDING_OUTPUT0 + 2) writeonly buffer QtOut2 { float out2[]; };
layout(std430, set = 0, binding = QT_BINDING_OUTPUT0 + 3) writeonly buffer QtOut3 { float out3[]; };
layout(std430, set = 0, binding = QT_BINDING_OUTPUT0 + 4) writeonly buffer QtOut4 { float out4[]; };
layout(std430, set = 0, binding = QT_BINDING_OUTPUT0 + 5) writeonly buffer QtOut5 { float out5[]; };
layout(std430, set = 0, binding = QT_BINDING_OUTPUT0 + 6) writeonly buffer QtOut6 { float out6[]; };

// GLSL cannot index an array of differently named buffers: one macro per output.
#define QT_WRITE(i, buf, value)                                                   \
    if ((params.outputMask & (1u << i)) != 0u) {                                  \
        uint at = params.outputOffset[i] + k * params.outputStride[i];            \
        buf[at] = value.x; buf[at + 1] = value.y; buf[at + 2] = value.z;          \
    }

void main() {
    uint k = gl_GlobalInvocationID.x;
    if (k >= params.coordCount) return;
    GpuPatchCoord c = coords[k];
    vec4 cp[QT_MAX_POINTS_PER_PATCH];
    qtFetchPatch(params.patchType, c.patchIndex, cp);
    QtSample s = qtEvaluate(params.patchType, cp, c.u, c.v);
    QT_WRITE(QT_OUTPUT_POSITION, out0, s.position)
    QT_WRITE(QT_OUTPUT_DU, out1, s.du)
    QT_WRITE(QT_OUTPUT_DV, out2, s.dv)
    QT_WRITE(QT_OUTPUT_NORMAL, out3, s.normal)
    QT_WRITE(QT_OUTPUT_DUU, out4, s.duu)
    QT_WRITE(QT_OUTPUT_DUV, out5, s.duv)
    QT_WRITE(QT_OUTPUT_DVV, out6, s.dvv)
}
