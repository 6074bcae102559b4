# Renderer tests on lavapipe (or QUINTESS_DEVICE): validation on, any validation message fails,
# no Vulkan device fails (never skips). Golden images: tests/data/golden/<device>/, regenerate
# with QUINTESS_UPDATE_GOLDENS=1 (tools/update-goldens.sh is not needed: see render_test_util.h).
quintess_add_gtest(NAME test_render TIMEOUT 900 LABEL vulkan
  SOURCES render/golden_test.cpp render/render_test.cpp render/cli_render_test.cpp render/public_draw_test.cpp
          render/instancing_test.cpp
          render/zoomed_edge_test.cpp
  LIBS qt_render qt_vk qt_shaders qt_image qt_mesh qt_pn qt_g1 qt_bb qt_eval qt_patch qt_io Eigen3::Eigen)
target_compile_definitions(test_render PRIVATE
  QUINTESS_CLI="$<TARGET_FILE:quintess_cli>"
  QUINTESS_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/golden")
add_dependencies(test_render quintess_cli)
