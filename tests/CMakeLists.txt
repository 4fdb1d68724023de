# facet's test suite. Every test binary is a GoogleTest program registered with
# ctest through gtest_discover_tests(DISCOVERY_MODE PRE_TEST), so cross builds
# never run target binaries at build time.
find_package(GTest REQUIRED)
include(GoogleTest)

# Builds just the test programs labelled bitexact (the golden images, the
# software rasterizer, exact math): what .ci/run's float ARM builds run.
add_custom_target(facet_bitexact_tests)

# The glTF test corpus (public sample files, ../shared/gltf beside the checkout):
# the tests that read its files skip where it is not there.
set(FACET_GLTF_CORPUS "${PROJECT_SOURCE_DIR}/../shared/gltf" CACHE PATH
    "The glTF test corpus (sample-assets/, asset-generator/, validator/, tinygltf-models/)")
if(IS_DIRECTORY "${FACET_GLTF_CORPUS}/sample-assets")
  set(FACET_HAVE_GLTF_CORPUS TRUE)
else()
  set(FACET_HAVE_GLTF_CORPUS FALSE)
  message(STATUS "glTF corpus not found at ${FACET_GLTF_CORPUS}: skipping the tests that render its files "
                 "(set FACET_GLTF_CORPUS)")
endif()
# Where the tests find their files, given at run time (tests/support/test_paths.h):
# no absolute path on a compile line, so ccache shares the objects between clones.
set(FACET_TEST_PATHS_ENVIRONMENT "FACET_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "FACET_GLTF_CORPUS=${FACET_GLTF_CORPUS}")

# facet_add_test(<name> SOURCES <files...> [LIBS <targets...>] [LABELS <labels...>]
#                [UNITY_SKIP <files...>])
# The sources compile in unity batches (facet_unity_build) but those in
# UNITY_SKIP, whose anonymous-namespace names repeat another file's.
function(facet_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS;UNITY_SKIP" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  facet_target_options(${name})
  facet_unity_build(${name} SKIP ${ARG_UNITY_SKIP})
  # facet::runtime for its definitions (FACET_FIXED_POINT), which the shared
  # precompiled header was built with: GCC refuses it under other ones.
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} facet::runtime facet_test_paths GTest::gtest GTest::gtest_main
    GTest::gmock)
  target_precompile_headers(${name} REUSE_FROM facet_test_pch)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 TEST_LIST ${name}_TESTS)
  # The labels and paths go on once ctest knows the discovered tests: given to
  # gtest_discover_tests(PROPERTIES), a list of them would keep only its first
  # (CMake 3.25 flattens the list), and `ctest -L golden` would find nothing.
  set(labels_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
  file(WRITE "${labels_file}"
    "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\"\n"
    "    ENVIRONMENT \"${FACET_TEST_PATHS_ENVIRONMENT}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_file}")
  if("bitexact" IN_LIST ARG_LABELS)
    add_dependencies(facet_bitexact_tests ${name})
  endif()
endfunction()

# What a test that runs Mesa needs (FACET_MESA_ENVIRONMENT): tests/apps and tests/gles2.
include(${CMAKE_CURRENT_SOURCE_DIR}/mesa_test_environment.cmake)

# The documentation and the headers cite no issue by number ("issue 5" means
# nothing to a reader of the repository): scripts/check-no-issue-numbers.py,
# host Python and the standard library only, so it runs in every build.
find_program(FACET_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(FACET_PYTHON3 python3)
if(FACET_PYTHON3)
  add_test(NAME docs.no_issue_numbers
    COMMAND ${FACET_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check-no-issue-numbers.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs.no_issue_numbers PROPERTIES LABELS docs)
endif()

add_subdirectory(support)
add_subdirectory(core)
if(TARGET facet_config)
  add_subdirectory(config)
endif()
add_subdirectory(math)
add_subdirectory(soft)
add_subdirectory(scene)
add_subdirectory(animation)
add_subdirectory(particles)
add_subdirectory(procedural)
if(TARGET facet_gltf)
  add_subdirectory(gltf)
endif()
add_subdirectory(install)
add_subdirectory(golden)
add_subdirectory(render)
add_subdirectory(picking)
add_subdirectory(probe)
add_subdirectory(display)
add_subdirectory(input)
add_subdirectory(evdev)
add_subdirectory(loop)
if(FACET_HAVE_GPIO)
  add_subdirectory(gpio)
endif()
add_subdirectory(camera)
if(FACET_HAVE_DRM)
  add_subdirectory(display/drm)
endif()
if(FACET_HAVE_SDL)
  add_subdirectory(display/window)
endif()
if(FACET_HAVE_FBDEV)
  add_subdirectory(display/fbdev)
  add_subdirectory(display/panel)
  add_subdirectory(display/backlight)
endif()
if(FACET_HAVE_GBM)
  add_subdirectory(display/gbm)
endif()
add_subdirectory(apps)
add_subdirectory(cross)
add_subdirectory(layers)
add_subdirectory(fuzz)
# The GLES2 smoke set's programs (tests/gles2: cross builds), a target that is
# there in every build so that the ARM stages can always name it.
add_custom_target(facet_gles2_smoke)
if(TARGET facet_gles2)
  add_subdirectory(gles2)
endif()
if(FACET_BOARD_TESTS)
  add_subdirectory(board)
endif()
