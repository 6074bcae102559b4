set(AREA_SOURCES atomic_file.cpp evaluate.cpp evaluate_fast.cpp patch_file.cpp)
set(AREA_DEPS Threads::Threads)
