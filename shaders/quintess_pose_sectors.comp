// quintess — pass 1 of the compute construction, the sector normals (quintess_pose.glsl).
#version 450
#extension GL_GOOGLE_include_directive : require
#define QUINTESS_POSE_PASS QUINTESS_POSE_PASS_SECTORS
#include "quintess_pose.glsl"
