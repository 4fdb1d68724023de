# facet::drm_display: the DRM/KMS dumb-buffer display for the software backend
# (libdrm; FACET_WITH_DRM).
add_library(facet_drm_display
  drm_atomic.cpp
  drm_atomic_properties.cpp
  drm_card.cpp
  drm_choice.cpp
  drm_display.cpp
  drm_display_hotplug.cpp
  drm_display_power.cpp
  drm_dumb_buffer.cpp
  drm_output.cpp
  drm_panel_orientation.cpp
  drm_uevent.cpp)
add_library(facet::drm_display ALIAS facet_drm_display)
set_target_properties(facet_drm_display PROPERTIES EXPORT_NAME drm_display OUTPUT_NAME facet_drm_display)
facet_target_options(facet_drm_display)
# A dumb buffer's mmap offset is 64 bits: 64-bit file offsets on 32-bit ARM too.
target_compile_definitions(facet_drm_display PRIVATE _FILE_OFFSET_BITS=64)
target_link_libraries(facet_drm_display PUBLIC facet::display facet::vt PkgConfig::FACET_LIBDRM)
