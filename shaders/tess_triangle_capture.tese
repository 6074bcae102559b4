// quintess — the capture pipeline's variant of tess_triangle.tese (vertex coordinates and patch index
// passed on to the geometry capture stage).
// (u, v) = gl_TessCoord.xy: see quintess_tess.glsl for the edge order.
#version 450
#extension GL_GOOGLE_include_directive : require
layout(triangles, fractional_odd_spacing, ccw) in;
#define QUINTESS_TESE_UV gl_TessCoord.xy
#define QUINTESS_TESE_CAPTURE_COORDS
#define QUINTESS_TESE_DISPLACE
#include "quintess_tese_main.glsl"
