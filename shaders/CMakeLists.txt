# GLSL stages compiled to SPIR-V at build time and embedded in the library (cmake/Shaders.cmake).
# Include-only files (*.glsl, quintess_shared.h) are tracked through glslang's depfiles.
set(QUINTESS_SHADER_STAGES
  evaluate.comp
  evaluate_texel.comp
  evaluate_attributes.comp
  tess.vert
  tess.tesc
  tess_triangle.tese
  tess_triangle_capture.tese
  tess_quad_capture.tese
  tess_isoline_capture.tese
  tess_quad.tese
  tess_triangle_displace.tese
  tess_quad_displace.tese
  tess_isoline.tese
  tess_triangle_varyings.tese
  tess_quad_varyings.tese
  tess_isoline_varyings.tese
  tess.frag
  tess_capture.geom
  tess_capture_lines.geom
  render_triangle.tese
  render_quad.tese
  render_isoline.tese
  render_lines.vert
  render_surface.frag
  render_patch.vert
  render_patch.tesc
  quintess_pose_sectors.comp
  quintess_pose_vertices.comp
  quintess_pose_ends.comp
  quintess_pose_curves.comp
  quintess_pose_rows.comp
)
set(QUINTESS_GLSL_INCLUDES
  quintess_shared.h
  quintess_buffers.glsl
  quintess_eval.glsl
  quintess_compute_main.glsl
  quintess_tess.glsl
  quintess_edges.glsl
  quintess_levels.glsl
  quintess_tese_main.glsl
  quintess_instances.glsl
  quintess_cull.glsl
  quintess_attributes.glsl
  quintess_displace.glsl
  quintess_capture_geom.glsl
  render_shared.glsl
  render_push.glsl
  render_tese_main.glsl
  render_colormap.glsl
  render_camera.glsl
  quintess_pose.glsl
  quintess_pose_row.glsl
)
if(QUINTESS_SHADER_STAGES)
  quintess_add_shaders(TARGET qt_shaders INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}
    SOURCES ${QUINTESS_SHADER_STAGES})
  # Warnings and sanitizers, as for every other object library of libquintess.
  target_link_libraries(qt_shaders PRIVATE quintess_build_flags)
  # The same files as text (vk_glsl_compiler.h: embeddedGlslSources), for renderers that compose
  # their own stages and compile them at run time.
  set(glsl_sources)
  foreach(f ${QUINTESS_SHADER_STAGES} ${QUINTESS_GLSL_INCLUDES})
    list(APPEND glsl_sources ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  endforeach()
  quintess_embed_glsl_sources(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/qt_glsl_sources.cpp SOURCES ${glsl_sources})
  target_sources(qt_shaders PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/qt_glsl_sources.cpp)
endif()

# The GLSL sources (stages and includes) for renderers that compose their own stages offline
# (at run time they are also available embedded: vk_glsl_compiler.h).
install(FILES ${QUINTESS_SHADER_STAGES} ${QUINTESS_GLSL_INCLUDES}
        DESTINATION ${CMAKE_INSTALL_DATADIR}/quintess/shaders)
