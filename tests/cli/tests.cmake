# Tests that run the installed package and the command-line tool.
# Sanitizer builds: the installed library needs the ASan runtime first in the process, which an
# uninstrumented client does not load (it aborts: "ASan runtime does not come first"), so the
# consumer is linked with the same -fsanitize flags there (the second argument of run.sh).
set(QUINTESS_CONSUMER_LINK_FLAGS "")
if(QUINTESS_SANITIZE)
  set(QUINTESS_CONSUMER_LINK_FLAGS "-fsanitize=address,undefined")
endif()
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${CMAKE_BINARY_DIR} "${QUINTESS_CONSUMER_LINK_FLAGS}")
# The script fails (set -e) when any step or the consumer's own check fails.
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 900 ENVIRONMENT "${QUINTESS_TEST_ENV}")

# Command-line tests run build/bin/quintess as a subprocess (tests/cli/cli_runner.h).
quintess_add_gtest(NAME test_cli
  SOURCES cli/cli_diff_test.cpp cli/cli_g1_test.cpp cli/cli_animate_test.cpp cli/cli_repair_test.cpp cli/cli_attributes_test.cpp
  LIBS qt_image qt_io qt_mesh qt_patch)
target_compile_definitions(test_cli PRIVATE QUINTESS_CLI="$<TARGET_FILE:quintess_cli>")
add_dependencies(test_cli quintess_cli)

# Every example in docs/CLI.md runs and succeeds.
add_test(NAME cli_doc_examples
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/doc_examples.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:quintess_cli>)
set_tests_properties(cli_doc_examples PROPERTIES TIMEOUT 600 ENVIRONMENT "${QUINTESS_TEST_ENV}")

# The API reference builds with no Doxygen warning (undocumented public API fails the target).
if(TARGET docs)
  add_test(NAME api_docs_doxygen
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target docs)
endif()
