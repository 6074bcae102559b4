# Source files of host/src/mesh (owned by that area).
set(AREA_SOURCES)
set(AREA_DEPS qt_common)
