quintess_add_gtest(NAME test_mesh
  SOURCES mesh/topology_test.cpp mesh/generators_test.cpp mesh/reader_test.cpp mesh/bad_input_test.cpp mesh/normals_test.cpp
          mesh/gltf_stl_test.cpp mesh/repair_test.cpp mesh/attribute_read_test.cpp
  LIBS qt_mesh qt_io)
