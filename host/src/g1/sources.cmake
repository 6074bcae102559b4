# Source files of host/src/g1 (owned by that area): the G1 quintic construction, one stage per
# file (g1_build.cpp runs them in order), and the check.
set(AREA_SOURCES
  g1_build.cpp
  g1_fan.cpp
  g1_kinks.cpp
  g1_tangents.cpp
  g1_defaults.cpp
  g1_scalars.cpp
  g1_equations.cpp
  g1_energy.cpp
  g1_solve.cpp
  g1_kkt.cpp
  g1_parts.cpp
  g1_local_plan.cpp
  g1_local_pose.cpp
  g1_local_build.cpp
  g1_check.cpp)
set(AREA_DEPS qt_eval qt_patch qt_mesh Eigen3::Eigen quintess_cholmod)
