# The GLFW viewer under xvfb-run: its --screenshot of a view against `quintess render` of the
# same view (quintess diff), validation-clean runs and shutdown, a clear error without a display.
# Needs xvfb-run (tools/setup.sh installs xvfb); a missing xvfb-run fails the tests, not skips.
if(TARGET quintess-viewer)
  find_program(XVFB_RUN xvfb-run)
  if(NOT XVFB_RUN)
    set(XVFB_RUN xvfb-run) # the tests then fail with "xvfb-run: not found"
  endif()
  quintess_add_gtest(NAME test_viewer TIMEOUT 900 LABEL viewer
    SOURCES viewer/viewer_test.cpp viewer/camera_test.cpp ${PROJECT_SOURCE_DIR}/samples/viewer/camera.cpp
    LIBS quintess)
  target_include_directories(test_viewer PRIVATE ${PROJECT_SOURCE_DIR}/samples/viewer)
  target_compile_definitions(test_viewer PRIVATE
    QUINTESS_CLI="$<TARGET_FILE:quintess_cli>"
    QUINTESS_VIEWER="$<TARGET_FILE:quintess-viewer>"
    QUINTESS_XVFB_RUN="${XVFB_RUN}")
  add_dependencies(test_viewer quintess_cli quintess-viewer)
endif()
