# The desktop window display (backends/display/window/): its input without a
# window (keys, pointer geometry, SDL events into the queue), and the window
# itself on an Xvfb server each test starts (xvfb_server.h): pixels read back
# with XGetImage, real X input through XTest, the close ending the loop.
facet_add_test(window_input_tests SOURCES window_input_test.cpp LIBS facet::window_display LABELS display window)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FACET_XTEST IMPORTED_TARGET xtst)
if(FACET_XTEST_FOUND)
  facet_add_test(window_display_tests SOURCES window_display_test.cpp x11_client.cpp xvfb_server.cpp
    LIBS facet::window_display facet::event_loop facet_demo PkgConfig::FACET_XTEST LABELS display window
    UNITY_SKIP x11_client.cpp)
else()
  message(STATUS "window display tests: pkg-config finds no xtst (libxtst-dev); only the input tests are built")
endif()
