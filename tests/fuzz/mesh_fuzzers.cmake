quintess_add_fuzzer(fuzz_mesh ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_mesh.cpp qt_mesh qt_io)
quintess_add_fuzzer(fuzz_gltf ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_gltf.cpp qt_mesh qt_io)
quintess_add_fuzzer(fuzz_stl ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_stl.cpp qt_mesh qt_io)
