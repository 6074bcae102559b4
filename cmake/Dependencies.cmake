# Every dependency comes from a Debian package installed by tools/setup.sh.
find_package(Vulkan 1.3 REQUIRED COMPONENTS glslangValidator)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 QUIET CONFIG)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
# glTF 2.0 input (libtinygltf-dev, built as a shared library by Debian).
find_package(TinyGLTF REQUIRED CONFIG)
find_package(glslang REQUIRED CONFIG)
find_program(SPIRV_VAL spirv-val REQUIRED)

# Debian's OpenSubdiv CMake config names libosdCPU.a, which the package does not ship: find the
# shared library and headers directly.
find_path(OPENSUBDIV_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
find_library(OPENSUBDIV_CPU_LIBRARY osdCPU REQUIRED)
add_library(quintess_opensubdiv INTERFACE)
target_include_directories(quintess_opensubdiv SYSTEM INTERFACE ${OPENSUBDIV_INCLUDE_DIR})
target_link_libraries(quintess_opensubdiv INTERFACE ${OPENSUBDIV_CPU_LIBRARY})

# SuiteSparse CHOLMOD (libsuitesparse-dev): supernodal Cholesky for the G1 solve, 5-10x faster
# than Eigen's simplicial LDL^T on large meshes. Optional: without it the G1 build falls back to
# Eigen::SimplicialLDLT (same results to rounding).
option(QUINTESS_USE_CHOLMOD "Use SuiteSparse CHOLMOD for the G1 solve when it is installed" ON)
if(QUINTESS_USE_CHOLMOD)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CHOLMOD_LIBRARY cholmod)
endif()
add_library(quintess_cholmod INTERFACE)
if(QUINTESS_USE_CHOLMOD AND CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
  target_include_directories(quintess_cholmod SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(quintess_cholmod INTERFACE ${CHOLMOD_LIBRARY})
  target_compile_definitions(quintess_cholmod INTERFACE QUINTESS_HAVE_CHOLMOD)
  message(STATUS "G1 solver: CHOLMOD (${CHOLMOD_LIBRARY})")
else()
  message(STATUS "G1 solver: Eigen SimplicialLDLT (install libsuitesparse-dev for CHOLMOD)")
endif()

find_path(STB_INCLUDE_DIR stb/stb_image_write.h REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
