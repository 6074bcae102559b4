quintess_add_gtest(NAME test_pn
  SOURCES pn/pn_test.cpp
  LIBS qt_pn qt_mesh qt_eval qt_patch qt_io)
