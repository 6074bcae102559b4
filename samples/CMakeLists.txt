# Samples: the GLFW viewer and the "embed quintess in your renderer" example.

# The viewer needs GLFW 3.3 (Debian: libglfw3-dev, tools/setup.sh); without it it is skipped.
find_package(glfw3 3.3 QUIET)
if(glfw3_FOUND)
  add_executable(quintess-viewer
    viewer/main.cpp
    viewer/animation.cpp
    viewer/window.cpp
    viewer/swapchain.cpp
    viewer/frame_loop.cpp
    viewer/camera.cpp
    viewer/controls.cpp
    viewer/scene.cpp)
  target_link_libraries(quintess-viewer PRIVATE quintess glfw quintess_build_flags)
  if(TARGET CLI11::CLI11)
    target_link_libraries(quintess-viewer PRIVATE CLI11::CLI11)
  endif()
  install(TARGETS quintess-viewer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
else()
  message(STATUS "GLFW 3.3 not found (libglfw3-dev): quintess-viewer is not built")
endif()

# The "embed quintess in your renderer" sample (no window: renders offscreen, writes a PNG).
# Links the installed library target like an application would. Its ctest is in tests/vk/tests.cmake.
add_executable(quintess-embed-sample embed/main.cpp embed/animate.cpp)
target_link_libraries(quintess-embed-sample PRIVATE quintess quintess_build_flags)
