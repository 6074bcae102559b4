# The quintess library. Each area of host/src is an object library with its own source list and
# dependencies (host/src/<area>/sources.cmake) so that its tests can be built and linked on their
# own; the installed library `quintess` (shared) is all of them together.
set(QUINTESS_AREAS io patch eval image bb mesh pn g1 pose load vk render)
set(QUINTESS_AREA_TARGETS)

foreach(area ${QUINTESS_AREAS})
  set(AREA_SOURCES)
  set(AREA_DEPS)
  include(src/${area}/sources.cmake)
  if(AREA_SOURCES)
    list(TRANSFORM AREA_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/src/${area}/)
    add_library(qt_${area} OBJECT ${AREA_SOURCES})
    target_include_directories(qt_${area}
      PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
             $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/shaders>
      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/${area} ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(qt_${area} PUBLIC glm::glm ${AREA_DEPS} PRIVATE quintess_build_flags)
    list(APPEND QUINTESS_AREA_TARGETS qt_${area})
  endif()
endforeach()

# The embedded SPIR-V of shaders/ (qt_shaders) goes into the library like an area.
if(TARGET qt_shaders)
  list(APPEND QUINTESS_AREA_TARGETS qt_shaders)
endif()

add_library(quintess SHARED)
add_library(quintess::quintess ALIAS quintess)
# Linked directly, an object library adds its objects and its usage requirements (the external
# libraries its area needs) to the library.
target_link_libraries(quintess PRIVATE ${QUINTESS_AREA_TARGETS})
target_include_directories(quintess PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/shaders>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(quintess PUBLIC Vulkan::Vulkan glm::glm PRIVATE quintess_build_flags)
# The public headers need C++20 (std::span, designated initialisers): a requirement of every
# client, exported with the target (INTERFACE_COMPILE_FEATURES) and in quintess.pc.
target_compile_features(quintess PUBLIC cxx_std_20)
set_target_properties(quintess PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0
  EXPORT_NAME quintess)

# ---- install and exported package: find_package(quintess 0.1) -> quintess::quintess ----
include(CMakePackageConfigHelpers)
install(TARGETS quintess EXPORT quintessTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/quintess DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The GPU buffer layouts shared by C++ and GLSL (included by vk_tessellation.h).
install(FILES ${PROJECT_SOURCE_DIR}/shaders/quintess_shared.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quintess)
install(EXPORT quintessTargets NAMESPACE quintess::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quintess)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/quintessConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/quintessConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quintess)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/quintessConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/quintessConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/quintessConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quintess)
# quintess.pc locates itself (${pcfiledir}), so that it is right for whatever prefix the
# package is installed to (cmake --install --prefix), not only CMAKE_INSTALL_PREFIX.
file(RELATIVE_PATH QUINTESS_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
configure_file(${PROJECT_SOURCE_DIR}/cmake/quintess.pc.in ${CMAKE_CURRENT_BINARY_DIR}/quintess.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/quintess.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
