cmake_minimum_required(VERSION 3.25)
project(quintess VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "G1 quintic triangle patches and C2 rational BB splines, evaluated with Vulkan")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(QUINTESS_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(QUINTESS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(QUINTESS_BUILD_TESTS "Build the test suite" ON)
option(QUINTESS_BUILD_SAMPLES "Build the samples (viewer needs GLFW)" ON)
option(QUINTESS_BUILD_BENCH "Build the benchmarks" ON)
option(QUINTESS_FUZZ "Build the libFuzzer targets (clang; see tools/fuzz.sh)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Warnings and sanitizers apply to every target of this project (not to consumers).
add_library(quintess_build_flags INTERFACE)
target_compile_options(quintess_build_flags INTERFACE -Wall -Wextra -Wshadow
  $<$<BOOL:${QUINTESS_WARNINGS_AS_ERRORS}>:-Werror>)
if(QUINTESS_SANITIZE)
  # vptr checks need RTTI of every base class; Debian builds glslang without RTTI.
  target_compile_options(quintess_build_flags INTERFACE -fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # -O1 -g1 outside Debug (after the build type's -O2 -g, so they win): the level ASan recommends,
  # line tables are all its stack traces need, and it compiles about twice as fast (CI builds the
  # sanitizer tree from scratch: g1_solve.cpp 70 s at -O2 -g, 48 s at -O1 -g1).
  target_compile_options(quintess_build_flags INTERFACE "$<$<NOT:$<CONFIG:Debug>>:-O1;-g1>")
  target_link_options(quintess_build_flags INTERFACE -fsanitize=address,undefined -fno-sanitize=vptr)
endif()

include(GNUInstallDirs)
include(cmake/Dependencies.cmake)
include(cmake/Shaders.cmake)

add_subdirectory(shaders)
add_subdirectory(host)
add_subdirectory(tools)
if(QUINTESS_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()
if(QUINTESS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
# API reference: `cmake --build build --target docs` (fails on undocumented public API).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  configure_file(docs/Doxyfile.in ${CMAKE_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/docs/api
    COMMAND Doxygen::doxygen ${CMAKE_BINARY_DIR}/Doxyfile
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    COMMENT "Doxygen: API reference from host/include/quintess"
    VERBATIM)
endif()

if(QUINTESS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
