// quintess — tess_quad.tese with the tangent-frame and patch-coordinate outputs (QUINTESS_TESE_VARYINGS).
#version 450
#extension GL_GOOGLE_include_directive : require
layout(quads, fractional_odd_spacing, ccw) in;
#define QUINTESS_TESE_UV gl_TessCoord.xy
#define QUINTESS_TESE_VARYINGS
#define QUINTESS_TESE_DISPLACE
#include "quintess_tese_main.glsl"
