// quintess — vertex stage of the tessellation pipelines: one "vertex" per patch, no attributes.
// The patch index travels as gl_VertexIndex, not gl_PrimitiveID: draws are split into batches
// (recordPatchDraws) and gl_PrimitiveID restarts at 0 in every draw, while gl_VertexIndex
// includes firstVertex.
#version 450
layout(location = 0) flat out uint qtVertexPatch;
layout(location = 1) flat out uint qtVertexInstance; // gl_InstanceIndex: the instance (quintess_instances.glsl)
void main() {
    qtVertexPatch = uint(gl_VertexIndex);
    qtVertexInstance = uint(gl_InstanceIndex);
    gl_Position = vec4(0.0);
}
