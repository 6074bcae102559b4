// quintess — tess_triangle.tese with the tangent-frame and patch-coordinate outputs (QUINTESS_TESE_VARYINGS), displaced
// as tess_triangle_displace.tese when a displacement buffer is bound.
// (u, v) = gl_TessCoord.xy: see quintess_tess.glsl for the edge order.
#version 450
#extension GL_GOOGLE_include_directive : require
layout(triangles, fractional_odd_spacing, ccw) in;
#define QUINTESS_TESE_UV gl_TessCoord.xy
#define QUINTESS_TESE_VARYINGS
#define QUINTESS_TESE_DISPLACE
#include "quintess_tese_main.glsl"
