// quintess — body of the render tessellation evaluation stages (render_*.tese define the
// domain and QUINTESS_TESE_UV, then include this). The control stage is render_patch.tesc (tess.tesc's
// uniform or crack-free adaptive levels, quintess_tess.glsl).
//
// Position and the true geometric normal come from the analytic derivatives (qtEvaluate).
// The fragment stage re-evaluates the patch at the interpolated (u, v) for the analysis modes,
// so it also gets the patch index and the parameters.
#include "quintess_shared.h"
#include "render_shared.glsl"
#include "quintess_buffers.glsl"
#include "quintess_eval.glsl"
#include "render_push.glsl"
#include "quintess_tess.glsl"
#include "quintess_edges.glsl"
#define QUINTESS_ATTRIBUTE_VALUES_BINDING QUINTESS_RENDER_BINDING_ATTRIBUTES
#include "quintess_attributes.glsl"
#define QUINTESS_DISPLACEMENT_BINDING QUINTESS_RENDER_BINDING_DISPLACEMENT
#include "quintess_displace.glsl"

layout(location = 0) out vec3 qtWorldPosition;
layout(location = 1) out vec3 qtWorldNormal;
layout(location = 2) out vec2 qtPatchUV;
layout(location = 3) flat out uint qtPatchIndex;
layout(location = 4) patch in uint qtControlPatch;
layout(location = 5) patch in uint qtControlSub; // the sub-patch, past level 64 (qtTessSplit)
// The attributes the uv, color and texture modes shade with (0 in the other modes).
layout(location = 4) out vec2 qtAttributeUv;
layout(location = 5) out vec4 qtAttributeColor;

void main() {
    vec2 uv = QUINTESS_TESE_UV;
    uint patchIndex = qtControlPatch; // not gl_PrimitiveID: see render_patch.vert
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
    qtDisplace(qtParams.patchType, patchIndex, uv, sharedPoint, s);
    qtWorldPosition = s.position;
    qtWorldNormal = s.normal;
    qtPatchUV = uv;
    qtPatchIndex = patchIndex;
    uint shading = qtRender.shading;
    uvec4 at = floatBitsToUint(qtRender.value);
    qtAttributeUv = (shading == QUINTESS_SHADE_UV || shading == QUINTESS_SHADE_TEXTURE) && at.x != 0xFFFFFFFFu
                        ? qtEvaluateAttribute(qtParams.patchType, patchIndex, uv, at.x, 2u).xy : vec2(0.0);
    qtAttributeColor = shading == QUINTESS_SHADE_COLOR ? qtEvaluateAttribute(qtParams.patchType, patchIndex, uv, at.y, at.z)
                                                 : vec4(0.0);
    vec4 clip = qtClip(s.position);
    clip.z -= qtRender.depthOffset * clip.w;
    gl_Position = clip;
}
