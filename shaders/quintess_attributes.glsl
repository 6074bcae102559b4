// quintess — patch attributes (PatchAttribute: texture coordinates, colours) in any stage: the
// interpolation of evaluateAttribute (evaluate.h), for the compute evaluator and for a caller's
// tessellation evaluation stage that hands attributes to its fragment stage (docs/RENDERER.md).
// Triangle patches interpolate their 3 corner values linearly in (w, u, v); BB surfaces and
// curves with their rational basis, the control point weights normalised.
//
// Include after quintess_shared.h, quintess_buffers.glsl and quintess_eval.glsl. The values
// (GpuPatchTable::attributeValues, float, attribute after attribute) are read from set 0,
// binding QUINTESS_ATTRIBUTE_VALUES_BINDING, which the includer defines (the compute evaluator:
// QUINTESS_ATTRIBUTE_BINDING_VALUES; the renderer: QUINTESS_RENDER_BINDING_ATTRIBUTES).
#ifndef QUINTESS_ATTRIBUTES_GLSL
#define QUINTESS_ATTRIBUTES_GLSL

layout(std430, set = 0, binding = QUINTESS_ATTRIBUTE_VALUES_BINDING) readonly buffer QtAttributeValues {
    float qtAttributeValues[];
};

// The weights of a patch's attribute points at (u, v); returns their count (3, 16 or 4).
uint qtAttributeWeights(uint patchType, uint patchIndex, float u, float v, out float weights[16]) {
    if (patchType == QUINTESS_PATCH_QUINTIC_TRIANGLE || patchType == QUINTESS_PATCH_GREGORY_TRIANGLE) {
        weights[0] = 1.0 - u - v;
        weights[1] = u;
        weights[2] = v;
        return 3u;
    }
    vec4 bu, bu1, bu2, bv, bv1, bv2;
    qtBBBasis(u, bu, bu1, bu2);
    uint n = patchType == QUINTESS_PATCH_BB_CURVE ? 4u : 16u;
    if (n == 4u) {
        for (int i = 0; i < 4; ++i) weights[i] = bu[i];
    } else {
        qtBBBasis(v, bv, bv1, bv2);
        for (int row = 0; row < 4; ++row)
            for (int col = 0; col < 4; ++col) weights[4 * row + col] = bv[row] * bu[col];
    }
    // Rational: the control point weights, normalised, as for the positions.
    float sum = 0.0;
    for (uint i = 0u; i < n; ++i) {
        weights[i] *= qtControlPoints[qtControlIndices[patchIndex * n + i]].w;
        sum += weights[i];
    }
    for (uint i = 0u; i < n; ++i) weights[i] /= sum;
    return n;
}

// Component j (< components) of the attribute whose values start at valueOffset
// (GpuPatchTable::attributes[k].offset), at (u, v) on the patch.
float qtAttributeComponent(uint patchIndex, uint n, float weights[16], uint valueOffset, uint components, uint j) {
    uint base = valueOffset + patchIndex * n * components;
    float value = 0.0;
    for (uint i = 0u; i < n; ++i) value += weights[i] * qtAttributeValues[base + i * components + j];
    return value;
}

// The attribute (up to 4 components; the others 0) at (u, v) on the patch.
vec4 qtEvaluateAttribute(uint patchType, uint patchIndex, vec2 uv, uint valueOffset, uint components) {
    float weights[16];
    uint n = qtAttributeWeights(patchType, patchIndex, uv.x, uv.y, weights);
    vec4 value = vec4(0.0);
    for (uint j = 0u; j < min(components, 4u); ++j)
        value[j] = qtAttributeComponent(patchIndex, n, weights, valueOffset, components, j);
    return value;
}

#endif // QUINTESS_ATTRIBUTES_GLSL
