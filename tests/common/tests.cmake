quintess_add_gtest(NAME test_common
  SOURCES common/evaluate_test.cpp common/patch_file_test.cpp common/evaluate_fast_test.cpp
  LIBS qt_common)
