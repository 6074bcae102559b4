# GLSL stages compiled to SPIR-V at build time and embedded in the library (cmake/Shaders.cmake).
# Include-only files (*.glsl, quintess_shared.h) are tracked through glslang's depfiles.
set(QUINTESS_SHADER_STAGES
  evaluate.comp
  tess.vert
  tess.tesc
  tess_triangle.tese
  tess_quad.tese
  tess_isoline.tese
  tess.frag
)
set(QUINTESS_GLSL_INCLUDES
  quintess_shared.h
  quintess_buffers.glsl
  quintess_eval.glsl
  quintess_tess.glsl
  quintess_tese_main.glsl
)
if(QUINTESS_SHADER_STAGES)
  quintess_add_shaders(TARGET qt_shaders INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}
    SOURCES ${QUINTESS_SHADER_STAGES})
  # Gives host/CMakeLists.txt a LINK_LIBRARIES entry it filters out (it reads that property of
  # every object target that goes into libquintess).
  target_link_libraries(qt_shaders PRIVATE quintess_build_flags)
endif()
