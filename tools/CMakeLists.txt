# The `quintess` command-line tool.
add_executable(quintess_cli
  quintess/main.cpp
  quintess/cmd_info.cpp
  quintess/cmd_bb.cpp
  quintess/cmd_g1.cpp
  quintess/cmd_animate.cpp
  quintess/cmd_animate_vulkan.cpp
  quintess/cmd_eval.cpp
  quintess/cmd_check.cpp
  quintess/cmd_tessellate.cpp
  quintess/cpu_tessellate.cpp
  quintess/cmd_diff.cpp
  quintess/cmd_render.cpp
  quintess/mesh_input.cpp)
set_target_properties(quintess_cli PROPERTIES OUTPUT_NAME quintess)
target_compile_definitions(quintess_cli PRIVATE QUINTESS_VERSION="${PROJECT_VERSION}")
target_link_libraries(quintess_cli PRIVATE quintess nlohmann_json::nlohmann_json quintess_build_flags)
if(TARGET CLI11::CLI11)
  target_link_libraries(quintess_cli PRIVATE CLI11::CLI11)
endif()
install(TARGETS quintess_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Sanitizer builds: a no-op dlclose() preloaded into the tests (see the file), uninstrumented.
if(QUINTESS_SANITIZE)
  add_library(quintess_keep_modules SHARED sanitizer_keep_modules.c)
endif()

if(QUINTESS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
