# PosePlan (plan once, pose every frame) and the local construction: CPU, double precision.
quintess_add_gtest(NAME test_pose SOURCES pose/pose_test.cpp
  LIBS qt_pose qt_g1 qt_mesh qt_eval qt_patch qt_io)
