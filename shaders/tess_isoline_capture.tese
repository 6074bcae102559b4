// quintess — the capture pipeline's variant of tess_isoline.tese (vertex coordinates and patch index
// passed on to the geometry capture stage).
#version 450
#extension GL_GOOGLE_include_directive : require
layout(isolines, fractional_odd_spacing) in;
#define QUINTESS_TESE_UV vec2(gl_TessCoord.x, 0.0)
#define QUINTESS_TESE_CAPTURE_COORDS
#include "quintess_tese_main.glsl"
