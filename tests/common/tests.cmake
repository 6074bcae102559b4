quintess_add_gtest(NAME test_common
  SOURCES common/evaluate_test.cpp common/patch_file_test.cpp common/evaluate_fast_test.cpp
  LIBS qt_common)
# quintess-bench --quick --json on tiny inputs: the JSON contract keys exist, finite, positive.
if(TARGET quintess-bench)
  add_test(NAME quintess_bench_smoke COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:quintess-bench>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/common/bench_smoke.cmake)
  set_tests_properties(quintess_bench_smoke PROPERTIES TIMEOUT 240 ENVIRONMENT "${QUINTESS_TEST_ENV}")
endif()
