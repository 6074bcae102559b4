# Source files of host/src/bb (owned by that area).
set(AREA_SOURCES)
set(AREA_DEPS qt_common)
