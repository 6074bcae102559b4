# GLSL stages compiled to SPIR-V at build time and embedded in the library (cmake/Shaders.cmake).
# Include-only files (*.glsl, quintess_shared.h) are tracked through glslang's depfiles.
set(QUINTESS_SHADER_STAGES
)
set(QUINTESS_GLSL_INCLUDES
)
if(QUINTESS_SHADER_STAGES)
  quintess_add_shaders(TARGET qt_shaders INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}
    SOURCES ${QUINTESS_SHADER_STAGES})
endif()
