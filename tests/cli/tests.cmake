# Tests that run the installed package and the command-line tool.
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${CMAKE_BINARY_DIR})
# The script fails (set -e) when any step or the consumer's own check fails.
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 300)
