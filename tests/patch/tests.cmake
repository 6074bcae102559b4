quintess_add_gtest(NAME test_patch
  SOURCES patch/patch_file_test.cpp
  LIBS qt_patch qt_io)
