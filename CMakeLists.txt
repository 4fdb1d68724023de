# facet: a 3D rendering runtime for constrained devices.
# Libraries: facet::runtime (platform-free core, one library a runtime/ folder), facet::null, facet::soft (software
# scanline renderer), facet::png (headless PNG display). Apps, tests and benchmarks on top.
cmake_minimum_required(VERSION 3.25)
project(facet VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FACET_MINIMAL "Only the libraries a device links: no PNG, apps, tests, benchmarks or device probe" OFF)
if(FACET_MINIMAL)  # overrides the five options below (a normal variable wins over option() and the cache)
  foreach(feature FACET_WITH_PNG FACET_BUILD_APPS FACET_BUILD_TESTS FACET_BUILD_BENCH FACET_WITH_PROBE)
    set(${feature} OFF)
  endforeach()
endif()
option(FACET_FIXED_POINT "Make facet::real a Q16.16 fixed-point type instead of float" OFF)
option(FACET_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(FACET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FACET_WITH_PNG "Build the PNG writer (libpng)" ON)
option(FACET_WITH_GLTF "Build the glTF 2.0 loader facet::gltf (tinygltf, nlohmann-json, stb_image; header-only)" ON)
option(FACET_WITH_CONFIG "Build the device configuration library facet::config (nlohmann-json; header-only)" ON)
option(FACET_BUILD_APPS "Build facet-render, facet-bench and the examples" ON)
option(FACET_BUILD_TESTS "Build the test suite" ON)
option(FACET_BUILD_BENCH "Build the Google Benchmark microbenchmarks" ON)
option(FACET_FUZZ "Also build libFuzzer targets (needs clang)" OFF)
option(FACET_BOARD_TESTS "Build the device tests that run in the emulated ARM board (docs/BOARD.md; aarch64 and armhf)" OFF)
set(FACET_WITH_GLES2 AUTO CACHE STRING "Build facet::gles2, the OpenGL ES 2.0 backend over EGL: ON, OFF, or AUTO (ON where pkg-config finds egl and glesv2)")
set(FACET_WITH_PROBE AUTO CACHE STRING "Build facet_probe and facet-probe, which list a machine's DRM, fbdev, input, GPIO and V4L2 devices: ON, OFF, or AUTO (ON where pkg-config finds libdrm, libevdev and libgpiod)")
set(FACET_WITH_DRM AUTO CACHE STRING "Build facet::drm_display, the DRM/KMS dumb-buffer display (libdrm): ON, OFF, or AUTO (ON where pkg-config finds libdrm)")
set(FACET_WITH_JPEG AUTO CACHE STRING "Decode MJPEG camera frames in facet::camera (libjpeg-turbo): ON, OFF, or AUTO (ON where pkg-config finds libjpeg)")
set(FACET_WITH_V4L2 AUTO CACHE STRING "Build facet::camera's V4L2 capture and camera texture (the kernel's videodev2.h only): ON, OFF, or AUTO (ON where the header is found)")
set(FACET_WITH_OSMESA AUTO CACHE STRING "Build facet::gles2_osmesa, the GLES2 backend on Mesa's OSMesa context: ON, OFF, or AUTO (ON where pkg-config finds osmesa)")

include(GNUInstallDirs)
include(cmake/FacetCompileOptions.cmake)
include(cmake/FacetCompilerCache.cmake)

find_package(glm REQUIRED)
# scripts/check-layers.py: the build and ctest check every include against the
# layer order (runtime/CMakeLists.txt, tests/layers).
find_package(Python3 COMPONENTS Interpreter)
if(FACET_WITH_PNG)
  find_package(PNG REQUIRED)
endif()
if((FACET_BUILD_APPS OR FACET_BUILD_TESTS) AND NOT (FACET_WITH_GLTF AND FACET_WITH_PNG AND FACET_WITH_CONFIG))
  message(FATAL_ERROR "the apps and tests read glTF, write PNG and read the device configuration: keep "
                      "FACET_WITH_GLTF, FACET_WITH_PNG and FACET_WITH_CONFIG on, "
                      "or turn FACET_BUILD_APPS, FACET_BUILD_TESTS and FACET_BUILD_BENCH off (FACET_MINIMAL)")
endif()

add_subdirectory(runtime)
add_subdirectory(backends)
if(FACET_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(FACET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FACET_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(cmake/FacetInstall.cmake)
