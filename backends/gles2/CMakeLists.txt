# facet::gles2: the OpenGL ES 2.0 renderer, on a headless EGL context (libEGL,
# libGLESv2). facet::gles2_osmesa: the same renderer on Mesa's OSMesa context
# (desktop GL), a library of its own so that OSMesa's GL symbols and libGLESv2's
# never meet in one binary. Built where pkg-config finds them (FACET_WITH_GLES2,
# FACET_WITH_OSMESA; ../CMakeLists.txt).
set(facet_gles2_sources
  cpu_deform.cpp
  draw_binding.cpp
  frame_lights.cpp
  gl_caps.cpp
  gl_enums.cpp
  gl_state.cpp
  gles2_backend.cpp
  gles2_frame.cpp
  gles2_mesh.cpp
  gles2_resources.cpp
  gles2_texture.cpp
  offscreen_target.cpp
  screen_resolve.cpp
  screen_turn.cpp
  shader_cache.cpp
  shader_source.cpp)

# The renderer's sources are compiled once, into an object library that both
# backends' libraries take their objects from: they differ only in the context
# file. The sources include <GLES2/gl2.h> and nothing of EGL or OSMesa.
find_path(FACET_GLES2_HEADER_DIR GLES2/gl2.h)
if(FACET_HAVE_OSMESA AND NOT FACET_GLES2_HEADER_DIR)
  string(TOUPPER "${FACET_WITH_OSMESA}" wanted)
  if(wanted STREQUAL "ON")
    message(FATAL_ERROR "FACET_WITH_OSMESA=ON, but GLES2/gl2.h is not found (Debian: libgles-dev)")
  endif()
  message(STATUS "FACET_WITH_OSMESA: GLES2/gl2.h not found (Debian: libgles-dev); facet::gles2_osmesa not built")
  set(FACET_HAVE_OSMESA FALSE CACHE INTERNAL "facet::gles2_osmesa is built")
endif()
if(NOT (FACET_HAVE_GLES2 OR FACET_HAVE_OSMESA))
  return()
endif()
add_library(facet_gles2_renderer OBJECT ${facet_gles2_sources})
facet_target_options(facet_gles2_renderer)
if(FACET_GLES2_HEADER_DIR)
  target_include_directories(facet_gles2_renderer PRIVATE ${FACET_GLES2_HEADER_DIR})
endif()
target_link_libraries(facet_gles2_renderer PRIVATE facet::runtime)
facet_unity_build(facet_gles2_renderer)

if(FACET_HAVE_GLES2)
  add_library(facet_gles2 egl_context.cpp egl_error.cpp egl_target_context.cpp $<TARGET_OBJECTS:facet_gles2_renderer>)
  add_library(facet::gles2 ALIAS facet_gles2)
  set_target_properties(facet_gles2 PROPERTIES EXPORT_NAME gles2 OUTPUT_NAME facet_gles2)
  facet_target_options(facet_gles2)
  target_link_libraries(facet_gles2 PUBLIC facet::runtime PRIVATE PkgConfig::FACET_EGL_GLES2)
endif()

# facet::gles2_osmesa: the renderer on osmesa_context.cpp, linking libOSMesa
# (desktop GL, which exports the same gl* names as libGLESv2) instead of EGL and
# GLESv2: osmesa_context.h says why the two never share a binary.
if(FACET_HAVE_OSMESA)
  add_library(facet_gles2_osmesa osmesa_context.cpp $<TARGET_OBJECTS:facet_gles2_renderer>)
  add_library(facet::gles2_osmesa ALIAS facet_gles2_osmesa)
  set_target_properties(facet_gles2_osmesa PROPERTIES EXPORT_NAME gles2_osmesa OUTPUT_NAME facet_gles2_osmesa)
  facet_target_options(facet_gles2_osmesa)
  target_include_directories(facet_gles2_osmesa PRIVATE ${FACET_GLES2_HEADER_DIR})
  target_link_libraries(facet_gles2_osmesa PUBLIC facet::runtime PRIVATE PkgConfig::FACET_OSMESA)
endif()
