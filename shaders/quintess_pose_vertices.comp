// quintess — pass 2 of the compute construction, the vertex copy and the Fitted rule's data (quintess_pose.glsl).
#version 450
#extension GL_GOOGLE_include_directive : require
#define QUINTESS_POSE_PASS QUINTESS_POSE_PASS_VERTICES
#include "quintess_pose.glsl"
