// quintess — vertex stage of the tessellation pipelines: one "vertex" per patch, no attributes.
// The patch index travels as gl_VertexIndex, not gl_PrimitiveID: draws are split into batches
// (recordPatchDraws) and gl_PrimitiveID restarts at 0 in every draw, while gl_VertexIndex
// includes firstVertex. Past level 64 each patch is several vertices, one per sub-patch
// (qtTessSplit): vertex patch * qtSubPatchCount + sub.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "quintess_shared.h"
layout(push_constant) uniform QtTessPush { GpuTessParams qtParams; };
#include "quintess_tess.glsl"
layout(location = 0) flat out uint qtVertexPatch;
layout(location = 1) flat out uint qtVertexInstance; // gl_InstanceIndex: the instance (quintess_instances.glsl)
layout(location = 2) flat out uint qtVertexSub;
void main() {
    uint subPatches = qtSubPatchCount(qtParams.patchType);
    qtVertexPatch = uint(gl_VertexIndex) / subPatches;
    qtVertexSub = uint(gl_VertexIndex) % subPatches;
    qtVertexInstance = uint(gl_InstanceIndex);
    gl_Position = vec4(0.0);
}
