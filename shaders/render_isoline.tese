// quintess — render tessellation evaluation, isolines (BB curve segments): t = gl_TessCoord.x.
#version 450
#extension GL_GOOGLE_include_directive : require
layout(isolines, fractional_odd_spacing) in;
#define QUINTESS_TESE_UV vec2(gl_TessCoord.x, 0.0)
#include "render_tese_main.glsl"
