# The GLES2 backend's tests, label gles2: its unit tests and its agreement with
# the software backend's golden pictures. Each test is registered twice: as is,
# and with FACET_GLES2_STRICT=1 (prefix "strict."), the backend's strict mode:
# every optional extension masked and ES 2.0's minimum limits, so the fallbacks
# run on a driver that has everything. Both on Mesa held to ES 2.0 in software.
# Not labelled golden: the golden comparison count is checked across CPUs, and
# these are host-only. Without a GL ES 2.0 device the tests skip, or fail where
# FACET_REQUIRE_GLES2=1 (gles2_fixture.h).
# ../mesa_test_environment.cmake: llvmpipe held to ES 2.0, surfaceless EGL, and
# in sanitizer builds what LeakSanitizer needs to leave Mesa's caches alone.
set(gles2_env ${FACET_MESA_ENVIRONMENT} ${FACET_TEST_PATHS_ENVIRONMENT})
# image_diff.cpp is compiled in, not linked: bench/ comes after tests/ and may be off.
set(image_diff ${PROJECT_SOURCE_DIR}/bench/mesa_reference/image_diff.cpp)

# Labels and environment go on through a ctest include file once ctest knows the
# discovered tests (as facet_add_test's labels do: gtest_discover_tests'
# PROPERTIES would flatten the list of variables).
function(facet_gles2_properties name test_list)
  set(file "${CMAKE_CURRENT_BINARY_DIR}/${name}_properties.cmake")
  set(modification "")
  if(FACET_MESA_ENVIRONMENT_MODIFICATION)
    set(modification " ENVIRONMENT_MODIFICATION \"${FACET_MESA_ENVIRONMENT_MODIFICATION}\"")
  endif()
  file(WRITE "${file}" "if(${test_list})\n  set_tests_properties(\${${test_list}} PROPERTIES LABELS gles2 "
                       "ENVIRONMENT \"${ARGN}\"${modification})\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${file}")
endfunction()

# facet_gles2_register(<target> <prefix> <environment...>): one more registration
# of the target's tests, named <prefix><test>.
function(facet_gles2_register target prefix)
  string(MAKE_C_IDENTIFIER "${target}_${prefix}" list)
  gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 TEST_PREFIX "${prefix}"
    TEST_LIST ${list}_TESTS)
  facet_gles2_properties(${list} ${list}_TESTS ${ARGN})
endfunction()

# facet_gles2_test(<name> SOURCES <files...> LIBS <targets...>): built once,
# registered as is and strict.
function(facet_gles2_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  facet_add_test(${name} SOURCES ${ARG_SOURCES} ${image_diff} LIBS ${ARG_LIBS} LABELS gles2)
  facet_gles2_properties(${name} ${name}_TESTS ${gles2_env})
  facet_gles2_register(${name} "strict." ${gles2_env} FACET_GLES2_STRICT=1)
endfunction()

# The corpus models are compared where the corpus is (tests/CMakeLists.txt).
function(facet_agreement_definitions target)
  if(FACET_HAVE_GLTF_CORPUS)
    target_compile_definitions(${target} PRIVATE FACET_HAVE_GLTF_CORPUS=1)
  endif()
endfunction()

# Cross builds (tests under qemu-user, llvmpipe on EGL surfaceless): a smoke
# set only, label gles2_smoke, which the ARM stages run within the CI budget's
# gles2-cross line: the two test programs the set needs (target
# facet_gles2_smoke builds just them) and a few of their tests, each by its
# GoogleTest filter: coverage, the 565 dither and the anti-aliased resolve
# offscreen, and on a pbuffer screen the dither and one scene's agreement with
# the software backend through the GPU resolve pass.
set(gles2_smoke_tests
  "facet_gles2_backend_test:Gles2Coverage.ATriangleFillsThePixelsWhoseCentresItCovers"
  "facet_gles2_backend_test:Gles2Formats.Rgb565IsDitheredAsTheSoftwareBackendDithers"
  "facet_gles2_backend_test:Gles2/Gles2AntiAliasing.EdgePixelsAreTheRoundedMeanOfTheirSamples/grid2x2"
  "facet_gles2_screen_test:Gles2Screen.TheDitherIsTheSoftwareBackendsPixelForPixel"
  "facet_gles2_screen_test:Gles2Screen/ScreenAgreement.AgreesWithTheSoftwareBackendAndTheOffscreenPath/cube_rgb565_dither_aa2")
if(TARGET facet_gles2 AND CMAKE_CROSSCOMPILING)
  add_executable(facet_gles2_backend_test gles2_backend_test.cpp ${image_diff})
  set(smoke_targets facet_gles2_backend_test)
  target_link_libraries(facet_gles2_backend_test PRIVATE facet::gles2 facet_test_paths GTest::gtest GTest::gtest_main)
  if(TARGET facet_demo AND TARGET facet::png)
    add_executable(facet_gles2_screen_test screen_test.cpp ${image_diff})
    target_link_libraries(facet_gles2_screen_test PRIVATE facet::gles2 facet::soft facet_demo facet::png
      facet_test_paths GTest::gtest GTest::gtest_main)
    list(APPEND smoke_targets facet_gles2_screen_test)
  endif()
  foreach(target ${smoke_targets})
    facet_target_options(${target})
    add_dependencies(facet_gles2_smoke ${target})
  endforeach()
  # 32-bit ARM: llvmpipe's JIT under qemu-arm (qemu-user; on the emulated
  # board it draws right) draws these shaders' colours wrong (a flat triangle
  # 255,120,120 for 200,60,120) where softpipe, Mesa's rasterizer without a
  # JIT, draws them right; the smoke set runs on softpipe there.
  set(smoke_env ${gles2_env} FACET_REQUIRE_GLES2=1)
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^arm")
    list(APPEND smoke_env GALLIUM_DRIVER=softpipe)
  endif()
  foreach(entry ${gles2_smoke_tests})
    string(REPLACE ":" ";" parts "${entry}")
    list(GET parts 0 target)
    list(GET parts 1 filter)
    if(NOT TARGET ${target})
      continue()
    endif()
    add_test(NAME gles2_smoke.${filter} COMMAND ${target} --gtest_filter=${filter})
    # The filter must find its test: a renamed test fails here, not passes empty.
    set_tests_properties(gles2_smoke.${filter} PROPERTIES LABELS "gles2_smoke;gles2"
      PASS_REGULAR_EXPRESSION "\\[  PASSED  \\] 1 test\\."
      FAIL_REGULAR_EXPRESSION "\\[  SKIPPED \\]|\\[  FAILED  \\]"
      ENVIRONMENT "${smoke_env}")
  endforeach()
  return()
endif()

if(TARGET facet_gles2)
  facet_gles2_test(facet_gles2_backend_test SOURCES gles2_backend_test.cpp LIBS facet::gles2)
  # The contract's checks alike on the null, software and GLES2 backends.
  facet_gles2_test(facet_backend_contract_test SOURCES backend_contract_test.cpp
    LIBS facet::gles2 facet::soft facet::null)
  facet_gles2_test(facet_gles2_deformation_test SOURCES deformation_test.cpp tube_model.cpp tube_scene.cpp
    LIBS facet::gles2 facet::png)
  facet_gles2_test(facet_gles2_deformation_agreement_test SOURCES deformation_agreement_test.cpp tube_model.cpp
    tube_scene.cpp LIBS facet::gles2 facet::soft facet::png)
  facet_gles2_test(facet_gles2_shader_test SOURCES shader_test.cpp ${PROJECT_SOURCE_DIR}/tests/soft/every_path_scene.cpp
    LIBS facet::gles2 facet::soft facet::png)
  # A binary of its own: the counting operator new replaces the global one.
  facet_gles2_test(facet_gles2_allocation_test SOURCES allocation_test.cpp tube_model.cpp
    ${PROJECT_SOURCE_DIR}/tests/soft/every_path_scene.cpp LIBS facet::gles2 facet_counting_allocator)
  if(TARGET facet_demo AND TARGET facet::png AND TARGET facet::gltf)
    facet_gles2_test(facet_gles2_agreement_test SOURCES agreement_test.cpp
      LIBS facet::gles2 facet_demo facet::gltf facet::png)
    facet_agreement_definitions(facet_gles2_agreement_test)
    # The on-screen path: frames in a pbuffer screen's default framebuffer.
    facet_gles2_test(facet_gles2_screen_test SOURCES screen_test.cpp LIBS facet::gles2 facet::soft facet_demo facet::png)
  endif()

  # No EGL vendor for glvnd to load: create() must say device_unavailable and
  # name the EGL call, not crash. The filter must find the one test.
  add_test(NAME gles2.no_egl
    COMMAND facet_gles2_backend_test --gtest_filter=Gles2Create.WithoutAnEglDriverCreateNamesTheEglCallThatFailed)
  set_tests_properties(gles2.no_egl PROPERTIES LABELS gles2
    ENVIRONMENT "__EGL_VENDOR_LIBRARY_FILENAMES=${CMAKE_CURRENT_BINARY_DIR}/no-such-vendor.json;FACET_EXPECT_NO_EGL=1"
    PASS_REGULAR_EXPRESSION "\\[  PASSED  \\] 1 test\\.")
  facet_mesa_test_properties(gles2.no_egl)
endif()

# The same agreement on Mesa's OSMesa context: its own executable, since
# facet::gles2_osmesa's desktop GL must never meet libGLESv2 in one binary. Not
# facet_add_test, whose registration has no prefix for its tests to tell them
# from the EGL executable's: the same lines with "osmesa." and "osmesa.strict.".
if(TARGET facet_gles2_osmesa AND TARGET facet_demo AND TARGET facet::png AND TARGET facet::gltf)
  add_executable(facet_gles2_osmesa_agreement_test agreement_test.cpp ${image_diff})
  facet_target_options(facet_gles2_osmesa_agreement_test)
  target_link_libraries(facet_gles2_osmesa_agreement_test PRIVATE facet::gles2_osmesa facet_demo facet::gltf
    facet::png facet_test_paths GTest::gtest GTest::gtest_main)
  target_precompile_headers(facet_gles2_osmesa_agreement_test REUSE_FROM facet_test_pch)
  facet_agreement_definitions(facet_gles2_osmesa_agreement_test)
  # Not the DRI driver preloaded for EGL's sake: OSMesa carries its own gallium,
  # and the two in one process break each other.
  set(osmesa_env ${gles2_env})
  list(FILTER osmesa_env EXCLUDE REGEX "^LD_PRELOAD=")
  facet_gles2_register(facet_gles2_osmesa_agreement_test "osmesa." ${osmesa_env})
  facet_gles2_register(facet_gles2_osmesa_agreement_test "osmesa.strict." ${osmesa_env} FACET_GLES2_STRICT=1)
endif()

# Deformation's agreement with the software backend on OSMesa too: the same
# shaders and buffers through desktop GL.
if(TARGET facet_gles2_osmesa AND TARGET facet::png)
  add_executable(facet_gles2_osmesa_deformation_test deformation_agreement_test.cpp tube_model.cpp tube_scene.cpp
    ${image_diff})
  facet_target_options(facet_gles2_osmesa_deformation_test)
  target_link_libraries(facet_gles2_osmesa_deformation_test PRIVATE facet::gles2_osmesa facet::soft facet::png
    facet_test_paths GTest::gtest GTest::gtest_main)
  target_precompile_headers(facet_gles2_osmesa_deformation_test REUSE_FROM facet_test_pch)
  set(osmesa_env ${gles2_env})
  list(FILTER osmesa_env EXCLUDE REGEX "^LD_PRELOAD=")
  facet_gles2_register(facet_gles2_osmesa_deformation_test "osmesa." ${osmesa_env})
  facet_gles2_register(facet_gles2_osmesa_deformation_test "osmesa.strict." ${osmesa_env} FACET_GLES2_STRICT=1)
endif()
