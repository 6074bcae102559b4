set(AREA_SOURCES atomic_file.cpp evaluate.cpp patch_file.cpp)
set(AREA_DEPS)
