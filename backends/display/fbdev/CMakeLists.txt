# facet::fbdev_display: the Linux framebuffer (/dev/fbN) display for the
# software backend (FACET_WITH_FBDEV; kernel headers only).
add_library(facet_fbdev_display
  fb_device.cpp
  fb_format.cpp
  fb_vsync.cpp
  fbdev_display.cpp)
add_library(facet::fbdev_display ALIAS facet_fbdev_display)
set_target_properties(facet_fbdev_display PROPERTIES EXPORT_NAME fbdev_display OUTPUT_NAME facet_fbdev_display)
facet_target_options(facet_fbdev_display)
# The screen memory's mmap takes an off_t: 64-bit file offsets on 32-bit ARM too.
target_compile_definitions(facet_fbdev_display PRIVATE _FILE_OFFSET_BITS=64)
target_link_libraries(facet_fbdev_display PUBLIC facet::display)
