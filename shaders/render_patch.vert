// quintess — vertex stage of the render pipelines: one "vertex" per patch, no attributes; the
// patch index travels as gl_VertexIndex instead of gl_PrimitiveID, because the renderer splits
// its draws (lavapipe corrupts large tessellated draws: recordPatchDraws, docs/LAVAPIPE.md) and
// gl_PrimitiveID restarts at 0 in every draw while gl_VertexIndex includes firstVertex. Past
// level 64 each patch is one vertex per sub-patch (tess.vert).
#version 450
#extension GL_GOOGLE_include_directive : require
#include "quintess_shared.h"
#include "render_shared.glsl"
#include "render_push.glsl"
#include "quintess_tess.glsl"
layout(location = 0) flat out uint qtVertexPatch;
layout(location = 1) flat out uint qtVertexSub;
void main() {
    uint subPatches = qtSubPatchCount(qtParams.patchType);
    qtVertexPatch = uint(gl_VertexIndex) / subPatches;
    qtVertexSub = uint(gl_VertexIndex) % subPatches;
    gl_Position = vec4(0.0);
}
