// quintess — the capture pipeline's variant of tess_quad.tese (vertex coordinates and patch index
// passed on to the geometry capture stage).
#version 450
#extension GL_GOOGLE_include_directive : require
layout(quads, fractional_odd_spacing, ccw) in;
#define QUINTESS_TESE_UV gl_TessCoord.xy
#define QUINTESS_TESE_CAPTURE_COORDS
#define QUINTESS_TESE_DISPLACE
#include "quintess_tese_main.glsl"
