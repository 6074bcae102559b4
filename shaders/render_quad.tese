// quintess — render tessellation evaluation, quad domain (rational BB surface patches).
#version 450
#extension GL_GOOGLE_include_directive : require
layout(quads, fractional_odd_spacing, ccw) in;
#define QUINTESS_TESE_UV gl_TessCoord.xy
#include "render_tese_main.glsl"
