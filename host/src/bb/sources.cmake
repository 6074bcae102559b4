# Source files of host/src/bb (owned by that area).
set(AREA_SOURCES bb_end_conditions.cpp bb_denominator.cpp bb_build.cpp bb_check.cpp bb_json.cpp)
set(AREA_DEPS qt_eval qt_patch qt_io nlohmann_json::nlohmann_json)
