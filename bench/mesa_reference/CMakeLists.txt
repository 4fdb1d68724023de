# facet-mesa-reference: the scene drawn through Mesa's EGL + OpenGL ES 2.0, the
# peer picture and timing issue 5's bar is measured against (README.md here).
# facet-image-diff: the picture comparison, built wherever the apps are.
# FACET_BUILD_MESA_REFERENCE: ON (EGL and GLESv2 required), OFF, or AUTO (the
# default): ON where pkg-config finds egl and glesv2, not in cross builds (no
# target Mesa to run under qemu) nor in sanitizer builds (Mesa's own allocations
# are not facet's to leak-check). Only these tools link EGL; facet's libraries never do.
if(NOT TARGET facet_demo OR NOT TARGET facet::png OR NOT TARGET facet::gltf)
  return()
endif()
find_package(CLI11 REQUIRED)

add_library(facet_image_diff STATIC image_diff.cpp)
facet_target_options(facet_image_diff)
target_link_libraries(facet_image_diff PUBLIC facet::runtime)
add_executable(facet-image-diff image_diff_main.cpp)
facet_target_options(facet-image-diff)
target_link_libraries(facet-image-diff PRIVATE facet_image_diff facet_demo facet::png CLI11::CLI11)
if(FACET_BUILD_TESTS)
  find_package(GTest REQUIRED)  # its targets are local to tests/, where facet_add_test is defined
  include(GoogleTest)
  facet_add_test(facet_image_diff_test SOURCES image_diff_test.cpp LIBS facet_image_diff LABELS bench)
endif()

string(TOUPPER "${FACET_BUILD_MESA_REFERENCE}" mesa_reference)
if(mesa_reference STREQUAL "OFF")
  return()
endif()
set(why_not "")
if(CMAKE_CROSSCOMPILING)
  set(why_not "a cross build")
elseif(FACET_SANITIZE)
  set(why_not "a sanitizer build")
else()
  find_package(PkgConfig)
  if(PkgConfig_FOUND)
    pkg_check_modules(FACET_MESA IMPORTED_TARGET egl glesv2)
  endif()
  if(NOT FACET_MESA_FOUND)
    set(why_not "pkg-config finds no egl and glesv2 (Debian: libegl-dev libgles-dev)")
  endif()
endif()
if(why_not)
  if(mesa_reference STREQUAL "ON")
    message(FATAL_ERROR "FACET_BUILD_MESA_REFERENCE=ON, but ${why_not}")
  endif()
  message(STATUS "facet-mesa-reference not built: ${why_not}")
  return()
endif()

add_executable(facet-mesa-reference main.cpp egl_context.cpp gl_scene.cpp shaders.cpp)
facet_target_options(facet-mesa-reference)
target_link_libraries(facet-mesa-reference PRIVATE facet_demo facet::gltf facet::png CLI11::CLI11 PkgConfig::FACET_MESA)

if(NOT FACET_BUILD_TESTS)
  return()
endif()
# The command line and the file are checked before EGL starts: these need no driver.
set(run_tool ${PROJECT_SOURCE_DIR}/tests/apps/run_tool.cmake)
set(FACET_BENCH_SCENES "${PROJECT_SOURCE_DIR}/../shared/bench" CACHE PATH "the SPHERE10K glTF scenes")
add_test(NAME facet_mesa_reference.bad_size
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:facet-mesa-reference> "-DARGS=x.gltf|--size|0x1"
    -DEXPECT_STATUS=2 "-DEXPECT_STDERR=--size '0x1'" -P ${run_tool})
add_test(NAME facet_mesa_reference.missing_file
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:facet-mesa-reference>
    "-DARGS=${CMAKE_CURRENT_BINARY_DIR}/no-such-model.gltf" -DEXPECT_STATUS=3 "-DEXPECT_STDERR=no-such-model.gltf"
    -P ${run_tool})
set_tests_properties(facet_mesa_reference.bad_size facet_mesa_reference.missing_file PROPERTIES LABELS bench)

# Issue 5's bar: both SPHERE10K scenes within 1 % of Mesa llvmpipe's picture
# (pixels off by more than 24 levels). Skipped (77) where EGL cannot start.
if(EXISTS "${FACET_BENCH_SCENES}/sphere10k-gouraud.gltf")
  # No EGL vendor for glvnd to load: a clear error naming the EGL call, exit 5. The
  # scene is loaded before EGL is asked for, so this needs the bench scenes.
  add_test(NAME facet_mesa_reference.no_driver
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:facet-mesa-reference>
      "-DARGS=${FACET_BENCH_SCENES}/sphere10k-gouraud.gltf|--frames|1" -DEXPECT_STATUS=5
      "-DEXPECT_STDERR=no OpenGL ES 2.0 through EGL: eglGetPlatformDisplayEXT/eglGetDisplay failed" -P ${run_tool})
  set_tests_properties(facet_mesa_reference.no_driver PROPERTIES
    ENVIRONMENT "__EGL_VENDOR_LIBRARY_FILENAMES=${CMAKE_CURRENT_BINARY_DIR}/no-such-vendor.json")
  set_tests_properties(facet_mesa_reference.no_driver PROPERTIES LABELS bench)
endif()
if(TARGET facet-render AND EXISTS "${FACET_BENCH_SCENES}/sphere10k-gouraud.gltf")
  add_test(NAME facet_mesa_reference.sphere10k_within_bar
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/compare-mesa.sh --check 1 --frames 1 --warmup 0
      --render $<TARGET_FILE:facet-render> --reference $<TARGET_FILE:facet-mesa-reference>
      --diff $<TARGET_FILE:facet-image-diff> --scenes ${FACET_BENCH_SCENES}
      --out ${CMAKE_CURRENT_BINARY_DIR}/compare)
  set_tests_properties(facet_mesa_reference.sphere10k_within_bar PROPERTIES LABELS "mesa" SKIP_RETURN_CODE 77)
endif()
