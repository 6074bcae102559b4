// quintess — tessellation control for every patch type: sets uniform or adaptive levels.
// One control-point output; the patch index comes from the vertex stage (tess.vert says why)
// and goes on to the evaluation stage as qtControlPatch.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "quintess_shared.h"
#include "quintess_buffers.glsl"
layout(push_constant) uniform QtTessPush { GpuTessParams qtParams; };
#include "quintess_tess.glsl"
#include "quintess_instances.glsl"
#include "quintess_cull.glsl"
#include "quintess_levels.glsl"

layout(vertices = 1) out;
layout(location = 0) flat in uint qtVertexPatch[];
layout(location = 1) flat in uint qtVertexInstance[];
layout(location = 2) flat in uint qtVertexSub[];
layout(location = 0) patch out uint qtControlPatch;
layout(location = 1) patch out uint qtControlInstance;
layout(location = 2) patch out uint qtControlSub; // the sub-patch (levels past 64: qtTessSplit)

// Control point i in world space (the instance's model matrix applied): culling and adaptive
// levels see each instance where it is drawn.
vec4 P(uint i) {
    return qtInstancePoint(qtVertexInstance[0],
                           qtControlPoints[qtControlIndices[qtVertexPatch[0] * qtPointsPerPatch(qtParams.patchType) + i]]);
}

void main() {
    gl_out[gl_InvocationID].gl_Position = vec4(0.0);
    qtControlPatch = qtVertexPatch[0];
    qtControlInstance = qtVertexInstance[0];
    qtControlSub = qtVertexSub[0];
    if (gl_InvocationID != 0) return;
    bool culled = false;
    if ((qtTessFlags() & QUINTESS_TESS_FLAG_FRUSTUM) != 0u) {
        uint outside = 63u;
        for (uint i = 0u; i < qtPointsPerPatch(qtParams.patchType); ++i) outside &= qtOutsideClipPlanes(P(i));
        culled = outside != 0u;
    }
    // Back faces: tested in object space (the eye brought there), on the raw control points; not
    // on a displaced surface, whose normals the patch's cone does not bound.
    if (!culled && (qtTessFlags() & QUINTESS_TESS_FLAG_BACK_FACES) != 0u &&
        QUINTESS_TESS_DISPLACEMENT_BOUND <= 0.0) {
        vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH];
        qtFetchPatch(qtParams.patchType, qtVertexPatch[0], cp);
        culled = qtBackFacing(qtParams.patchType, cp, qtObjectEye(qtVertexInstance[0]));
    }
    if (culled) { // outer level 0 discards the patch
        gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = gl_TessLevelOuter[2] = gl_TessLevelOuter[3] = 0.0;
        gl_TessLevelInner[0] = gl_TessLevelInner[1] = 0.0;
        return;
    }
    vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH];
    for (uint i = 0u; i < QUINTESS_MAX_POINTS_PER_PATCH; ++i) cp[i] = vec4(0.0);
    for (uint i = 0u; i < qtPointsPerPatch(qtParams.patchType); ++i) cp[i] = P(i);
    qtWriteLevels(qtParams.patchType, qtVertexSub[0], qtPatchEdgeLevels(qtParams.patchType, cp));
}
