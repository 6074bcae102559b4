quintess_add_fuzzer(fuzz_mesh ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_mesh.cpp qt_mesh qt_io)
