quintess_add_gtest(NAME test_eval
  SOURCES eval/evaluate_test.cpp eval/evaluate_fast_test.cpp eval/evaluate_attributes_test.cpp
  LIBS qt_eval qt_patch qt_io)
