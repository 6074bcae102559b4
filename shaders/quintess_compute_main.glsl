// quintess — body of the compute evaluator stages (evaluate.comp: control points through the
// storage buffers of quintess_buffers.glsl; evaluate_texel.comp: through uniform texel buffers).
// A stage includes quintess_shared.h and quintess_eval.glsl, defines
//   void qtComputeFetch(uint patchType, uint patchIndex, out vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH])
// (constant indices into cp only), then includes this. One invocation per patch coordinate
// (recordEvaluatePatches, vk_evaluator.h).
//
// Written for CPU implementations too (lavapipe runs an invocation per SIMD lane, both sides of
// every branch under a mask, and every storage-buffer access as a loop over the lanes): with the
// specialization constants set, the patch type, the outputs and the derivative order are
// constants, so only the requested work remains; coordinates are one 16-byte load.
#ifndef QUINTESS_COMPUTE_MAIN_GLSL
#define QUINTESS_COMPUTE_MAIN_GLSL

layout(local_size_x = QUINTESS_EVAL_WORKGROUP_SIZE) in;

layout(constant_id = QUINTESS_SPEC_PATCH_TYPE) const uint qtSpecPatchType = 0u;
layout(constant_id = QUINTESS_SPEC_OUTPUT_MASK) const uint qtSpecOutputMask = 0u;

layout(push_constant) uniform QtEvalPush {
    GpuEvalParams params;
};

// GpuPatchCoord {uint patchIndex; float u, v; uint pad;} read as one uvec4.
layout(std430, set = 0, binding = QUINTESS_BINDING_COORDS) readonly buffer QtCoords {
    uvec4 qtCoords[];
};
layout(std430, set = 0, binding = QUINTESS_BINDING_OUTPUT0) writeonly buffer QtOut0 { float out0[]; };
layout(std430, set = 0, binding = QUINTESS_BINDING_OUTPUT0 + 1) writeonly buffer QtOut1 { float out1[]; };
layout(std430, set = 0, binding = QUINTESS_BINDING_OUTPUT0 + 2) writeonly buffer QtOut2 { float out2[]; };
layout(std430, set = 0, binding = QUINTESS_BINDING_OUTPUT0 + 3) writeonly buffer QtOut3 { float out3[]; };
layout(std430, set = 0, binding = QUINTESS_BINDING_OUTPUT0 + 4) writeonly buffer QtOut4 { float out4[]; };
layout(std430, set = 0, binding = QUINTESS_BINDING_OUTPUT0 + 5) writeonly buffer QtOut5 { float out5[]; };
layout(std430, set = 0, binding = QUINTESS_BINDING_OUTPUT0 + 6) writeonly buffer QtOut6 { float out6[]; };

// GLSL cannot index an array of differently named buffers: one macro per output.
#define QUINTESS_WRITE(i, buf, value)                                                   \
    if ((mask & (1u << i)) != 0u) {                                               \
        uint at = params.outputOffset[i] + k * params.outputStride[i];            \
        buf[at] = value.x; buf[at + 1] = value.y; buf[at + 2] = value.z;          \
    }

void main() {
    uint k = gl_GlobalInvocationID.x;
    if (k >= params.coordCount) return;
    uvec4 c = qtCoords[k];
    uint patchType = qtSpecPatchType != 0u ? qtSpecPatchType : params.patchType;
    uint mask = qtSpecOutputMask != 0u ? qtSpecOutputMask : params.outputMask;
    // The normal needs the second partials (fallback at degenerate points).
    const uint second = (1u << QUINTESS_OUTPUT_NORMAL) | (1u << QUINTESS_OUTPUT_DUU) | (1u << QUINTESS_OUTPUT_DUV) |
                        (1u << QUINTESS_OUTPUT_DVV);
    const uint first = (1u << QUINTESS_OUTPUT_DU) | (1u << QUINTESS_OUTPUT_DV);
    int order = (mask & second) != 0u ? 2 : (mask & first) != 0u ? 1 : 0;
    vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH];
    qtComputeFetch(patchType, c.x, cp);
    QtSample s = qtEvaluateUnrolled(patchType, cp, uintBitsToFloat(c.y), uintBitsToFloat(c.z), order,
                                    (mask & (1u << QUINTESS_OUTPUT_NORMAL)) != 0u);
    QUINTESS_WRITE(QUINTESS_OUTPUT_POSITION, out0, s.position)
    QUINTESS_WRITE(QUINTESS_OUTPUT_DU, out1, s.du)
    QUINTESS_WRITE(QUINTESS_OUTPUT_DV, out2, s.dv)
    QUINTESS_WRITE(QUINTESS_OUTPUT_NORMAL, out3, s.normal)
    QUINTESS_WRITE(QUINTESS_OUTPUT_DUU, out4, s.duu)
    QUINTESS_WRITE(QUINTESS_OUTPUT_DUV, out5, s.duv)
    QUINTESS_WRITE(QUINTESS_OUTPUT_DVV, out6, s.dvv)
}

#endif // QUINTESS_COMPUTE_MAIN_GLSL
