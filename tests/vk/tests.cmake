# Vulkan tests on lavapipe (or QUINTESS_DEVICE): validation on, any validation message fails,
# no Vulkan device fails (never skips). The first lavapipe pipeline compile can take ~20 s.
quintess_add_gtest(NAME test_vk TIMEOUT 600 LABEL vulkan
  SOURCES vk/context_test.cpp vk/compute_test.cpp vk/tess_runtime_test.cpp vk/gpu_evaluator_test.cpp vk/tessellation_test.cpp vk/glsl_compiler_test.cpp
          vk/memory_limit_test.cpp vk/external_context_test.cpp
  LIBS qt_vk qt_shaders qt_eval qt_patch qt_io)
# The same binary in a process that starts with a nonexistent ICD: a clear error, no crash.
add_test(NAME vk_no_driver COMMAND test_vk --gtest_filter=NoDriver.*)
set_tests_properties(vk_no_driver PROPERTIES TIMEOUT 60 ENVIRONMENT
  "${QUINTESS_TEST_ENV};VK_DRIVER_FILES=/nonexistent/quintess_no_icd.json;VK_ICD_FILENAMES=/nonexistent/quintess_no_icd.json")
# The CLI's Vulkan paths (eval --device vulkan, tessellate) as subprocesses; needs the whole
# library (quintess_cli), so it is its own executable.
quintess_add_gtest(NAME test_vk_cli TIMEOUT 300 LABEL vulkan SOURCES vk/cli_test.cpp vk/cli_animate_test.cpp
  LIBS qt_mesh qt_eval qt_patch qt_io)
target_compile_definitions(test_vk_cli PRIVATE QUINTESS_CLI="$<TARGET_FILE:quintess_cli>")
add_dependencies(test_vk_cli quintess_cli)
# Compute evaluator vs CPU on real data (G1 patches of every mesh, BB grids with every end
# condition, the shipped BB documents): added to test_vk, which then also needs the builders.
target_sources(test_vk PRIVATE vk/real_data_compute_test.cpp vk/gregory_compute_test.cpp
  vk/attribute_compute_test.cpp vk/shared_edges_test.cpp vk/displacement_test.cpp vk/ownership_test.cpp
  vk/control_points_test.cpp)
target_link_libraries(test_vk PRIVATE qt_g1 qt_mesh qt_bb)
# The embed sample end to end (headless, validation on): exit 0 (3 = validation messages) and the
# PNG it wrote shows the object (>= 2000 of 256x256 pixels differ from the background).
if(TARGET quintess-embed-sample)
  add_test(NAME vk_embed_sample
    COMMAND quintess-embed-sample ${PROJECT_SOURCE_DIR}/tests/data/meshes/loop_toroidal_tet.obj
            ${CMAKE_CURRENT_BINARY_DIR}/embed_sample.png --size 256 --validation --min-pixels 2000)
  set_tests_properties(vk_embed_sample PROPERTIES LABELS vulkan TIMEOUT 180 ENVIRONMENT "${QUINTESS_TEST_ENV}")
  # The same with the local construction's Gregory triangles.
  add_test(NAME vk_embed_sample_local
    COMMAND quintess-embed-sample ${PROJECT_SOURCE_DIR}/tests/data/meshes/loop_toroidal_tet.obj
            ${CMAKE_CURRENT_BINARY_DIR}/embed_sample_local.png --size 256 --construction local --validation
            --min-pixels 2000)
  set_tests_properties(vk_embed_sample_local PROPERTIES LABELS vulkan TIMEOUT 180 ENVIRONMENT "${QUINTESS_TEST_ENV}")
  # A 1,848-patch mesh (one unbatched draw of it is wrong on lavapipe) against its golden image
  # (regenerate: run the sample with these arguments and copy embed_sample_sphere966.png there).
  if(TARGET quintess_cli)
    add_test(NAME vk_embed_sample_sphere966
      COMMAND sh -c "\"$1\" \"$2\" \"$3\" --size 384 --validation && \"$4\" diff \"$3\" \"$5\" --threshold 16 --max-bad 300"
              sh $<TARGET_FILE:quintess-embed-sample> ${PROJECT_SOURCE_DIR}/tests/data/meshes/cgal_sphere966.obj
              ${CMAKE_CURRENT_BINARY_DIR}/embed_sample_sphere966.png $<TARGET_FILE:quintess_cli>
              ${PROJECT_SOURCE_DIR}/tests/data/golden/llvmpipe/embed_sample_sphere966.png)
    set_tests_properties(vk_embed_sample_sphere966 PROPERTIES LABELS vulkan TIMEOUT 240 ENVIRONMENT "${QUINTESS_TEST_ENV}")
    # --second: three instances of one mesh and two of another, each with its own model matrix,
    # one partly outside the view, in one render pass, against its golden image (regenerate as
    # above with embed_sample_scene.png).
    add_test(NAME vk_embed_sample_scene
      COMMAND sh -c "\"$1\" \"$2\" \"$3\" --size 256 --second \"$4\" --validation && \"$5\" diff \"$3\" \"$6\" --threshold 16 --max-bad 100"
              sh $<TARGET_FILE:quintess-embed-sample> ${PROJECT_SOURCE_DIR}/tests/data/meshes/loop_toroidal_tet.obj
              ${CMAKE_CURRENT_BINARY_DIR}/embed_sample_scene.png ${PROJECT_SOURCE_DIR}/tests/data/meshes/cgal_sphere966.obj
              $<TARGET_FILE:quintess_cli> ${PROJECT_SOURCE_DIR}/tests/data/golden/llvmpipe/embed_sample_scene.png)
    set_tests_properties(vk_embed_sample_scene PROPERTIES LABELS vulkan TIMEOUT 240 ENVIRONMENT "${QUINTESS_TEST_ENV}")
  endif()
  # --animate: skinning -> construction -> draw per frame in one command buffer; exit 5 when the
  # last frame's control points differ from PosePlan::update of the same pose by > 1e-5 of the
  # diagonal, or did not move.
  add_test(NAME vk_embed_sample_animate
    COMMAND quintess-embed-sample ${PROJECT_SOURCE_DIR}/tests/data/meshes/loop_toroidal_tet.obj
            ${CMAKE_CURRENT_BINARY_DIR}/embed_sample_animate.png --size 256 --animate --frames 6 --validation
            --min-pixels 2000)
  set_tests_properties(vk_embed_sample_animate PROPERTIES LABELS vulkan TIMEOUT 180 ENVIRONMENT "${QUINTESS_TEST_ENV}")
endif()
# The compute construction of animated meshes (vk_pose.h) against PosePlan::update on the CPU.
quintess_add_gtest(NAME test_vk_pose TIMEOUT 600 LABEL vulkan
  SOURCES vk/pose_test.cpp
  LIBS qt_vk qt_shaders qt_pose qt_g1 qt_mesh qt_eval qt_patch qt_io Eigen3::Eigen)
