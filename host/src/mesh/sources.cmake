# Source files of host/src/mesh (owned by that area).
set(AREA_SOURCES
  mesh_topology.cpp
  mesh_generators.cpp
  mesh_creases.cpp
  mesh_normals.cpp
  mesh_normals_loop.cpp
  read_mesh.cpp
  read_obj.cpp
  read_off.cpp
  read_ply.cpp
  mesh_polygon.cpp
  read_stl.cpp
  read_gltf.cpp
  gltf_accessor.cpp
  mesh_weld.cpp
  mesh_unfold.cpp
  mesh_repair.cpp
  mesh_repair_topology.cpp
  mesh_repair_collapse.cpp
  mesh_repair_normals.cpp)
set(AREA_DEPS qt_io quintess_opensubdiv TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
