// quintess — vertex stage of the tessellation pipelines: one "vertex" per patch, no attributes.
// Control points are fetched from storage buffers in the later stages, by gl_PrimitiveID.
#version 450
void main() { gl_Position = vec4(0.0); }
