set(AREA_SOURCES pn_triangles.cpp)
# Only the mesh and patch table headers are used here; tests link qt_mesh themselves.
