# Source files of host/src/load: any input the tools accept (mesh, BB JSON, patch file) as a
# patch table (load_patches.h), built by the other areas with their default options.
set(AREA_SOURCES load_patches.cpp)
set(AREA_DEPS qt_g1 qt_bb qt_pn qt_mesh)
