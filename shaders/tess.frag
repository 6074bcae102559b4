// quintess — default fragment stage: colour from the unit normal (renderers bring their own).
#version 450
layout(location = 0) in vec3 qtWorldPosition;
layout(location = 1) in vec3 qtWorldNormal;
layout(location = 0) out vec4 outColor;
void main() {
    vec3 n = normalize(qtWorldNormal);
    outColor = vec4(n * 0.5 + 0.5, 1.0);
}
