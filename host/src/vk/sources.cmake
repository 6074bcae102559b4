# Source files of host/src/vk (owned by that area).
set(AREA_SOURCES)
set(AREA_DEPS qt_common)
