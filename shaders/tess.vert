// quintess — vertex stage of the tessellation pipelines: one "vertex" per patch, no attributes.
// The patch index travels as gl_VertexIndex, not gl_PrimitiveID: draws are split into batches
// (recordPatchDraws) and gl_PrimitiveID restarts at 0 in every draw, while gl_VertexIndex
// includes firstVertex.
#version 450
layout(location = 0) flat out uint qtVertexPatch;
void main() {
    qtVertexPatch = uint(gl_VertexIndex);
    gl_Position = vec4(0.0);
}
