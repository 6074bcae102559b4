// quintess — geometry capture of tessellated triangles (triangle and BB surface pipelines).
#version 450
#extension GL_GOOGLE_include_directive : require
layout(triangles) in;
layout(points, max_vertices = 1) out;
#define QUINTESS_CAPTURE_CORNERS 3
#include "quintess_capture_geom.glsl"
