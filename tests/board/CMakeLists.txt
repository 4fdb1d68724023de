# The device conformance suite (docs/BOARD.md): GoogleTest programs for the
# emulated ARM board's kernel drivers (DRM on vkms, uinput/evdev, gpio-sim,
# vivid) and the device probe on them, cross-built for aarch64 and armhf with
# -DFACET_BOARD_TESTS=ON. They are not registered with gtest_discover_tests:
# run under qemu-user they would only skip. The aarch64 build registers, in
# board_tests.cmake, one boot of the board that runs them (its aarch64 build
# and the armhf build's) and one host entry per test that reads the guest's
# result, all labelled `board`.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FACET_BOARD_DEVICES IMPORTED_TARGET libdrm libevdev libgpiod)
if(NOT FACET_BOARD_DEVICES_FOUND)
  message(FATAL_ERROR "FACET_BOARD_TESTS: the device tests need libdrm, libevdev and libgpiod for the target "
                      "(toolchains/setup-cross.sh installs them for aarch64 and armhf); or -DFACET_BOARD_TESTS=OFF")
endif()
if(NOT TARGET facet_probe)
  message(FATAL_ERROR "FACET_BOARD_TESTS: the device tests test facet_probe too: keep FACET_WITH_PROBE on "
                      "(and FACET_WITH_CONFIG, which it needs)")
endif()

add_executable(facet_board_tests
  board_device.cpp
  drm_card.cpp drm_crc_capture.cpp vkms_crc.cpp vkms_crc_test.cpp drm_vkms_test.cpp
  uinput_device.cpp uinput_test.cpp
  gpio_sim_chip.cpp gpio_sim_test.cpp
  vivid_bars.cpp vivid_controls.cpp vivid_test.cpp
  probe_test.cpp)
# facet's own DRM display on vkms, with frames the software backend draws.
if(NOT FACET_HAVE_DRM)
  message(FATAL_ERROR "FACET_BOARD_TESTS: the DRM display's board tests need facet::drm_display (FACET_WITH_DRM)")
endif()
target_sources(facet_board_tests PRIVATE soft_scene_frames.cpp drm_display_board.cpp drm_display_test.cpp
  drm_display_options_test.cpp drm_display_figures_test.cpp)
# facet's GPIO input on gpio-sim, both implementations in one program.
if(NOT FACET_HAVE_GPIO)
  message(FATAL_ERROR "FACET_BOARD_TESTS: the GPIO input's board tests need facet::gpio (FACET_GPIO)")
endif()
target_sources(facet_board_tests PRIVATE gpio_input_test.cpp)
target_link_libraries(facet_board_tests PRIVATE facet::gpio facet::event_loop)
# Power, hotplug and the console around the DRM display.
target_sources(facet_board_tests PRIVATE drm_display_power_test.cpp drm_display_hotplug_test.cpp vt_session_test.cpp)
target_link_libraries(facet_board_tests PRIVATE facet::event_loop facet::vt)
# facet's fbdev display on vkms's fbdev emulation.
if(FACET_HAVE_FBDEV)
  target_sources(facet_board_tests PRIVATE fbdev_display_test.cpp)
  target_link_libraries(facet_board_tests PRIVATE facet::fbdev_display)
endif()
facet_target_options(facet_board_tests)
target_include_directories(facet_board_tests PRIVATE ${PROJECT_SOURCE_DIR})
# 64-bit file offsets on 32-bit ARM too: a dumb buffer's mmap offset needs them.
target_compile_definitions(facet_board_tests PRIVATE _FILE_OFFSET_BITS=64)
# facet_probe (backends/probe): built wherever these libraries are found, so here too.
target_link_libraries(facet_board_tests PRIVATE facet_probe facet::drm_display facet::display facet_demo
  PkgConfig::FACET_BOARD_DEVICES GTest::gtest GTest::gtest_main)
# facet's evdev input on the uinput devices (FACET_WITH_EVDEV: libevdev is here for the board).
if(NOT FACET_HAVE_EVDEV)
  message(FATAL_ERROR "FACET_BOARD_TESTS: the evdev input's board tests need facet::evdev_input (FACET_WITH_EVDEV)")
endif()
target_sources(facet_board_tests PRIVATE evdev_input_board_test.cpp evdev_gestures_board_test.cpp)
target_link_libraries(facet_board_tests PRIVATE facet::evdev_input facet::event_loop)
# The GLES2 backend on vkms through the GBM display, where the build has both,
# in the aarch64 program only: llvmpipe under the board's TCG takes over half a
# minute for its frames, and the armhf program would run the same Mesa code
# again (armhf's GLES2 backend runs its smoke set under qemu-user instead).
if(FACET_HAVE_GBM AND TARGET facet_gles2 AND CMAKE_SYSTEM_PROCESSOR STREQUAL "aarch64")
  target_sources(facet_board_tests PRIVATE gbm_display_test.cpp ${PROJECT_SOURCE_DIR}/bench/mesa_reference/image_diff.cpp)
  target_link_libraries(facet_board_tests PRIVATE facet::gbm_display facet::gles2)
endif()
# facet's camera texture on vivid (backends/camera, FACET_WITH_V4L2).
if(NOT FACET_HAVE_V4L2)
  message(FATAL_ERROR "FACET_BOARD_TESTS: the camera's board tests need facet::camera's V4L2 capture (FACET_WITH_V4L2)")
endif()
target_sources(facet_board_tests PRIVATE vivid_camera_test.cpp)
target_link_libraries(facet_board_tests PRIVATE facet::camera facet::soft)
set_target_properties(facet_board_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

if(CMAKE_SYSTEM_PROCESSOR STREQUAL "aarch64")
  # The armhf build of the same tests runs in the same boot (the arm64 kernel
  # runs 32-bit programs): the armhf preset's tree by default, "" for none.
  set(FACET_BOARD_ARMHF_TESTS "${PROJECT_SOURCE_DIR}/build/armhf/tests/board/facet_board_tests" CACHE FILEPATH
      "The armhf build of facet_board_tests, run in the same boot of the board (empty: none)")
  set(FACET_BOARD_EMULATOR_AARCH64 "${CMAKE_CROSSCOMPILING_EMULATOR}")
  set(FACET_BOARD_RUN "${PROJECT_SOURCE_DIR}/toolchains/board/run.sh")
  set(FACET_BOARD_CHECK "${CMAKE_CURRENT_SOURCE_DIR}/check_result.py")
  # Debian's python3 first, as tests/gltf does: check_result.py needs only its standard library.
  find_program(FACET_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(FACET_PYTHON3 python3 REQUIRED)
  configure_file(board_tests.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/board_tests.cmake @ONLY)
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/board_tests.cmake)
endif()
