quintess_add_gtest(NAME test_g1
  SOURCES g1/g1_test.cpp g1/g1_solve_test.cpp g1/g1_parts_test.cpp
  LIBS qt_g1 qt_mesh qt_eval qt_patch qt_io Eigen3::Eigen)

# The meshes-from-the-wild corpus through loadMesh (read, repair) and both constructions.
quintess_add_gtest(NAME test_g1_wild
  SOURCES g1/g1_wild_test.cpp
  LIBS qt_load qt_g1 qt_bb qt_pn qt_mesh qt_eval qt_patch qt_io)

# Mesh attributes carried into the patch tables of every construction.
quintess_add_gtest(NAME test_g1_attributes
  SOURCES g1/g1_attributes_test.cpp
  LIBS qt_g1 qt_pn qt_mesh qt_eval qt_patch qt_io)
