# facet::gbm_display: DRM/KMS through GBM and EGL for the GLES2 backend (libgbm,
# libEGL, libdrm; FACET_WITH_GBM). It chooses its output with facet::drm_display's
# selection code, which it links.
add_library(facet_gbm_display gbm_display.cpp gbm_egl.cpp gbm_framebuffers.cpp)
add_library(facet::gbm_display ALIAS facet_gbm_display)
set_target_properties(facet_gbm_display PROPERTIES EXPORT_NAME gbm_display OUTPUT_NAME facet_gbm_display)
facet_target_options(facet_gbm_display)
target_link_libraries(facet_gbm_display PUBLIC facet::display facet::drm_display PkgConfig::FACET_GBM_EGL PRIVATE facet::loop)
