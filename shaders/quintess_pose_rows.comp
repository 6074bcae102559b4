// quintess — pass 5 of the compute construction, the rows next to the patch edges (quintess_pose.glsl).
#version 450
#extension GL_GOOGLE_include_directive : require
#define QUINTESS_POSE_PASS QUINTESS_POSE_PASS_ROWS
#include "quintess_pose.glsl"
