# Source files of host/src/io: whole-file reads and atomic writes (mesh, BB JSON, patch and PNG files).
set(AREA_SOURCES file_io.cpp)
