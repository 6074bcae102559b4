// quintess — pass 3 of the compute construction, the edge ends' tangents (quintess_pose.glsl).
#version 450
#extension GL_GOOGLE_include_directive : require
#define QT_POSE_PASS QT_POSE_PASS_ENDS
#include "quintess_pose.glsl"
