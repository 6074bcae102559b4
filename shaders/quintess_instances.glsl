// quintess — instance transforms and the back-face test of the tessellation stages.
// Composable: include after quintess_shared.h, with GpuTessParams as push constants named
// `qtParams`. Instance i of a draw is instances[i] (gl_InstanceIndex, firstInstance included);
// without QUINTESS_TESS_FLAG_INSTANCES every instance is the identity, bit for bit.
#ifndef QUINTESS_INSTANCES_GLSL
#define QUINTESS_INSTANCES_GLSL
#extension GL_EXT_control_flow_attributes : enable

layout(std430, set = 0, binding = QUINTESS_BINDING_INSTANCES) readonly buffer QtInstances {
    GpuTessInstance qtInstances[];
};

uint qtTessFlags() { return uint(qtParams.viewport.z); }
bool qtInstanced() { return (qtTessFlags() & QUINTESS_TESS_FLAG_INSTANCES) != 0u; }

// A homogeneous object-space point (w x, w y, w z, w) in world space.
vec4 qtInstancePoint(uint instance, vec4 h) { return qtInstanced() ? qtInstances[instance].model * h : h; }

// The eye as a homogeneous world point: the null vector of the view-projection's rows 0, 1 and
// 3 (clip x = y = w = 0), scaled to w = 1 for a perspective camera (whatever its depth mapping:
// row 2 plays no part); for an orthographic one (w = 0) the direction towards the viewer: the
// one in which depth decreases (depth 0 at the near plane), or increases with
// QUINTESS_TESS_FLAG_REVERSE_DEPTH (depth 1 at the near plane). The matrix alone cannot tell
// those two apart.
vec4 qtEyeHomogeneous() {
    vec4 a = qtParams.viewProjRow0, b = qtParams.viewProjRow1, c = qtParams.viewProjRow3;
    vec4 e = vec4(dot(a.yzw, cross(b.yzw, c.yzw)), -dot(a.xzw, cross(b.xzw, c.xzw)),
                  dot(a.xyw, cross(b.xyw, c.xyw)), -dot(a.xyz, cross(b.xyz, c.xyz)));
    if (abs(e.w) > 1e-6 * length(e.xyz)) return vec4(e.xyz / e.w, 1.0);
    vec3 d = normalize(e.xyz);
    bool nearerIsSmaller = (qtTessFlags() & QUINTESS_TESS_FLAG_REVERSE_DEPTH) == 0u;
    return vec4((dot(qtParams.viewProjRow2.xyz, d) < 0.0) == nearerIsSmaller ? d : -d, 0.0);
}

// The eye in instance `instance`'s object space: model^-1 * eye, with model's inverse 3x3 the
// transpose of the normal matrix (GpuTessInstance).
vec4 qtObjectEye(uint instance) {
    vec4 e = qtEyeHomogeneous();
    if (!qtInstanced()) return e;
    mat4 m = qtInstances[instance].model;
    mat3 inverseLinear = transpose(mat3(qtInstances[instance].normal));
    return vec4(inverseLinear * (e.xyz - m[3].xyz * e.w), e.w);
}

// Back-face test of a polynomial quintic triangle (every weight equal), after Shirman and
// Abi-Ezzi, "The cone of normals technique for fast processing of curved patches", section 3.
// The normal du x dv = 25 sum_a sum_b B4_a B4_b (D1_a x D2_b), with D1, D2 the nets' forward
// differences, is a nonnegative combination of the 225 vectors D1_a x D2_b: every normal of
// the patch lies in a cone (axis `axis`, half angle t < 90 degrees) around them. Every point of
// the patch lies in the convex hull of its control points; when every control point p_i has
// dot(axis, e - p_i) < -|e - p_i| sin t, so has every hull point (that set is a convex cone), and
// then the angle between any normal and any e - p exceeds 90 degrees: the whole patch faces
// away from the eye. The cone is widened by 1e-3 in cos t against rounding. True: cull.
bool qtBackFacingQuintic(vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH], vec4 eye) {
    for (int i = 1; i < 21; ++i)
        if (cp[i].w != cp[0].w) return false; // rational: no bound here, never culled
    vec3 d1[15], d2[15];
    int n = 0;
    for (int k = 0; k <= 4; ++k)
        for (int j = 0; j + k <= 4; ++j) {
            vec3 b0 = cp[k * (13 - k) / 2 + j].xyz;
            d1[n] = cp[k * (13 - k) / 2 + j + 1].xyz - b0;
            d2[n] = cp[(k + 1) * (12 - k) / 2 + j].xyz - b0;
            ++n;
        }
    vec3 sum = vec3(0.0);
    // Loops kept (not unrolled): 225 cross products unrolled slow lavapipe's pipeline compile.
    [[dont_unroll]] for (int a = 0; a < 15; ++a)
        [[dont_unroll]] for (int b = 0; b < 15; ++b) sum += cross(d1[a], d2[b]);
    if (dot(sum, sum) <= 0.0) return false;
    vec3 axis = normalize(sum);
    float cosT = 1.0;
    [[dont_unroll]] for (int a = 0; a < 15; ++a)
        [[dont_unroll]] for (int b = 0; b < 15; ++b) {
            vec3 v = cross(d1[a], d2[b]);
            float len = length(v);
            if (len > 0.0) cosT = min(cosT, dot(axis, v) / len);
        }
    cosT -= 1e-3;
    if (cosT <= 0.0) return false;
    float sinT = sqrt(max(0.0, 1.0 - cosT * cosT));
    for (int i = 0; i < 21; ++i) {
        vec3 d = eye.xyz - cp[i].xyz / cp[i].w * eye.w;
        if (!(dot(axis, d) < -length(d) * sinT)) return false;
    }
    return true;
}

#endif // QUINTESS_INSTANCES_GLSL
