// quintess — vertex stage of the render pipelines: one "vertex" per patch, no attributes; the
// patch index travels as gl_VertexIndex instead of gl_PrimitiveID, because the renderer splits
// its draws (lavapipe corrupts large tessellated draws: recordPatchDraws, docs/LAVAPIPE.md) and
// gl_PrimitiveID restarts at 0 in every draw while gl_VertexIndex includes firstVertex.
#version 450
layout(location = 0) flat out uint qtVertexPatch;
void main() {
    qtVertexPatch = uint(gl_VertexIndex);
    gl_Position = vec4(0.0);
}
