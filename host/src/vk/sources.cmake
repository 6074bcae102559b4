# Source files of host/src/vk (owned by that area): the Vulkan runtime and GPU evaluators. Each
# public header quintess/vk_<topic>.h is implemented by vk_<topic>.cpp (and vk_<topic>_*.cpp).
set(AREA_SOURCES
  vk_context.cpp
  vk_context_names.cpp
  vk_context_validation.cpp
  vk_context_external.cpp
  vk_context_workarounds.cpp
  vk_buffers.cpp
  vk_commands.cpp
  vk_targets.cpp
  vk_shaders.cpp
  vk_pipelines.cpp
  vk_patch_table.cpp
  vk_control_points.cpp
  vk_edge_table.cpp
  vk_evaluator.cpp
  vk_tessellation.cpp
  vk_tessellation_mesh.cpp
  vk_tessellation_attributes.cpp
  vk_tessellation_memory.cpp
  vk_tessellation_levels.cpp
  vk_displacement.cpp
  vk_glsl_compiler.cpp
  vk_pose.cpp
  vk_pose_readback.cpp)
# vk_pose*.cpp read a PosePlan's planned arrays through host/src/pose/pose_internal.h, header only:
# this area does not link qt_pose.
set(AREA_DEPS qt_eval qt_patch Vulkan::Vulkan glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
