# The DRM display's choices from the kernel's lists, and its candidate
# logging, without a card (the card itself is tested on the emulated board,
# tests/board/drm_display_test.cpp).
facet_add_test(drm_display_tests
  SOURCES drm_atomic_test.cpp drm_choice_test.cpp drm_candidates_test.cpp drm_panel_orientation_test.cpp drm_uevent_test.cpp
  LIBS facet::drm_display
  LABELS display)
