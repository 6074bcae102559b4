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

layout(vertices = 1) out;
layout(location = 0) flat in uint qtVertexPatch[];
layout(location = 4) patch out uint qtControlPatch;

uint gPatch;
vec4 P(uint i) { return qtControlPoints[qtControlIndices[gPatch * qtPointsPerPatch(qtParams.patchType) + i]]; }
// Quintic b_ijk with i = 5 - j - k (patch_table.h order).
vec4 Q(int j, int k) { return P(uint(k * (13 - k) / 2 + j)); }

void main() {
    gPatch = qtVertexPatch[0];
    gl_out[gl_InvocationID].gl_Position = vec4(0.0);
    qtControlPatch = gPatch;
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
