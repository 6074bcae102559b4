// quintess — pass 3 of the compute construction, the edge ends' tangents (quintess_pose.glsl).
#version 450
#extension GL_GOOGLE_include_directive : require
#define QUINTESS_POSE_PASS QUINTESS_POSE_PASS_ENDS
#include "quintess_pose.glsl"
