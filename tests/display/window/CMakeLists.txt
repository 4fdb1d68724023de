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
# (.ci/lsan-sdl.supp) and Mesa (.ci/lsan-mesa.supp: the GLES2 test's context)
# alone: LSan takes one suppression file, so the two are joined here, and the
# DRI driver is preloaded as mesa_test_environment.cmake does, with Mesa's EGL
# vendor library too (SDL unloads libEGL when its last GL window goes, and
# libglvnd then drops libEGL_mesa, whose blocks would be "<unknown module>"). Set once ctest
# knows the discovered tests, as modifications: facet_add_test's ENVIRONMENT
# stays as it is.
if(FACET_SANITIZE AND TARGET window_display_tests)
  set(supp_files ${PROJECT_SOURCE_DIR}/.ci/lsan-sdl.supp ${PROJECT_SOURCE_DIR}/.ci/lsan-mesa.supp)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${supp_files})
  set(joined "")
  foreach(supp IN LISTS supp_files)
    file(READ "${supp}" text)
    string(APPEND joined "${text}")
  endforeach()
  set(window_supp "${CMAKE_CURRENT_BINARY_DIR}/lsan-window.supp")
  file(WRITE "${window_supp}" "${joined}")
  set(suppressions "LSAN_OPTIONS=set:suppressions=${window_supp}")
  find_file(FACET_MESA_EGL_VENDOR libEGL_mesa.so.0
    PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} /usr/lib64 /usr/lib NO_DEFAULT_PATH
    DOC "Mesa's EGL vendor library, preloaded for the window tests in sanitizer builds")
  set(preload ${FACET_MESA_DRI_DRIVER} ${FACET_MESA_EGL_VENDOR})
  list(FILTER preload EXCLUDE REGEX "-NOTFOUND$")
  set(gles2_modification "${suppressions}")
  if(preload)
    list(JOIN preload ":" preload)
    string(APPEND gles2_modification ";LD_PRELOAD=set:${preload};ASAN_OPTIONS=string_append::verify_asan_link_order=0")
  endif()
  # Only the GLES2 test runs Mesa: the others go without the preload (each
  # process would map the driver for nothing).
  set(gles2_test WindowDisplayTest.AGles2ContextsClearReachesTheWindow)
  set(lsan_file "${CMAKE_CURRENT_BINARY_DIR}/window_display_tests_lsan.cmake")
  file(WRITE "${lsan_file}"
    "if(window_display_tests_TESTS)\n"
    "  set_tests_properties(\${window_display_tests_TESTS} PROPERTIES ENVIRONMENT_MODIFICATION \"${suppressions}\")\n"
    "  if(\"${gles2_test}\" IN_LIST window_display_tests_TESTS)\n"
    "    set_tests_properties(${gles2_test} PROPERTIES ENVIRONMENT_MODIFICATION \"${gles2_modification}\")\n"
    "  endif()\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${lsan_file}")
endif()
