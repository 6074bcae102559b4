// quintess — overlay lines (control net): LINE_LIST vertices read from a storage buffer by
// gl_VertexIndex (homogeneous points, divided here), no vertex attributes.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "quintess_shared.h"
#include "render_shared.glsl"
#include "render_push.glsl"
#include "quintess_tess.glsl"

layout(std430, set = 0, binding = QUINTESS_RENDER_BINDING_LINES) readonly buffer QtLineVertices {
    vec4 qtLineVertices[];
};

layout(location = 0) out vec3 qtWorldPosition;
layout(location = 1) out vec3 qtWorldNormal;
layout(location = 2) out vec2 qtPatchUV;
layout(location = 3) flat out uint qtPatchIndex;
layout(location = 4) out vec2 qtAttributeUv;    // render_surface.frag's inputs; unused here
layout(location = 5) out vec4 qtAttributeColor;

void main() {
    vec4 h = qtLineVertices[gl_VertexIndex];
    vec3 p = h.xyz / h.w;
    qtWorldPosition = p;
    qtWorldNormal = vec3(0.0);
    qtPatchUV = vec2(0.0);
    qtPatchIndex = 0u;
    qtAttributeUv = vec2(0.0);
    qtAttributeColor = vec4(0.0);
    vec4 clip = qtClip(p);
    clip.z -= qtRender.depthOffset * clip.w;
    gl_Position = clip;
}
