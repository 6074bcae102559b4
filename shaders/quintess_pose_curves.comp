// quintess — pass 4 of the compute construction, the boundary curves (quintess_pose.glsl).
#version 450
#extension GL_GOOGLE_include_directive : require
#define QUINTESS_POSE_PASS QUINTESS_POSE_PASS_CURVES
#include "quintess_pose.glsl"
