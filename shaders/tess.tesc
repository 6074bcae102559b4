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

layout(vertices = 1) out;
layout(location = 0) flat in uint qtVertexPatch[];
layout(location = 1) flat in uint qtVertexInstance[];
layout(location = 0) patch out uint qtControlPatch;
layout(location = 1) patch out uint qtControlInstance;

// Control point i in world space (the instance's model matrix applied): culling and adaptive
// levels see each instance where it is drawn.
vec4 P(uint i) {
    return qtInstancePoint(qtVertexInstance[0],
                           qtControlPoints[qtControlIndices[qtVertexPatch[0] * qtPointsPerPatch(qtParams.patchType) + i]]);
}
// Quintic b_ijk with i = 5 - j - k (patch_table.h order).
vec4 Q(int j, int k) { return P(uint(k * (13 - k) / 2 + j)); }

void main() {
    gl_out[gl_InvocationID].gl_Position = vec4(0.0);
    qtControlPatch = qtVertexPatch[0];
    qtControlInstance = qtVertexInstance[0];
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
    // Gregory triangles have the quintic's boundary curves (points 0..20 in the same order).
    if (qtParams.patchType == QUINTESS_PATCH_QUINTIC_TRIANGLE || qtParams.patchType == QUINTESS_PATCH_GREGORY_TRIANGLE) {
        float e0 = qtEdgeLevel6(Q(0, 0), Q(1, 0), Q(2, 0), Q(3, 0), Q(4, 0), Q(5, 0)); // v = 0
        float e1 = qtEdgeLevel6(Q(5, 0), Q(4, 1), Q(3, 2), Q(2, 3), Q(1, 4), Q(0, 5)); // u + v = 1
        float e2 = qtEdgeLevel6(Q(0, 5), Q(0, 4), Q(0, 3), Q(0, 2), Q(0, 1), Q(0, 0)); // u = 0
        gl_TessLevelOuter[0] = qtOddLevel(e2);
        gl_TessLevelOuter[1] = qtOddLevel(e0);
        gl_TessLevelOuter[2] = qtOddLevel(e1);
        gl_TessLevelInner[0] = qtOddLevel(max(e0, max(e1, e2)));
    } else if (qtParams.patchType == QUINTESS_PATCH_BB_SURFACE) {
        // A BB patch's boundary curve v = 0 is row 1 of its 4x4 points (BB(0) = (0,1,0,0)),
        // v = 1 is row 2, u = 0 column 1, u = 1 column 2: exactly the points the neighbour's
        // matching boundary uses.
        float u0 = qtEdgeLevel4(P(1), P(5), P(9), P(13));
        float v0 = qtEdgeLevel4(P(4), P(5), P(6), P(7));
        float u1 = qtEdgeLevel4(P(2), P(6), P(10), P(14));
        float v1 = qtEdgeLevel4(P(8), P(9), P(10), P(11));
        gl_TessLevelOuter[0] = qtOddLevel(u0);
        gl_TessLevelOuter[1] = qtOddLevel(v0);
        gl_TessLevelOuter[2] = qtOddLevel(u1);
        gl_TessLevelOuter[3] = qtOddLevel(v1);
        const vec2 inner = qtQuadInnerLevels(gl_TessLevelOuter[0], gl_TessLevelOuter[1], gl_TessLevelOuter[2], gl_TessLevelOuter[3]);
        gl_TessLevelInner[0] = inner.x;
        gl_TessLevelInner[1] = inner.y;
    } else {
        gl_TessLevelOuter[0] = 1.0;
        gl_TessLevelOuter[1] = qtEdgeLevel4(P(0), P(1), P(2), P(3));
    }
}
