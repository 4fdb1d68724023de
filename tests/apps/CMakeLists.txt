# Tests of the procedural meshes, the demo scenes and the facet-* tools.
facet_add_test(facet_primitives_test SOURCES primitives_test.cpp LIBS facet::runtime LABELS apps)

if(NOT TARGET facet_demo)
  return()
endif()
facet_add_test(facet_demo_scenes_test SOURCES demo_scenes_test.cpp LIBS facet_demo facet::null LABELS apps)
facet_add_test(facet_tool_options_test SOURCES tool_options_test.cpp LIBS facet_demo LABELS apps)

# facet_tool_test(<name> TOOL <target> STATUS <exit status> [ARGS <args...>]
#                 [STDOUT <regex>] [STDERR <regex>] [FILE <png it must write>])
# Runs the tool through run_tool.cmake, which checks its exit status and output.
function(facet_tool_test name)
  cmake_parse_arguments(ARG "" "TOOL;STATUS;STDOUT;STDERR;FILE" "ARGS" ${ARGN})
  list(JOIN ARG_ARGS "|" joined_args)
  set(checks -DEXPECT_STATUS=${ARG_STATUS})
  foreach(check STDOUT STDERR FILE)
    if(DEFINED ARG_${check})
      list(APPEND checks "-DEXPECT_${check}=${ARG_${check}}")
    endif()
  endforeach()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:${ARG_TOOL}> "-DARGS=${joined_args}"
      "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}" ${checks} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake)
  set_tests_properties(${name} PROPERTIES LABELS apps)
endfunction()

set(out ${CMAKE_CURRENT_BINARY_DIR})
if(TARGET facet-render)
  facet_tool_test(facet_render.help TOOL facet-render STATUS 0 ARGS --help
    STDOUT "--scene.*sphere10k.*fixture_f.*XRGB8888.*RGB565_BE")
  facet_tool_test(facet_render.writes_png TOOL facet-render STATUS 0
    ARGS --scene fixture_f --size 37x23 --out ${out}/fixture_f.png FILE ${out}/fixture_f.png)
  facet_tool_test(facet_render.writes_dithered_rgb565 TOOL facet-render STATUS 0
    ARGS --scene cube --format rgb565 --dither --frame 7 --out ${out}/cube565.png FILE ${out}/cube565.png)
  facet_tool_test(facet_render.unknown_option TOOL facet-render STATUS 2
    ARGS --scene cube --out ${out}/x.png --bogus STDERR "bogus")
  facet_tool_test(facet_render.missing_scene TOOL facet-render STATUS 2 ARGS --out ${out}/x.png STDERR "--scene")
  facet_tool_test(facet_render.unknown_scene TOOL facet-render STATUS 2
    ARGS --scene teapot --out ${out}/x.png STDERR "unknown scene 'teapot'")
  facet_tool_test(facet_render.bad_size TOOL facet-render STATUS 2
    ARGS --scene cube --size 0x240 --out ${out}/x.png STDERR "--size '0x240'")
  facet_tool_test(facet_render.unknown_format TOOL facet-render STATUS 2
    ARGS --scene cube --format RGB888 --out ${out}/x.png STDERR "RGB888")
  facet_tool_test(facet_render.bad_frame TOOL facet-render STATUS 2
    ARGS --scene cube --frame -1 --out ${out}/x.png)
  facet_tool_test(facet_render.unknown_backend TOOL facet-render STATUS 2
    ARGS --scene cube --backend vulkan --out ${out}/x.png STDERR "vulkan")
  facet_tool_test(facet_render.gltf_not_supported TOOL facet-render STATUS 3
    ARGS model.gltf --out ${out}/x.png STDERR "glTF input is not supported yet")
  facet_tool_test(facet_render.unwritable_output TOOL facet-render STATUS 4
    ARGS --scene cube --out ${out}/no-such-directory/x.png STDERR "no-such-directory")
  facet_tool_test(facet_render.gles2_unavailable TOOL facet-render STATUS 5
    ARGS --scene cube --backend gles2 --out ${out}/x.png STDERR "gles2")
endif()

facet_tool_test(facet_bench.one_line TOOL facet-bench STATUS 0 ARGS cube --size 64x48 --frames 3 --warmup 1
  STDOUT "^facet-bench scene=cube backend=soft size=64x48 format=XRGB8888 frames=3 warmup=1 load_ms=[0-9.]+ first_frame_ms=[0-9.]+ median_ms=[0-9.]+ min_ms=[0-9.]+ fps=[0-9.]+ triangles=[0-9]+ pixels=[1-9][0-9]*\n$")
facet_tool_test(facet_bench.unknown_scene TOOL facet-bench STATUS 2 ARGS teapot STDERR "unknown scene 'teapot'")
facet_tool_test(facet_bench.zero_frames TOOL facet-bench STATUS 2 ARGS --frames 0 STDERR "--frames")
facet_tool_test(facet_bench.gles2_unavailable TOOL facet-bench STATUS 5 ARGS --backend gles2 STDERR "gles2")

if(TARGET embed-rgb565)
  facet_tool_test(embed_rgb565.writes_png TOOL embed-rgb565 STATUS 0 ARGS ${out}/embed-rgb565.png
    FILE ${out}/embed-rgb565.png)
endif()

if(TARGET facet_golden_harness)
  facet_add_test(facet_golden_scenes_test SOURCES golden_scenes_test.cpp LIBS facet_demo facet_golden_harness
    LABELS apps golden bitexact)
endif()
