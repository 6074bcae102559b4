// quintess — the patch-table storage buffers (set 0), shared by the compute evaluator and the
// tessellation stages. A renderer composing its own stages includes this after
// quintess_shared.h and binds the patch table's buffers at these bindings.
#ifndef QUINTESS_BUFFERS_GLSL
#define QUINTESS_BUFFERS_GLSL

layout(std430, set = 0, binding = QUINTESS_BINDING_CONTROL_POINTS) readonly buffer QtControlPoints {
    vec4 qtControlPoints[];
};
layout(std430, set = 0, binding = QUINTESS_BINDING_CONTROL_INDICES) readonly buffer QtControlIndices {
    uint qtControlIndices[];
};

uint qtPointsPerPatch(uint patchType) {
    return patchType == QUINTESS_PATCH_QUINTIC_TRIANGLE ? QUINTESS_POINTS_QUINTIC_TRIANGLE
         : patchType == QUINTESS_PATCH_BB_SURFACE ? QUINTESS_POINTS_BB_SURFACE
         : patchType == QUINTESS_PATCH_GREGORY_TRIANGLE ? QUINTESS_POINTS_GREGORY_TRIANGLE : QUINTESS_POINTS_BB_CURVE;
}

// Gathers patch `patchIndex`'s homogeneous control points into a local array.
void qtFetchPatch(uint patchType, uint patchIndex, out vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH]) {
    uint n = qtPointsPerPatch(patchType);
    uint base = patchIndex * n;
    for (uint i = 0; i < QUINTESS_MAX_POINTS_PER_PATCH; ++i)
        cp[i] = i < n ? qtControlPoints[qtControlIndices[base + i]] : vec4(0.0);
}

#endif // QUINTESS_BUFFERS_GLSL
