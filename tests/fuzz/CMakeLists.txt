# libFuzzer targets (clang only): configure with tools/fuzz.sh, which sets QUINTESS_FUZZ=ON and
# builds the project with -fsanitize=fuzzer-no-link,address,undefined.
function(quintess_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/host/src)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

quintess_add_fuzzer(fuzz_patch_file fuzz_patch_file.cpp qt_patch qt_eval qt_io)
if(TARGET qt_mesh)
  include(${CMAKE_CURRENT_SOURCE_DIR}/mesh_fuzzers.cmake OPTIONAL)
endif()
if(TARGET qt_bb)
  include(${CMAKE_CURRENT_SOURCE_DIR}/bb_fuzzers.cmake OPTIONAL)
endif()
