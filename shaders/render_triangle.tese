// quintess — render tessellation evaluation, triangle domain (quintic and Gregory triangle patches).
// (u, v) = gl_TessCoord.xy; edge order: quintess_tess.glsl.
#version 450
#extension GL_GOOGLE_include_directive : require
layout(triangles, fractional_odd_spacing, ccw) in;
#define QUINTESS_TESE_UV gl_TessCoord.xy
#include "render_tese_main.glsl"
