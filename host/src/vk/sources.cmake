# Source files of host/src/vk (owned by that area): the Vulkan runtime and GPU evaluators.
set(AREA_SOURCES
  names.cpp
  debug_messenger.cpp
  context.cpp
  buffers.cpp
  submit.cpp
  targets.cpp
  shader_modules.cpp
  pipelines.cpp
  gpu_evaluator.cpp
  tessellation.cpp
  glsl_compiler.cpp)
set(AREA_DEPS qt_eval qt_patch Vulkan::Vulkan glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
