// quintess — the render pipelines' push constants (render_shared.glsl) as GLSL declarations.
// Include after quintess_shared.h and render_shared.glsl; quintess_tess.glsl expects `qtParams`.
#ifndef QUINTESS_RENDER_PUSH_GLSL
#define QUINTESS_RENDER_PUSH_GLSL
layout(push_constant) uniform QtRenderPush {
    GpuTessParams qtParams;
    GpuRenderParams qtRender;
};
#endif
