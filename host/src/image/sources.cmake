set(AREA_SOURCES png_io.cpp image_diff.cpp)
set(AREA_DEPS qt_io ${STB_LIBRARY})
