set(AREA_SOURCES pn_triangles.cpp)
# buildFlatPatches needs buildTopology (qt_mesh).
set(AREA_DEPS qt_patch qt_mesh)
