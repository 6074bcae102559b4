# Rational BB spline tests (area bb). test_bb: library only. test_bb_cli: runs the `quintess`
# binary on the files in tests/data/bb and tests/data/bad/bb.
quintess_add_gtest(NAME test_bb
  SOURCES bb/basis_test.cpp bb/build_test.cpp bb/denominator_test.cpp bb/closed_test.cpp
    bb/attributes_test.cpp
  LIBS qt_bb qt_eval qt_patch qt_io)

quintess_add_gtest(NAME test_bb_cli
  SOURCES bb/cli_test.cpp
  LIBS qt_eval qt_patch qt_io nlohmann_json::nlohmann_json)
target_compile_definitions(test_bb_cli PRIVATE
  QUINTESS_CLI_PATH="$<TARGET_FILE:quintess_cli>"
  QUINTESS_BB_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/bb_cli_tmp")
add_dependencies(test_bb_cli quintess_cli)
