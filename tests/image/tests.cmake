quintess_add_gtest(NAME test_image
  SOURCES image/image_diff_test.cpp
  LIBS qt_image qt_io)
