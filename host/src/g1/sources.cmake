# Source files of host/src/g1 (owned by that area).
set(AREA_SOURCES)
set(AREA_DEPS qt_common)
