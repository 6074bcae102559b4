// quintess — compute evaluator of one patch attribute (PatchAttribute): one invocation per patch
// coordinate (recordEvaluatePatches, vk_evaluator.h). The interpolation is
// quintess_attributes.glsl's (triangles linear, BB surfaces and curves their rational basis),
// as the CPU evaluator (evaluateAttribute) does.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "quintess_shared.h"
#include "quintess_buffers.glsl"
#include "quintess_eval.glsl"
#define QUINTESS_ATTRIBUTE_VALUES_BINDING QUINTESS_ATTRIBUTE_BINDING_VALUES
#include "quintess_attributes.glsl"

layout(local_size_x = QUINTESS_EVAL_WORKGROUP_SIZE) in;

layout(push_constant) uniform QtAttributePush {
    GpuAttributeParams params;
};

// GpuPatchCoord {uint patchIndex; float u, v; uint pad;} read as one uvec4.
layout(std430, set = 0, binding = QUINTESS_BINDING_COORDS) readonly buffer QtCoords { uvec4 qtCoords[]; };
layout(std430, set = 0, binding = QUINTESS_ATTRIBUTE_BINDING_OUTPUT) writeonly buffer QtOut { float qtOut[]; };

void main() {
    uint k = gl_GlobalInvocationID.x;
    if (k >= params.coordCount) return;
    uvec4 c = qtCoords[k];
    uint patchIndex = c.x;
    float weights[16];
    uint n = qtAttributeWeights(params.patchType, patchIndex, uintBitsToFloat(c.y), uintBitsToFloat(c.z), weights);
    uint at = params.outputOffset + k * params.outputStride;
    for (uint j = 0u; j < params.components; ++j)
        qtOut[at + j] = qtAttributeComponent(patchIndex, n, weights, params.valueOffset, params.components, j);
}
