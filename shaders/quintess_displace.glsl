// quintess — displacement mapping in a tessellation evaluation stage: the CPU reference's
// construction (displacement.h, docs/CONCEPTS.md "Displacement") in float. A point moves by
// (h(uv) - M) S along its unit normal; the normal is that of P_u + d_u N and P_v + d_v N.
//
// The height texture is a storage buffer of float texels sampled by hand (bilinear between
// texel centres, repeating): a VkSampler's filtering weights have 8 fractional bits on lavapipe,
// too coarse to match the CPU to 1e-5.
//
// Edge and corner vertices (QtSharedPoint, quintess_edges.glsl) are displaced entirely from the
// owner's data: its uv at the owner's coordinate, its derivatives, the shared normal. Both
// patches of an edge therefore compute the same displaced point bit for bit, also across a UV
// seam (the owner's side of the seam decides the height there).
//
// Include after quintess_attributes.glsl and quintess_edges.glsl; the includer defines
// QUINTESS_DISPLACEMENT_BINDING (set 0).
#ifndef QUINTESS_DISPLACE_GLSL
#define QUINTESS_DISPLACE_GLSL

layout(std430, set = 0, binding = QUINTESS_DISPLACEMENT_BINDING) readonly buffer QtDisplacementMap {
    GpuDisplacementHeader qtDisplacement;
    float qtHeights[];
};

// Texel (i, j) of the repeating height texture, i and j integral floats.
float qtHeightTexel(float i, float j) {
    float w = float(qtDisplacement.width), h = float(qtDisplacement.height);
    int x = int(i - w * floor(i / w)), y = int(j - h * floor(j / h));
    x = x < 0 ? x + int(qtDisplacement.width) : x >= int(qtDisplacement.width) ? x - int(qtDisplacement.width) : x;
    y = y < 0 ? y + int(qtDisplacement.height) : y >= int(qtDisplacement.height) ? y - int(qtDisplacement.height) : y;
    return qtHeights[uint(y) * qtDisplacement.width + uint(x)];
}

// (h, dh/ds, dh/dt) at texture coordinate st (t = 0 at the bottom row).
vec3 qtSampleHeight(vec2 st) {
    float w = float(qtDisplacement.width), hgt = float(qtDisplacement.height);
    float x = st.x * w - 0.5, y = (1.0 - st.y) * hgt - 0.5;
    float fx = floor(x), fy = floor(y);
    float ax = x - fx, ay = y - fy;
    float h00 = qtHeightTexel(fx, fy), h10 = qtHeightTexel(fx + 1.0, fy);
    float h01 = qtHeightTexel(fx, fy + 1.0), h11 = qtHeightTexel(fx + 1.0, fy + 1.0);
    float h = (h00 * (1.0 - ax) + h10 * ax) * (1.0 - ay) + (h01 * (1.0 - ax) + h11 * ax) * ay;
    float hx = (h10 - h00) * (1.0 - ay) + (h11 - h01) * ay, hy = (h01 - h00) * (1.0 - ax) + (h11 - h10) * ax;
    return vec3(h, hx * w, -hy * hgt);
}

// The 2-component attribute at valueOffset and its derivatives in u and v at `at`: triangles
// linear in the corners, BB patches by the quotient rule of their rational basis.
void qtAttributeWithDerivatives(uint patchType, uint patchIndex, vec2 at, uint valueOffset, out vec2 value,
                                out vec2 du, out vec2 dv) {
    if (patchType == QUINTESS_PATCH_QUINTIC_TRIANGLE || patchType == QUINTESS_PATCH_GREGORY_TRIANGLE) {
        uint base = valueOffset + patchIndex * 6u;
        vec2 a0 = vec2(qtAttributeValues[base], qtAttributeValues[base + 1u]);
        vec2 a1 = vec2(qtAttributeValues[base + 2u], qtAttributeValues[base + 3u]);
        vec2 a2 = vec2(qtAttributeValues[base + 4u], qtAttributeValues[base + 5u]);
        value = (1.0 - at.x - at.y) * a0 + at.x * a1 + at.y * a2;
        du = a1 - a0;
        dv = a2 - a0;
        return;
    }
    vec4 bu, bu1, bu2, bv, bv1, bv2;
    qtBBBasis(at.x, bu, bu1, bu2);
    qtBBBasis(at.y, bv, bv1, bv2);
    uint base = valueOffset + patchIndex * 32u;
    float w = 0.0, wu = 0.0, wv = 0.0;
    vec2 n = vec2(0.0), nu = vec2(0.0), nv = vec2(0.0);
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) {
            uint i = uint(4 * row + col);
            float weight = qtControlPoints[qtControlIndices[patchIndex * 16u + i]].w;
            vec2 a = vec2(qtAttributeValues[base + 2u * i], qtAttributeValues[base + 2u * i + 1u]);
            float b = weight * bv[row] * bu[col], b_u = weight * bv[row] * bu1[col], b_v = weight * bv1[row] * bu[col];
            w += b;
            wu += b_u;
            wv += b_v;
            n += b * a;
            nu += b_u * a;
            nv += b_v * a;
        }
    value = n / w;
    du = (nu - value * wu) / w;
    dv = (nv - value * wv) / w;
}

// s (evaluated at uv of patchIndex; at edges and corners carrying the shared position and
// normal) displaced by the height texture; unchanged while displacement is off.
void qtDisplace(uint patchType, uint patchIndex, vec2 uv, QtSharedPoint point, inout QtSample s) {
    if (qtDisplacement.enabled == 0u) return;
    uint owner = patchIndex;
    vec2 at = uv;
    vec3 pu = s.du, pv = s.dv;
    if (point.kind != QUINTESS_POINT_INTERIOR) {
        owner = point.owner;
        at = point.ownerUV;
        pu = point.ownerDu;
        pv = point.ownerDv;
    }
    vec2 t, tu, tv;
    qtAttributeWithDerivatives(patchType, owner, at, qtDisplacement.uvOffset, t, tu, tv);
    vec3 h = qtSampleHeight(t);
    float scale = qtDisplacement.scale;
    float d = (h.x - qtDisplacement.mid) * scale;
    float dU = scale * (h.y * tu.x + h.z * tu.y), dV = scale * (h.y * tv.x + h.z * tv.y);
    vec3 n = s.normal;
    vec3 c = cross(pu + dU * n, pv + dV * n);
    s.position += d * n;
    s.normal = dot(c, c) > 0.0 ? normalize(c) : n;
}

#endif // QUINTESS_DISPLACE_GLSL
