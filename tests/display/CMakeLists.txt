# The display interface and the headless display (backends/display/): mode
# requests and shared checks, the PNG sequence's names, simulated flips on a
# fake clock, the ring, turned panels, and the same bytes as the offline render.
facet_add_test(display_tests SOURCES display_desc_test.cpp frame_pattern_test.cpp headless_display_test.cpp
  LIBS facet::display facet::png LABELS display)
facet_add_test(display_render_tests SOURCES headless_render_test.cpp LIBS facet::display facet_demo LABELS display)
# --display for the tools (apps/common/display_option.h).
facet_add_test(display_option_tests SOURCES display_option_test.cpp LIBS facet_display_option LABELS display)
if(TARGET facet_drm_display)
  target_compile_definitions(display_option_tests PRIVATE FACET_HAVE_DRM=1)
else()
  target_compile_definitions(display_option_tests PRIVATE FACET_HAVE_DRM=0)
endif()
if(TARGET facet_window_display)
  target_compile_definitions(display_option_tests PRIVATE FACET_HAVE_WINDOW=1)
else()
  target_compile_definitions(display_option_tests PRIVATE FACET_HAVE_WINDOW=0)
endif()
add_subdirectory(vt)
if(TARGET facet_fbdev_display)
  target_compile_definitions(display_option_tests PRIVATE FACET_HAVE_FBDEV=1)
else()
  target_compile_definitions(display_option_tests PRIVATE FACET_HAVE_FBDEV=0)
endif()
