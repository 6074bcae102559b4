// quintess — geometry capture of tessellated line segments (BB curve isolines).
#version 450
#extension GL_GOOGLE_include_directive : require
layout(lines) in;
layout(points, max_vertices = 1) out;
#define QUINTESS_CAPTURE_CORNERS 2
#include "quintess_capture_geom.glsl"
