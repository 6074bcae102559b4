// quintess — camera quantities the render shaders derive from GpuTessParams' view-projection
// matrix (rows viewProjRow0..3), so that they need no push-constant space of their own.
// For M = P * V with a perspective P (render.h viewProjection, y flipped for Vulkan):
//   row 0 ~ right, row 1 ~ -up, row 3 ~ forward (xyz, up to positive scale), and the eye is
//   the point that M maps to x = y = w = 0.
#ifndef QUINTESS_RENDER_CAMERA_GLSL
#define QUINTESS_RENDER_CAMERA_GLSL

// The homogeneous null vector of rows 0, 1, 3 (a 4D cross product), as a point.
vec3 qtEyePosition() {
    vec4 a = qtParams.viewProjRow0, b = qtParams.viewProjRow1, c = qtParams.viewProjRow3;
    float x = dot(a.yzw, cross(b.yzw, c.yzw));
    float y = -dot(a.xzw, cross(b.xzw, c.xzw));
    float z = dot(a.xyw, cross(b.xyw, c.xyw));
    float w = -dot(a.xyz, cross(b.xyz, c.xyz));
    return vec3(x, y, z) / w;
}

vec3 qtCameraRight() { return normalize(qtParams.viewProjRow0.xyz); }
vec3 qtCameraUp() { return -normalize(qtParams.viewProjRow1.xyz); }
vec3 qtCameraForward() { return normalize(qtParams.viewProjRow3.xyz); }

// Key light from the upper left, behind the eye; fixed to the camera.
vec3 qtKeyLight() {
    return normalize(-qtCameraForward() - 0.6 * qtCameraRight() + 0.8 * qtCameraUp());
}

#endif // QUINTESS_RENDER_CAMERA_GLSL
