// quintess — tess_triangle.tese with the tangent-frame and patch-coordinate outputs (QT_TESE_VARYINGS).
// (u, v) = gl_TessCoord.xy: see quintess_tess.glsl for the edge order.
#version 450
#extension GL_GOOGLE_include_directive : require
layout(triangles, fractional_odd_spacing, ccw) in;
#define QT_TESE_UV gl_TessCoord.xy
#define QT_TESE_VARYINGS
#include "quintess_tese_main.glsl"
