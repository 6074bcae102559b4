// quintess — tess_isoline.tese with the tangent-frame and patch-coordinate outputs (QUINTESS_TESE_VARYINGS).
#version 450
#extension GL_GOOGLE_include_directive : require
layout(isolines, fractional_odd_spacing) in;
#define QUINTESS_TESE_UV vec2(gl_TessCoord.x, 0.0)
#define QUINTESS_TESE_VARYINGS
#include "quintess_tese_main.glsl"
