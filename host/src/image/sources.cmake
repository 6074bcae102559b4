set(AREA_SOURCES png_io.cpp image_diff.cpp)
set(AREA_DEPS qt_common ${STB_LIBRARY})
