// quintess — pass 4 of the compute construction, the boundary curves (quintess_pose.glsl).
#version 450
#extension GL_GOOGLE_include_directive : require
#define QT_POSE_PASS QT_POSE_PASS_CURVES
#include "quintess_pose.glsl"
