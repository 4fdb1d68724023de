# facet::window_display: the desktop simulator's display, an SDL2 window with
# the mouse as touch and the keys as evdev codes (FACET_WITH_SDL; sdl2 and
# x11 through pkg-config: X11's headers give the connection's fd).
add_library(facet_window_display
  window_display.cpp
  window_gles2.cpp
  window_input.cpp
  window_keys.cpp
  window_pointer.cpp
  window_sdl.cpp)
add_library(facet::window_display ALIAS facet_window_display)
set_target_properties(facet_window_display PROPERTIES EXPORT_NAME window_display OUTPUT_NAME facet_window_display)
facet_target_options(facet_window_display)
# SDL's headers for the users of window_sdl.h, but not its -D_REENTRANT
# (pkg-config's cflags; nothing on glibc needs it), which would change the
# definitions the shared precompiled header was built with.
target_link_libraries(facet_window_display PUBLIC facet::display facet::runtime PRIVATE PkgConfig::FACET_SDL2)
target_include_directories(facet_window_display SYSTEM
  PUBLIC $<TARGET_PROPERTY:PkgConfig::FACET_SDL2,INTERFACE_INCLUDE_DIRECTORIES>)
