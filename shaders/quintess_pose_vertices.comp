// quintess — pass 2 of the compute construction, the vertex copy and the Fitted rule's data (quintess_pose.glsl).
#version 450
#extension GL_GOOGLE_include_directive : require
#define QT_POSE_PASS QT_POSE_PASS_VERTICES
#include "quintess_pose.glsl"
