# The desktop window display (backends/display/window/): its input without a
# window (keys, pointer geometry, SDL events into the queue), and the window
# itself on an Xvfb server each test starts (xvfb_server.h): pixels read back
# with XGetImage, real X input through XTest, the close ending the loop.
facet_add_test(window_input_tests SOURCES window_input_test.cpp LIBS facet::window_display LABELS display window)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FACET_XTEST IMPORTED_TARGET xtst)
if(FACET_XTEST_FOUND)
  facet_add_test(window_display_tests SOURCES window_display_test.cpp x11_client.cpp xvfb_server.cpp
    LIBS facet::window_display facet::event_loop facet_demo facet_display_option PkgConfig::FACET_XTEST LABELS display window
    UNITY_SKIP x11_client.cpp)
else()
  message(STATUS "window display tests: pkg-config finds no xtst (libxtst-dev); only the input tests are built")
endif()
# In sanitizer builds, what LeakSanitizer needs to leave SDL's D-Bus library
# alone (.ci/lsan-sdl.supp says why), set once ctest knows the discovered
# tests (a modification: facet_add_test's ENVIRONMENT stays as it is).
if(FACET_SANITIZE AND TARGET window_display_tests)
  set(lsan_file "${CMAKE_CURRENT_BINARY_DIR}/window_display_tests_lsan.cmake")
  file(WRITE "${lsan_file}"
    "if(window_display_tests_TESTS)\n  set_tests_properties(\${window_display_tests_TESTS} PROPERTIES\n"
    "    ENVIRONMENT_MODIFICATION \"LSAN_OPTIONS=set:suppressions=${PROJECT_SOURCE_DIR}/.ci/lsan-sdl.supp\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${lsan_file}")
endif()
