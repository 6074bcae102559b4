# Source files of host/src/patch: the patch table's invariants, its bounding box, the patch file.
set(AREA_SOURCES patch_validate.cpp patch_bounds.cpp patch_file.cpp)
set(AREA_DEPS qt_io)
