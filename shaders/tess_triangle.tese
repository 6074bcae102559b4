// quintess — tessellation evaluation, triangle domain (quintic and Gregory triangle patches).
// (u, v) = gl_TessCoord.xy: see quintess_tess.glsl for the edge order.
#version 450
#extension GL_GOOGLE_include_directive : require
layout(triangles, fractional_odd_spacing, ccw) in;
#define QUINTESS_TESE_UV gl_TessCoord.xy
#include "quintess_tese_main.glsl"
