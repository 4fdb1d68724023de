# The fbdev display against a framebuffer in memory (fake_fb_device.h): the
# format from the bit fields, pans, the self-disabling vsync wait, blanking,
# turned panels (the real framebuffer: tests/board/fbdev_display_test.cpp).
facet_add_test(fbdev_display_tests
  SOURCES fb_format_test.cpp fbdev_display_test.cpp
  LIBS facet::fbdev_display
  LABELS display fbdev)
