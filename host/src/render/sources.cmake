# Source files of host/src/render (owned by that area): the renderer on top of the public Vulkan
# API (pipelines from shaders/render_*), CPU-side analysis data, headless rendering. render.h is
# implemented by render_*.cpp.
set(AREA_SOURCES
  render_camera.cpp
  render_analysis.cpp
  render_legend.cpp
  render_patch_renderer.cpp
  render_attributes.cpp
  render_offscreen.cpp)
set(AREA_DEPS qt_vk qt_eval qt_patch qt_image qt_mesh qt_pn Vulkan::Vulkan)
