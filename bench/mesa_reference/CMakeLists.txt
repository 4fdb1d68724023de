# The Mesa comparison (README.md here): facet-image-diff, the picture comparison,
# built wherever the apps are; and issue 5's bar, scripts/compare-mesa.sh, which
# compares facet-render's software picture with its GLES2 backend's on Mesa
# llvmpipe. That test needs facet::gles2 (FACET_WITH_GLES2) and skips (77) where
# EGL cannot start.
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
if(NOT FACET_BUILD_TESTS)
  return()
endif()
find_package(GTest REQUIRED)  # its targets are local to tests/, where facet_add_test is defined
include(GoogleTest)
facet_add_test(facet_image_diff_test SOURCES image_diff_test.cpp LIBS facet_image_diff LABELS bench)

if(NOT TARGET facet_gles2 OR NOT TARGET facet-render)
  return()
endif()
include(${PROJECT_SOURCE_DIR}/tests/mesa_test_environment.cmake)
set(FACET_BENCH_SCENES "${PROJECT_SOURCE_DIR}/../shared/bench" CACHE PATH "the SPHERE10K glTF scenes")
if(NOT EXISTS "${FACET_BENCH_SCENES}/sphere10k-gouraud.gltf")
  message(STATUS "SPHERE10K scenes not found at ${FACET_BENCH_SCENES}: no Mesa comparison test (set FACET_BENCH_SCENES)")
  return()
endif()
set(compare_mesa bash ${PROJECT_SOURCE_DIR}/scripts/compare-mesa.sh --render $<TARGET_FILE:facet-render>
  --diff $<TARGET_FILE:facet-image-diff> --scenes ${FACET_BENCH_SCENES})

# Issue 5's bar: both SPHERE10K scenes within 1 % of Mesa llvmpipe's picture
# (pixels off by more than 24 levels). Skipped (77) where EGL cannot start.
add_test(NAME compare_mesa.sphere10k_within_bar
  COMMAND ${compare_mesa} --check 1 --out ${CMAKE_CURRENT_BINARY_DIR}/compare)
set_tests_properties(compare_mesa.sphere10k_within_bar PROPERTIES LABELS "mesa;gles2" SKIP_RETURN_CODE 77)
facet_mesa_test_properties(compare_mesa.sphere10k_within_bar)

# No EGL vendor for glvnd to load: the script says so and exits 77, ctest's
# skip, rather than failing the bar.
add_test(NAME compare_mesa.no_egl_is_a_skip
  COMMAND ${CMAKE_COMMAND} -DTOOL=bash
    "-DARGS=${PROJECT_SOURCE_DIR}/scripts/compare-mesa.sh|--render|$<TARGET_FILE:facet-render>|--diff|$<TARGET_FILE:facet-image-diff>|--scenes|${FACET_BENCH_SCENES}|--out|${CMAKE_CURRENT_BINARY_DIR}/compare-no-egl"
    -DEXPECT_STATUS=77 "-DEXPECT_STDERR=skipped, no EGL/GLES2 driver"
    -P ${PROJECT_SOURCE_DIR}/tests/apps/run_tool.cmake)
set_tests_properties(compare_mesa.no_egl_is_a_skip PROPERTIES LABELS "mesa;gles2"
  ENVIRONMENT "__EGL_VENDOR_LIBRARY_FILENAMES=${CMAKE_CURRENT_BINARY_DIR}/no-such-vendor.json")
facet_mesa_test_properties(compare_mesa.no_egl_is_a_skip)
