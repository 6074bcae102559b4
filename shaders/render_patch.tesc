// quintess — tessellation control of the render pipelines: tess.tesc's levels (uniform, or
// crack-free adaptive from the edges' boundary control points, quintess_tess.glsl), with the
// patch index taken from the vertex stage (render_patch.vert says why) and passed on per patch.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "quintess_shared.h"
#include "render_shared.glsl"
#include "quintess_buffers.glsl"
#include "render_push.glsl"
#include "quintess_tess.glsl"
#include "quintess_levels.glsl"

layout(vertices = 1) out;
layout(location = 0) flat in uint qtVertexPatch[];
layout(location = 1) flat in uint qtVertexSub[];
layout(location = 4) patch out uint qtControlPatch;
layout(location = 5) patch out uint qtControlSub; // the sub-patch (levels past 64: qtTessSplit)

uint gPatch;
vec4 P(uint i) { return qtControlPoints[qtControlIndices[gPatch * qtPointsPerPatch(qtParams.patchType) + i]]; }

void main() {
    gPatch = qtVertexPatch[0];
    gl_out[gl_InvocationID].gl_Position = vec4(0.0);
    qtControlPatch = gPatch;
    qtControlSub = qtVertexSub[0];
    vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH];
    for (uint i = 0u; i < QUINTESS_MAX_POINTS_PER_PATCH; ++i) cp[i] = vec4(0.0);
    for (uint i = 0u; i < qtPointsPerPatch(qtParams.patchType); ++i) cp[i] = P(i);
    qtWriteLevels(qtParams.patchType, qtVertexSub[0], qtPatchEdgeLevels(qtParams.patchType, cp));
}
