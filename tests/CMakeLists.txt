# Tests: one GoogleTest executable per area (tests/<area>/tests.cmake), CLI tests as scripts.
find_package(GTest REQUIRED)
include(GoogleTest)

# Every test sees the lavapipe ICD and a private runtime dir (shared/NOTES-vulkan.md); the
# runtime's own device choice still applies, QUINTESS_DEVICE overrides it.
set(QUINTESS_TEST_ENV
  "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime"
  "QUINTESS_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data"
  "QUINTESS_SHARED_MESHES=${PROJECT_SOURCE_DIR}/tests/data/meshes")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/xdg-runtime)

# quintess_add_gtest(NAME <exe> SOURCES <...> LIBS <qt_area ...>)
function(quintess_add_gtest)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main quintess_build_flags)
  target_include_directories(${ARG_NAME} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/host/src)
  target_compile_definitions(${ARG_NAME} PRIVATE
    QUINTESS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${ARG_NAME} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "${QUINTESS_TEST_ENV}" TIMEOUT ${ARG_TIMEOUT})
endfunction()

foreach(area common image bb mesh pn g1 vk cli render viewer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/tests.cmake)
    include(${area}/tests.cmake)
  endif()
endforeach()
