// quintess — body of the three tessellation evaluation stages (tess_*.tese define the domain
// and QUINTESS_TESE_UV, then include this). Evaluates position and the true geometric normal from
// analytic derivatives, optionally records them (and the derivatives) in the capture buffer,
// and projects.
#include "quintess_shared.h"
#include "quintess_buffers.glsl"
#include "quintess_eval.glsl"
layout(push_constant) uniform QtTessPush { GpuTessParams qtParams; };
#include "quintess_tess.glsl"
#include "quintess_edges.glsl"
#ifdef QUINTESS_TESE_DISPLACE
// The library's stages displace (quintess_displace.glsl); a caller's stage defines
// QUINTESS_TESE_DISPLACE and the two bindings to do the same.
#ifndef QUINTESS_ATTRIBUTE_VALUES_BINDING
#define QUINTESS_ATTRIBUTE_VALUES_BINDING QUINTESS_BINDING_TESS_ATTRIBUTES
#endif
#ifndef QUINTESS_DISPLACEMENT_BINDING
#define QUINTESS_DISPLACEMENT_BINDING QUINTESS_BINDING_DISPLACEMENT
#endif
#include "quintess_attributes.glsl"
#include "quintess_displace.glsl"
#endif
#include "quintess_instances.glsl"

layout(std430, set = 0, binding = QUINTESS_BINDING_CAPTURE) buffer QtCapture {
    uint qtCaptureCount;
    uint qtCapturePad0, qtCapturePad1, qtCapturePad2;
    GpuTessVertex qtCaptured[];
};

layout(location = 0) patch in uint qtControlPatch; // the patch index, from tess.tesc
layout(location = 1) patch in uint qtControlInstance; // the instance (gl_InstanceIndex)
layout(location = 2) patch in uint qtControlSub; // the sub-patch, past level 64 (qtTessSplit)
layout(location = QUINTESS_TESE_LOCATION_POSITION) out vec3 qtWorldPosition;
layout(location = QUINTESS_TESE_LOCATION_NORMAL) out vec3 qtWorldNormal;
#ifdef QUINTESS_TESE_VARYINGS
// The tangent frame and patch coordinate for a caller's fragment stage (docs/RENDERER.md; the
// tess_*_varyings.tese stages, TessellationPipelineOptions::varyings). Opt-in: outputs that no
// fragment stage reads cost interpolation and draw validation's performance warnings.
layout(location = QUINTESS_TESE_LOCATION_DU) out vec3 qtWorldDu;
layout(location = QUINTESS_TESE_LOCATION_DV) out vec3 qtWorldDv;
layout(location = QUINTESS_TESE_LOCATION_PATCH) flat out uint qtPatchIndex;
layout(location = QUINTESS_TESE_LOCATION_UV) out vec2 qtPatchUv;
#endif
#ifdef QUINTESS_TESE_CAPTURE_COORDS
// For the geometry capture stage only (tess_*_capture.tese): where each vertex lies in its patch,
// so that tessellateToMesh can share the vertices of patch edges by topology.
layout(location = 2) out vec3 qtCaptureTessCoord;
layout(location = 3) flat out uint qtCapturePatch;
#endif
// A caller's stage adds outputs of its own (attributes: docs/RENDERER.md) from location
// QUINTESS_TESE_FIRST_FREE_LOCATION on: it defines QUINTESS_TESE_OUTPUTS as the name of a function
// void (uint patchIndex, vec2 uv) declared before including this file; main calls it last.
#define QUINTESS_TESE_FIRST_FREE_LOCATION 4

void main() {
    vec2 uv = QUINTESS_TESE_UV;
    uint patchIndex = qtControlPatch;
    // Edge and corner vertices: bit-identical from every patch that has them (quintess_edges.glsl).
    QtSharedPoint sharedPoint = qtSharedSubPoint(qtParams.patchType, patchIndex, qtControlSub, gl_TessCoord, uv);
    uv = sharedPoint.uv;
    vec4 cp[QUINTESS_MAX_POINTS_PER_PATCH];
    qtFetchPatch(qtParams.patchType, patchIndex, cp);
    QtSample s = qtEvaluate(qtParams.patchType, cp, uv.x, uv.y);
    if (sharedPoint.kind != QUINTESS_POINT_INTERIOR) {
        s.position = sharedPoint.position;
        s.normal = sharedPoint.normal;
    }
// Displaced in object space, then transformed by the instance.
#ifdef QUINTESS_TESE_DISPLACE
    qtDisplace(qtParams.patchType, patchIndex, uv, sharedPoint, s);
#endif
    // The instance transform after the canonical evaluation, so that shared edge points stay
    // bit-identical per instance (one instance's patches apply the same matrix to the same point).
    if (qtInstanced()) {
        GpuTessInstance inst = qtInstances[qtControlInstance];
        mat3 linear = mat3(inst.model);
        s.position = (inst.model * vec4(s.position, 1.0)).xyz;
        s.normal = normalize(mat3(inst.normal) * s.normal);
        s.du = linear * s.du;
        s.dv = linear * s.dv;
        s.duu = linear * s.duu;
        s.duv = linear * s.duv;
        s.dvv = linear * s.dvv;
    }
    if (qtParams.captureCapacity > 0u) {
        uint slot = atomicAdd(qtCaptureCount, 1u);
        if (slot < qtParams.captureCapacity) {
            GpuTessVertex r;
            r.position = vec4(s.position, 1.0);
            r.normal = vec4(s.normal, 0.0);
            r.tessCoord = vec4(sharedPoint.patchCoord, 0.0);
            r.patchIndex = patchIndex;
            r.u = uv.x;
            r.v = uv.y;
            r.pad0 = 0u;
            r.du = vec4(s.du, 0.0);
            r.dv = vec4(s.dv, 0.0);
            r.duu = vec4(s.duu, 0.0);
            r.duv = vec4(s.duv, 0.0);
            r.dvv = vec4(s.dvv, 0.0);
            qtCaptured[slot] = r;
        }
    }
#ifdef QUINTESS_TESE_CAPTURE_COORDS
    qtCaptureTessCoord = sharedPoint.patchCoord;
    qtCapturePatch = patchIndex;
#endif
    qtWorldPosition = s.position;
    qtWorldNormal = s.normal;
#ifdef QUINTESS_TESE_VARYINGS
    qtWorldDu = s.du;
    qtWorldDv = s.dv;
    qtPatchIndex = patchIndex;
    qtPatchUv = uv;
#endif
    gl_Position = qtClip(s.position);
#ifdef QUINTESS_TESE_OUTPUTS
    QUINTESS_TESE_OUTPUTS(patchIndex, uv);
#endif
}
