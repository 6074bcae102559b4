// quintess — the library tessellator's variant of tess_quad.tese (createGpuTessellator): displaces
// when a displacement buffer is bound (quintess_displace.glsl; bindings 5 and 6, which
// tess_quad.tese does not declare, so that layouts of three bindings keep working with it).
#version 450
#extension GL_GOOGLE_include_directive : require
layout(quads, fractional_odd_spacing, ccw) in;
#define QUINTESS_TESE_UV gl_TessCoord.xy
#define QUINTESS_TESE_DISPLACE
#include "quintess_tese_main.glsl"
