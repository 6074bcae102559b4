// quintess — fragment stage of the renderer: every shading mode of `quintess render`.
//
// For surfaces the patch is evaluated again here, at the interpolated patch parameters, so
// normals and curvatures are exact per pixel (not interpolated from the tessellation): that is
// what makes reflection lines and curvature maps show the surface's continuity, not the
// tessellation's.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "quintess_shared.h"
#include "render_shared.glsl"
#include "quintess_buffers.glsl"
#include "quintess_eval.glsl"
#include "render_push.glsl"
#include "render_colormap.glsl"
#include "render_camera.glsl"

layout(std430, set = 0, binding = QUINTESS_RENDER_BINDING_EDGE_JUMP) readonly buffer QtEdgeJump {
    float qtEdgeJump[];
};
layout(std430, set = 0, binding = QUINTESS_RENDER_BINDING_TEXTURE) readonly buffer QtTexture {
    uint qtTexels[];
};

// Texel (x, y) of the texture, wrapped (repeat).
vec3 texel(ivec2 p, ivec2 size) {
    p = ((p % size) + size) % size;
    return unpackUnorm4x8(qtTexels[p.y * size.x + p.x]).rgb;
}

// The texture at uv, bilinear, repeating; v = 0 is the image's bottom row (as OBJ's vt).
vec3 sampleTexture(vec2 uv) {
    uint packedSize = floatBitsToUint(qtRender.value.w);
    ivec2 size = ivec2(int(packedSize & 0xFFFFu), int(packedSize >> 16));
    vec2 x = vec2(uv.x, 1.0 - uv.y) * vec2(size) - 0.5;
    ivec2 p = ivec2(floor(x));
    vec2 f = x - vec2(p);
    vec3 a = mix(texel(p, size), texel(p + ivec2(1, 0), size), f.x);
    vec3 b = mix(texel(p + ivec2(0, 1), size), texel(p + ivec2(1, 1), size), f.x);
    return mix(a, b, f.y);
}

// A checker of 8 squares per unit of u and v, box-filtered over the pixel's footprint
// (derivatives of the interpolated attribute, so no aliasing at grazing angles).
float uvChecker(vec2 uv) {
    vec2 p = uv * 8.0;
    vec2 w = max(fwidth(p), vec2(1e-4));
    vec2 i = 2.0 * (abs(fract((p - 0.5 * w) * 0.5) - 0.5) - abs(fract((p + 0.5 * w) * 0.5) - 0.5)) / w;
    return 0.5 - 0.5 * i.x * i.y;
}

layout(location = 0) in vec3 qtWorldPosition;
layout(location = 1) in vec3 qtWorldNormal;
layout(location = 2) in vec2 qtPatchUV;
layout(location = 3) flat in uint qtPatchIndex;
layout(location = 4) in vec2 qtAttributeUv;
layout(location = 5) in vec4 qtAttributeColor;
layout(location = 0) out vec4 outColor;

vec3 litColor(vec3 base, vec3 n, vec3 V) {
    vec3 L = qtKeyLight();
    float ambient = 0.12;
    float key = max(dot(n, L), 0.0);
    float fill = 0.35 * max(dot(n, V), 0.0);
    vec3 H = normalize(L + V);
    float spec = 0.3 * pow(max(dot(n, H), 0.0), 40.0) * step(0.0, dot(n, L));
    return base * (ambient + 0.65 * key + fill) + vec3(spec);
}

// Normal jump along edge e of a triangle patch at edge parameter t (linear interpolation of
// the CPU samples); < 0 where the edge has no G1 neighbour.
float edgeJump(uint patchIndex, int e, float t) {
    float x = clamp(t, 0.0, 1.0) * float(QUINTESS_RENDER_EDGE_SAMPLES - 1);
    int i = min(int(x), QUINTESS_RENDER_EDGE_SAMPLES - 2);
    uint base = (patchIndex * 3u + uint(e)) * uint(QUINTESS_RENDER_EDGE_SAMPLES);
    float a = qtEdgeJump[base + uint(i)], b = qtEdgeJump[base + uint(i) + 1u];
    if (a < 0.0 || b < 0.0) return -1.0;
    return mix(a, b, x - float(i));
}

void main() {
    // Derivatives first (uniform control flow): distances to the patch boundary in pixels.
    vec2 uv = qtPatchUV;
    bool triangle = qtParams.patchType == QUINTESS_PATCH_QUINTIC_TRIANGLE || qtParams.patchType == QUINTESS_PATCH_GREGORY_TRIANGLE;
    vec3 bary = vec3(1.0 - uv.x - uv.y, uv.x, uv.y); // (w, u, v)
    vec3 baryPixels = bary / max(fwidth(bary), vec3(1e-9));
    vec4 quadEdges = vec4(uv.x, 1.0 - uv.x, uv.y, 1.0 - uv.y);
    vec4 quadPixels = quadEdges / max(fwidth(quadEdges), vec4(1e-9));
    float edgePixels = triangle ? min(baryPixels.x, min(baryPixels.y, baryPixels.z))
                                : min(min(quadPixels.x, quadPixels.y), min(quadPixels.z, quadPixels.w));

    // Stripe widths for antialiasing come from the interpolated TES normal, not from the exact
    // per-fragment one: lavapipe's helper invocations read zeros from storage buffers, so the
    // derivative of anything computed from the fetched control points is noise at triangle edges.
    vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH];
    qtFetchPatch(qtParams.patchType, qtPatchIndex, cp);
    if (triangle) {
        uv = max(uv, vec2(0.0));
        float sum = uv.x + uv.y;
        if (sum > 1.0) uv /= sum;
    } else {
        uv = clamp(uv, vec2(0.0), vec2(1.0));
    }
    QtSample s = qtEvaluate(qtParams.patchType, cp, uv.x, uv.y);
    if (qtParams.viewport.w > 0.0 && dot(qtWorldNormal, qtWorldNormal) > 0.0) {
        // Displaced (the bound > 0): the evaluation stage's displaced point and normal,
        // interpolated; the curvature and g1-error modes keep the undisplaced surface's values.
        s.position = qtWorldPosition;
        s.normal = normalize(qtWorldNormal);
    }
    vec3 ng = s.normal; // oriented geometric normal: curvature signs follow it
    if (dot(ng, ng) == 0.0) ng = dot(qtWorldNormal, qtWorldNormal) > 0.0 ? normalize(qtWorldNormal) : vec3(0.0, 0.0, 1.0);
    vec3 V = normalize(qtEyePosition() - s.position);
    vec3 n = dot(ng, V) < 0.0 ? -ng : ng; // two-sided lighting
    float ndv = max(dot(n, V), 0.0);
    // Reflection lines: stripes of a fixed environment, looked up in the reflected direction.
    float zebraX = acos(clamp(dot(reflect(-V, n), qtCameraUp()), -1.0, 1.0)) / 3.14159265 * QUINTESS_ZEBRA_STRIPES;
    // Isophotes: lines of constant angle between the normal and the light.
    float isoX = acos(clamp(dot(n, qtKeyLight()), -1.0, 1.0)) / 3.14159265 * QUINTESS_ISOPHOTE_LINES;
    vec3 nv = dot(qtWorldNormal, qtWorldNormal) > 0.0 ? normalize(qtWorldNormal) : n;
    vec3 Vv = normalize(qtEyePosition() - qtWorldPosition);
    nv = dot(nv, Vv) < 0.0 ? -nv : nv;
    float zebraV = acos(clamp(dot(reflect(-Vv, nv), qtCameraUp()), -1.0, 1.0)) / 3.14159265 * QUINTESS_ZEBRA_STRIPES;
    float isoV = acos(clamp(dot(nv, qtKeyLight()), -1.0, 1.0)) / 3.14159265 * QUINTESS_ISOPHOTE_LINES;
    float zebraW = clamp(fwidth(zebraV), 1e-4, 0.5), isoW = clamp(fwidth(isoV), 1e-5, 0.5);
    float checker = uvChecker(qtAttributeUv);

    uint shading = qtRender.shading;
    if (shading == QUINTESS_SHADE_FLAT_COLOR) {
        outColor = qtRender.value;
        return;
    }
    vec3 base = unpackUnorm4x8(qtRender.baseColor).rgb;
    if (qtParams.patchType == QUINTESS_PATCH_BB_CURVE) {
        outColor = vec4(shading == QUINTESS_SHADE_PATCH_ID ? qtIdColor(qtPatchIndex) : base, 1.0);
        return;
    }
    vec3 color;

    if (shading == QUINTESS_SHADE_NORMALS) {
        color = ng * 0.5 + 0.5;
    } else if (shading == QUINTESS_SHADE_ZEBRA) {
        // Reflection lines: stripes of a fixed environment, looked up in the reflected direction.
        float tri = abs(fract(zebraX) - 0.5) * 2.0;
        float stripe = smoothstep(0.5 - zebraW, 0.5 + zebraW, tri);
        color = mix(vec3(0.06), vec3(0.96), stripe) * (0.8 + 0.2 * ndv);
    } else if (shading == QUINTESS_SHADE_ISOPHOTES) {
        // Lines of constant angle between the normal and the light.
        float d = abs(fract(isoX + 0.5) - 0.5) / isoW;
        float line = 1.0 - smoothstep(0.6, 1.6, d);
        color = mix(litColor(base, n, V), vec3(0.05), line);
    } else if (shading == QUINTESS_SHADE_MEAN_CURVATURE || shading == QUINTESS_SHADE_GAUSSIAN_CURVATURE) {
        float E = dot(s.du, s.du), F = dot(s.du, s.dv), G = dot(s.dv, s.dv);
        float L = dot(s.duu, ng), M = dot(s.duv, ng), N = dot(s.dvv, ng);
        float det = E * G - F * F;
        float value = 0.0;
        if (det > 1e-30) {
            // Sign: a sphere with outward normals has H = +1/r.
            value = shading == QUINTESS_SHADE_MEAN_CURVATURE ? -(E * N - 2.0 * F * M + G * L) / (2.0 * det)
                                                        : (L * N - M * M) / det;
        }
        float t = (value - qtRender.value.x) / (qtRender.value.y - qtRender.value.x);
        color = qtTurbo(t) * (0.75 + 0.25 * ndv);
    } else if (shading == QUINTESS_SHADE_PATCH_ID) {
        color = litColor(qtIdColor(qtPatchIndex), n, V);
    } else if (shading == QUINTESS_SHADE_UV) {
        // Dark and light squares, tinted by the position in the unit square (orientation, seams).
        vec2 f = fract(qtAttributeUv);
        vec3 tint = vec3(0.55 + 0.45 * f.x, 0.55 + 0.45 * f.y, 0.75);
        color = litColor(mix(vec3(0.12), vec3(0.95), checker) * tint, n, V);
    } else if (shading == QUINTESS_SHADE_COLOR) {
        color = litColor(clamp(qtAttributeColor.rgb, 0.0, 1.0), n, V);
    } else if (shading == QUINTESS_SHADE_TEXTURE) {
        color = litColor(sampleTexture(qtAttributeUv), n, V);
    } else {
        color = litColor(base, n, V);
    }

    if (shading == QUINTESS_SHADE_G1_ERROR && triangle) {
        // Heat map of the normal jump in a band along every edge (log scale).
        float band = qtRender.value.z;
        // Edge e is opposite barycentric component: edge 0 (v = 0) <-> v, edge 1 <-> w,
        // edge 2 (u = 0) <-> u; t runs from corner e to corner (e+1)%3.
        float d[3] = float[3](baryPixels.z, baryPixels.x, baryPixels.y);
        float t[3] = float[3](uv.x / max(uv.x + bary.x, 1e-9), uv.y / max(uv.x + uv.y, 1e-9),
                              max(bary.x, 0.0) / max(uv.y + bary.x, 1e-9));
        for (int e = 0; e < 3; ++e) {
            if (d[e] >= band) continue;
            float jump = edgeJump(qtPatchIndex, e, t[e]);
            if (jump < 0.0) continue;
            float x = (log(max(jump, 1e-20)) / log(10.0) - qtRender.value.x) /
                      (qtRender.value.y - qtRender.value.x);
            color = mix(qtTurbo(x), color, smoothstep(band - 1.0, band, d[e]));
        }
    }
    if ((qtRender.flags & QUINTESS_RENDER_FLAG_PATCH_EDGES) != 0u)
        color = mix(vec3(0.05, 0.05, 0.08), color, smoothstep(0.4, 1.4, edgePixels));
    outColor = vec4(color, 1.0);
}
