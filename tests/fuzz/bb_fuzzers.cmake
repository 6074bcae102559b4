quintess_add_fuzzer(fuzz_bb_json ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_bb_json.cpp qt_bb qt_eval qt_patch qt_io)
