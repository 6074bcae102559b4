set(AREA_SOURCES pn_triangles.cpp)
# Only the mesh headers are used here; tests link qt_mesh themselves.
set(AREA_DEPS qt_common)
