# quintess-bench --quick --json on tiny inputs: the JSON contract keys exist, finite, positive.
if(TARGET quintess-bench)
  add_test(NAME quintess_bench_smoke COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:quintess-bench>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_smoke.cmake)
  set_tests_properties(quintess_bench_smoke PROPERTIES TIMEOUT 240 ENVIRONMENT "${QUINTESS_TEST_ENV}")
endif()
