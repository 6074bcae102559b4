// quintess — pass 1 of the compute construction, the sector normals (quintess_pose.glsl).
#version 450
#extension GL_GOOGLE_include_directive : require
#define QT_POSE_PASS QT_POSE_PASS_SECTORS
#include "quintess_pose.glsl"
