# Source files of host/src/pose: plan once, pose every frame (quintess/pose_plan.h), for both G1
# constructions.
set(AREA_SOURCES pose_plan.cpp pose_global.cpp worker_pool.cpp)
set(AREA_DEPS qt_g1 qt_mesh Threads::Threads)
