# Tests of the procedural meshes, the demo scenes, the glTF view rules and the
# facet-* tools.
facet_add_test(facet_primitives_test SOURCES primitives_test.cpp LIBS facet::runtime LABELS apps)

if(NOT TARGET facet_demo)
  return()
endif()
facet_add_test(facet_demo_scenes_test SOURCES demo_scenes_test.cpp LIBS facet_demo facet::null LABELS apps)
facet_add_test(facet_tool_options_test SOURCES tool_options_test.cpp tool_main_test.cpp render_options_test.cpp
  render_request_test.cpp LIBS facet_demo facet_tool_backend facet_tool_main LABELS apps)
facet_add_test(facet_tool_config_test SOURCES tool_config_test.cpp LIBS facet_tool_cli LABELS apps)
facet_add_test(facet_tool_display_test SOURCES tool_display_test.cpp LIBS facet_tool_display LABELS apps display)
if(TARGET facet_render_run)
  # The touch scene through the frame loop: replays draw the same bytes (apps/common/touch_run.h).
  facet_add_test(facet_touch_replay_test SOURCES touch_replay_test.cpp LIBS facet_render_run LABELS apps input)
endif()
facet_add_test(facet_gltf_view_test SOURCES gltf_view_test.cpp color_option_test.cpp particle_view_test.cpp
  LIBS facet_demo facet::null LABELS apps)

# The glTF corpus (tests/CMakeLists.txt): the tests that draw its files are
# left out where it is not there.
set(corpus_found ${FACET_HAVE_GLTF_CORPUS})
if(corpus_found)
  facet_add_test(facet_gltf_render_test SOURCES gltf_render_test.cpp LIBS facet_demo facet::gltf facet::png
    LABELS apps gltf)
  if(TARGET facet_golden_harness)
    facet_add_test(facet_gltf_golden_test SOURCES gltf_golden_test.cpp output_modes.cpp
      LIBS facet_demo facet::gltf facet_golden_harness
      LABELS apps gltf golden bitexact)
  endif()
endif()

# facet_tool_test(<name> TOOL <target> STATUS <exit status> [ARGS <args...>]
#                 [STDOUT <regex>] [STDERR <regex>] [JSON]
#                 [FILE <png it must write> [SIZE <its WxH>] [SAME_AS <file it must equal>]]
#                 [MESA [SKIP_STATUS <status>]] [ENV <NAME=VALUE...>] [MKFIFO <path>])
# Runs the tool through run_tool.cmake, which checks its exit status and output.
# MESA: the tool runs the GLES2 backend: Mesa's environment
# (../mesa_test_environment.cmake), label gles2 too, and SKIP_STATUS (an exit
# status that skips the test: the machine has no EGL). ENV: more variables.
# MKFIFO: a FIFO made at that path before the run. JSON: stdout is one JSON object.
function(facet_tool_test name)
  cmake_parse_arguments(ARG "MESA;JSON" "TOOL;STATUS;STDOUT;STDERR;FILE;SIZE;SAME_AS;SKIP_STATUS;MKFIFO" "ARGS;ENV"
    ${ARGN})
  list(JOIN ARG_ARGS "|" joined_args)
  set(checks -DEXPECT_STATUS=${ARG_STATUS})
  foreach(check STDOUT STDERR FILE SIZE SAME_AS)
    if(DEFINED ARG_${check})
      list(APPEND checks "-DEXPECT_${check}=${ARG_${check}}")
    endif()
  endforeach()
  if(DEFINED ARG_MKFIFO)
    list(APPEND checks "-DMKFIFO=${ARG_MKFIFO}")
  endif()
  if(DEFINED ARG_SKIP_STATUS)
    list(APPEND checks -DSKIP_STATUS=${ARG_SKIP_STATUS})
  endif()
  if(ARG_JSON)
    list(APPEND checks -DEXPECT_JSON=ON)
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:${ARG_TOOL}> "-DARGS=${joined_args}"
      "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}" ${checks} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake)
  set_tests_properties(${name} PROPERTIES LABELS apps)
  if(ARG_MESA)
    set_tests_properties(${name} PROPERTIES LABELS "apps;gles2" SKIP_REGULAR_EXPRESSION "run_tool: skipped")
    facet_mesa_test_properties(${name})
  endif()
  if(ARG_ENV)
    set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT ${ARG_ENV})
  endif()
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
  # A valid triangle translated by 1e8 once tripped look_at's check while the
  # framing camera was built (an abort); it is input that cannot be framed.
  facet_tool_test(facet_render.far_from_the_origin TOOL facet-render STATUS 3
    ARGS ${CMAKE_CURRENT_SOURCE_DIR}/data/far_triangle.gltf --out ${out}/far.png
    STDERR "far_triangle.gltf: framing camera: the scene is too small for its distance from the origin")
  facet_tool_test(facet_render.bad_size TOOL facet-render STATUS 2
    ARGS --scene cube --size 0x240 --out ${out}/x.png STDERR "--size '0x240'")
  facet_tool_test(facet_render.unknown_format TOOL facet-render STATUS 2
    ARGS --scene cube --format RGB888 --out ${out}/x.png STDERR "RGB888")
  facet_tool_test(facet_render.bad_frame TOOL facet-render STATUS 2
    ARGS --scene cube --frame -1 --out ${out}/x.png)
  facet_tool_test(facet_render.unknown_backend TOOL facet-render STATUS 2
    ARGS --scene cube --backend vulkan --out ${out}/x.png STDERR "vulkan")
  facet_tool_test(facet_render.unwritable_output TOOL facet-render STATUS 4
    ARGS --scene cube --out ${out}/no-such-directory/x.png STDERR "no-such-directory")
  facet_tool_test(facet_render.help_gltf TOOL facet-render STATUS 0 ARGS --help
    STDOUT "gltf TEXT.*--camera UINT.*--background TEXT.*--scene N picks scene N.*headlight")
  facet_tool_test(facet_render.camera_without_file TOOL facet-render STATUS 2
    ARGS --scene cube --camera 0 --out ${out}/x.png STDERR "--camera and --background need a glTF file")
  facet_tool_test(facet_render.bad_shading TOOL facet-render STATUS 2
    ARGS ${out}/no-such-model.gltf --shading wobbly --out ${out}/x.png STDERR "--shading 'wobbly'")
  facet_tool_test(facet_render.shading_without_file TOOL facet-render STATUS 2
    ARGS --scene cube --shading phong --out ${out}/x.png STDERR "--shading needs a glTF file")
  facet_tool_test(facet_render.missing_file TOOL facet-render STATUS 3
    ARGS ${out}/no-such-model.gltf --out ${out}/x.png STDERR "no-such-model.gltf")
  # The output options: band mode on threads, with its stats line; each bad value
  # refused with a reason; a turned PNG is the image's size turned.
  facet_tool_test(facet_render.band_threads_stats TOOL facet-render STATUS 0
    ARGS --scene cube --size 64x48 --visibility band:16 --threads 2 --stats --out ${out}/cube_band.png
    STDOUT "facet-render stats visibility=band:16 threads=2 .*memory_bytes=[0-9]+" FILE ${out}/cube_band.png)
  facet_tool_test(facet_render.zero_band_lines TOOL facet-render STATUS 2
    ARGS --scene cube --visibility band:0 --out ${out}/x.png STDERR "--visibility 'band:0' is not full")
  facet_tool_test(facet_render.unknown_visibility TOOL facet-render STATUS 2
    ARGS --scene cube --visibility scan --out ${out}/x.png
    STDERR "--visibility 'scan' is not full, band:N or scanline[[]:N[]] [(]N in 1[.][.]8192[)]")
  facet_tool_test(facet_render.zero_threads TOOL facet-render STATUS 2
    ARGS --scene cube --visibility band:16 --threads 0 --out ${out}/x.png STDERR "--threads must be 1[.][.]16")
  facet_tool_test(facet_render.too_many_threads TOOL facet-render STATUS 2
    ARGS --scene cube --visibility band:16 --threads 17 --out ${out}/x.png STDERR "--threads must be 1[.][.]16")
  facet_tool_test(facet_render.threads_without_bands TOOL facet-render STATUS 2
    ARGS --scene cube --threads 2 --out ${out}/x.png STDERR "--threads .*needs --visibility band:N")
  facet_tool_test(facet_render.band_d16_stats TOOL facet-render STATUS 0
    ARGS --scene cube --size 320x240 --format RGB565 --visibility band:8 --depth d16 --stats --out ${out}/cube_d16.png
    STDOUT "visibility=band:8 threads=1 aa=none .* color=5120 depth=5120 " FILE ${out}/cube_d16.png)
  facet_tool_test(facet_render.scanline_aa_stats TOOL facet-render STATUS 0
    ARGS --scene cube --size 64x48 --visibility scanline --aa 2x2 --stats --out ${out}/cube_scanline_aa.png
    STDOUT "visibility=scanline threads=1 aa=2x2 .* samples=1024 ids=1024 " FILE ${out}/cube_scanline_aa.png)
  facet_tool_test(facet_render.bad_depth TOOL facet-render STATUS 2
    ARGS --scene cube --depth d24 --out ${out}/x.png STDERR "--depth 'd24' is not d32 or d16")
  facet_tool_test(facet_render.bad_anti_aliasing TOOL facet-render STATUS 2
    ARGS --scene cube --aa 3x3 --out ${out}/x.png STDERR "--aa '3x3' is not none, 2x2 or 4x4")
  facet_tool_test(facet_render.bad_rotation TOOL facet-render STATUS 2
    ARGS --scene cube --rotate 45 --out ${out}/x.png STDERR "--rotate '45' is not 0, 90, 180 or 270")
  facet_tool_test(facet_render.unrotated_size TOOL facet-render STATUS 0
    ARGS --scene fixture_f --size 61x37 --out ${out}/fixture_f_0.png FILE ${out}/fixture_f_0.png SIZE 61x37)
  facet_tool_test(facet_render.rotate_90 TOOL facet-render STATUS 0
    ARGS --scene fixture_f --size 61x37 --rotate 90 --out ${out}/fixture_f_90.png FILE ${out}/fixture_f_90.png
    SIZE 37x61)
  facet_tool_test(facet_render.band_rotate_270 TOOL facet-render STATUS 0
    ARGS --scene fixture_f --size 61x37 --visibility band:8 --threads 2 --rotate 270 --out ${out}/fixture_f_270.png
    FILE ${out}/fixture_f_270.png SIZE 37x61)
  if(corpus_found)
    set(models ${FACET_GLTF_CORPUS}/sample-assets)
    set(box ${models}/Box/glTF/Box.gltf)
    set(cameras ${models}/Cameras/glTF/Cameras.gltf)
    facet_tool_test(facet_render.box_gltf TOOL facet-render STATUS 0
      ARGS ${box} --size 64x48 --out ${out}/box.png FILE ${out}/box.png)
    facet_tool_test(facet_render.box_phong TOOL facet-render STATUS 0
      ARGS ${box} --shading phong --size 64x48 --out ${out}/box_phong.png FILE ${out}/box_phong.png)
    facet_tool_test(facet_render.box_glb TOOL facet-render STATUS 0
      ARGS ${models}/Box/glTF-Binary/Box.glb --out ${out}/box_glb.png FILE ${out}/box_glb.png)
    facet_tool_test(facet_render.camera_perspective TOOL facet-render STATUS 0
      ARGS ${cameras} --camera 0 --size 64x64 --out ${out}/cameras0.png FILE ${out}/cameras0.png)
    facet_tool_test(facet_render.camera_orthographic TOOL facet-render STATUS 0
      ARGS ${cameras} --camera 1 --size 64x64 --out ${out}/cameras1.png FILE ${out}/cameras1.png)
    facet_tool_test(facet_render.camera_not_in_file TOOL facet-render STATUS 3
      ARGS ${cameras} --camera 5 --out ${out}/x.png STDERR "camera 5 is not a camera: the file has 2 cameras")
    facet_tool_test(facet_render.second_scene TOOL facet-render STATUS 0
      ARGS ${models}/MultipleScenes/glTF/MultipleScenes.gltf --scene 1 --size 64x48 --out ${out}/scene1.png
      FILE ${out}/scene1.png)
    facet_tool_test(facet_render.scene_not_in_file TOOL facet-render STATUS 3
      ARGS ${models}/MultipleScenes/glTF/MultipleScenes.gltf --scene 2 --out ${out}/x.png
      STDERR "scene 2 is not a scene: the file has 2 scenes")
    facet_tool_test(facet_render.scene_name_with_file TOOL facet-render STATUS 2
      ARGS ${box} --scene cube --out ${out}/x.png STDERR "--scene 'cube'")
    facet_tool_test(facet_render.background TOOL facet-render STATUS 0
      ARGS ${box} --background ff000080 --format ARGB8888 --out ${out}/box_bg.png FILE ${out}/box_bg.png)
    facet_tool_test(facet_render.bad_background TOOL facet-render STATUS 2
      ARGS ${box} --background ff00008 --out ${out}/x.png STDERR "--background 'ff00008'")
    facet_tool_test(facet_render.malformed_file TOOL facet-render STATUS 3
      ARGS ${FACET_GLTF_CORPUS}/validator/base/data/buffer_view/invalid_length.gltf --out ${out}/x.png
      STDERR "invalid_length.gltf: /bufferViews/0/byteLength")
  endif()
  # The touch scene through the frame loop, driven by a hand-made input record
  # (docs/INPUT.md): a replay writes its frames, a second replay writes the same
  # bytes; a bad record is refused naming its line.
  set(touch_script ${CMAKE_CURRENT_SOURCE_DIR}/data/touch_script.rec)
  facet_tool_test(facet_render.touch_replay TOOL facet-render STATUS 0
    ARGS --scene touch --size 96x64 --frames 40 --replay ${touch_script} --record ${out}/touch_a.rec
      --out ${out}/touch_a_%04d.png
    FILE ${out}/touch_a_0039.png SIZE 96x64)
  facet_tool_test(facet_render.touch_replay_again TOOL facet-render STATUS 0
    ARGS --scene touch --size 96x64 --frames 40 --replay ${out}/touch_a.rec --out ${out}/touch_b_%04d.png
    FILE ${out}/touch_b_0039.png SAME_AS ${out}/touch_a_0039.png)
  set_tests_properties(facet_render.touch_replay PROPERTIES FIXTURES_SETUP touch_replay)
  set_tests_properties(facet_render.touch_replay_again PROPERTIES FIXTURES_REQUIRED touch_replay)
  facet_tool_test(facet_render.touch_replay_bad_record TOOL facet-render STATUS 3
    ARGS --scene touch --replay ${CMAKE_CURRENT_SOURCE_DIR}/data/far_triangle.gltf --out ${out}/x.png
    STDERR "far_triangle.gltf:1: not an input record")
  facet_tool_test(facet_render.record_needs_the_touch_scene TOOL facet-render STATUS 2
    ARGS --scene cube --record ${out}/x.rec --out ${out}/x.png STDERR "give --scene touch")
endif()

if(corpus_found)
  facet_tool_test(facet_info.duck TOOL facet-info STATUS 0 ARGS ${FACET_GLTF_CORPUS}/sample-assets/Duck/glTF-Binary/Duck.glb
    STDOUT "\nnodes: 3\nmeshes: 1\nprimitives: 1 triangles=1 lines=0 points=0\n.*\ntextures: 1\ntexture 0: size=512x512 source=512x512 storage=rgba8 .*\ncameras: 1\ncamera 0: type=perspective .*\nwarnings: 0\n$")
  facet_tool_test(facet_info.small_rgb565_textures TOOL facet-info STATUS 0
    ARGS ${FACET_GLTF_CORPUS}/sample-assets/Duck/glTF-Binary/Duck.glb --max-texture 100 --texture-storage rgb565
    STDOUT "\ntexture 0: size=64x64 source=512x512 storage=rgb565 .*\nmemory: vertex=[0-9]+ index=[0-9]+ texture=8192 ")
  facet_tool_test(facet_info.over_budget TOOL facet-info STATUS 3
    ARGS ${FACET_GLTF_CORPUS}/sample-assets/Duck/glTF-Binary/Duck.glb --budget-mb 1 STDERR "Duck.glb")
  facet_tool_test(facet_bench.gltf_one_line TOOL facet-bench STATUS 0
    ARGS ${FACET_GLTF_CORPUS}/sample-assets/Box/glTF/Box.gltf --size 64x48 --frames 3 --warmup 1
    STDOUT "^facet-bench scene=[^ ]*/Box.gltf backend=soft size=64x48 format=XRGB8888 frames=3 warmup=1 visibility=full threads=1 aa=none load_ms=[0-9.]+ first_frame_ms=[0-9.]+ median_ms=[0-9.]+ min_ms=[0-9.]+ fps=[0-9.]+ triangles=[1-9][0-9]* pixels=[1-9][0-9]* memory_bytes=[0-9]+ max_texture=1024 texture_storage=rgba8888 budget_bytes=[0-9]+\n$")
endif()
# The footprint of a large model with the tools' defaults. Native
# builds only: it spawns the tools and reads their peak RSS.
if(TARGET facet-render AND TARGET facet-info AND NOT CMAKE_CROSSCOMPILING)
  facet_add_test(facet_memory_bound_test SOURCES memory_bound_test.cpp LABELS apps gltf)
  add_dependencies(facet_memory_bound_test facet-render facet-info)
endif()
if(corpus_found AND TARGET facet-render)
  set(helmet ${FACET_GLTF_CORPUS}/sample-assets/DamagedHelmet/glTF-Binary/DamagedHelmet.glb)
  # Four of its five maps are not sampled: one 1024^2 image decoded, and freed
  # once the backend holds its copy.
  facet_tool_test(facet_render.helmet_texture_budget TOOL facet-render STATUS 0
    ARGS ${helmet} --size 64x48 --stats --out ${out}/helmet.png
    STDOUT " max_texture=1024 texture_storage=rgba8888 budget_bytes=268435456 image_bytes=0 released_image_bytes=4194304 particle_bytes=0 ")
  facet_tool_test(facet_info.helmet_unsampled_maps TOOL facet-info STATUS 0 ARGS ${helmet}
    STDOUT "\ntexture budget: max_texture=1024 texture_storage=rgba8888 budget_bytes=268435456\n.*\ntexture 0: size=1024x1024 source=2048x2048 storage=rgba8 image=0 sampler=0\ntexture 1: size=0x0 source=2048x2048 storage=rgba8 image=1 sampler=0 unsampled\n.*\nmemory: vertex=[0-9]+ index=[0-9]+ texture=4194304 ")
  facet_tool_test(facet_render.max_texture_option TOOL facet-render STATUS 0
    ARGS ${helmet} --size 64x48 --max-texture 256 --texture-storage rgb565 --stats --out ${out}/helmet565.png
    STDOUT " max_texture=256 texture_storage=rgb565 budget_bytes=268435456 image_bytes=0 released_image_bytes=131072 ")
endif()
facet_tool_test(facet_info.missing_file TOOL facet-info STATUS 3 ARGS ${out}/no-such-model.glb STDERR "no-such-model.glb")
facet_tool_test(facet_info.bad_storage TOOL facet-info STATUS 2 ARGS x.glb --texture-storage rgb888 STDERR "rgb888")
# --pick on a square of two triangles at z = 0 (tests/apps/data/pick_square.gltf):
# camera 0 at z = 2 looks at its middle, on the shared diagonal, which the
# top-left rule gives to triangle 1 (the diagonal is its left edge, as the
# rasterizer decides); pixel (0, 0) is the top left, so the hit has y > 0;
# the orthographic camera 1 at z = 5 sees straight down.
set(square ${CMAKE_CURRENT_SOURCE_DIR}/data/pick_square.gltf)
facet_tool_test(facet_info.pick_centre TOOL facet-info STATUS 0 ARGS ${square} --pick 1,1 --size 3x3
  STDOUT "^{\"hit\": true, \"node\": 0, \"name\": \"square\", \"mesh\": 0, \"primitive\": 0, \"triangle\": 1, .*\"world_point\": .0, 0, 0., \"distance\": 2}\n$")
facet_tool_test(facet_info.pick_row_zero_is_the_top TOOL facet-info STATUS 0 ARGS ${square} --pick 0,0 --size 3x3
  STDOUT "\"world_point\": .-0[.]56372[0-9]*, 0[.]56372[0-9]*, 0.")
facet_tool_test(facet_info.pick_orthographic TOOL facet-info STATUS 0 ARGS ${square} --pick 2,1 --size 4x4 --camera 1
  STDOUT "\"triangle\": 1, .*\"world_point\": .0[.]5, 0[.]5, 0., \"distance\": 5}")
facet_tool_test(facet_info.pick_miss TOOL facet-info STATUS 0 ARGS ${square} --pick 3,0 --size 4x4 --camera 1
  STDOUT "^{\"hit\": false}\n$")
facet_tool_test(facet_info.pick_outside TOOL facet-info STATUS 2 ARGS ${square} --pick 3,0 --size 3x3
  STDERR "--pick 3,0 is outside the 3x3 image")
facet_tool_test(facet_info.pick_needs_size TOOL facet-info STATUS 2 ARGS ${square} --pick 1,1 STDERR "--pick needs --size")
facet_tool_test(facet_info.pick_bad_pixel TOOL facet-info STATUS 2 ARGS ${square} --pick 1x1 --size 3x3
  STDERR "--pick '1x1' is not X,Y")
facet_tool_test(facet_info.size_without_pick TOOL facet-info STATUS 2 ARGS ${square} --size 3x3
  STDERR "--size is only for --pick")
facet_tool_test(facet_info.pick_time_out_of_range TOOL facet-info STATUS 2
  ARGS ${square} --pick 1,1 --size 3x3 --time 4000 STDERR "--time must be a number of seconds within")
# At a time, on a scene with particles (framed as facet-render frames it, particles not picked).
facet_tool_test(facet_info.pick_at_a_time TOOL facet-info STATUS 0
  ARGS ${PROJECT_SOURCE_DIR}/apps/samples/particles/fountain.gltf --pick 160,200 --size 320x240 --time 2
  STDOUT "^{\"hit\": true, \"node\": 0, \"name\": \"ground\", ")
facet_tool_test(facet_info.pick_unknown_camera TOOL facet-info STATUS 2 ARGS ${square} --pick 1,1 --size 3x3 --camera 7
  STDERR "camera 7")
facet_tool_test(facet_bench.missing_gltf TOOL facet-bench STATUS 3 ARGS ${out}/no-such-model.glb
  STDERR "no-such-model.glb")

facet_tool_test(facet_bench.one_line TOOL facet-bench STATUS 0 ARGS cube --size 64x48 --frames 3 --warmup 1
  STDOUT "^facet-bench scene=cube backend=soft size=64x48 format=XRGB8888 frames=3 warmup=1 visibility=full threads=1 aa=none load_ms=[0-9.]+ first_frame_ms=[0-9.]+ median_ms=[0-9.]+ min_ms=[0-9.]+ fps=[0-9.]+ triangles=[0-9]+ pixels=[1-9][0-9]* memory_bytes=[0-9]+\n$")
facet_tool_test(facet_bench.unknown_scene TOOL facet-bench STATUS 2 ARGS teapot STDERR "unknown scene 'teapot'")
facet_tool_test(facet_bench.zero_frames TOOL facet-bench STATUS 2 ARGS --frames 0 STDERR "--frames")
# The same message as facet-render's: one check serves both (render_options.h).
facet_tool_test(facet_bench.unknown_visibility TOOL facet-bench STATUS 2 ARGS cube --visibility scan
  STDERR "--visibility 'scan' is not full, band:N or scanline[[]:N[]] [(]N in 1[.][.]8192[)]")

# --backend gles2. Where the build has it: no EGL vendor for glvnd to load is
# exit 5 naming the EGL call; where EGL starts, the tools render, turn, print
# their lines (skipped, exit 5, where it does not start); the software backend's
# options are refused before any EGL call. Without it in the build: exit 5
# saying so.
set(no_egl_vendor "__EGL_VENDOR_LIBRARY_FILENAMES=${out}/no-such-vendor.json")
set(names_egl_call "backend 'gles2': EGL: egl[A-Za-z/]+ failed")
if(TARGET facet_gles2 AND TARGET facet-render)
  facet_tool_test(facet_render.gles2_no_egl TOOL facet-render STATUS 5 MESA ENV ${no_egl_vendor}
    ARGS --scene cube --backend gles2 --out ${out}/x.png STDERR "${names_egl_call}")
  facet_tool_test(facet_render.gles2_handheld TOOL facet-render STATUS 0 MESA SKIP_STATUS 5
    ARGS --scene handheld --backend gles2 --size 320x240 --format RGB565 --dither --frame 30
      --out ${out}/handheld_gles2.png
    FILE ${out}/handheld_gles2.png SIZE 320x240)
  facet_tool_test(facet_render.gles2_stats TOOL facet-render STATUS 0 MESA SKIP_STATUS 5
    ARGS --scene procedural --backend gles2 --size 64x48 --aa 2x2 --stats --out ${out}/procedural_gles2.png
    STDOUT "^facet-render stats backend=gles2 aa=2x2 first_frame_ms=[0-9.]+ median_ms=[0-9.]+ memory_bytes=[1-9][0-9]* draws=1 triangles_submitted=12 context=\"EGL [a-z]+\" renderer=\"[^\"]+\" version=\"OpenGL ES [^\"]+\" extensions=\"[^\"]*\" strict=0 max_vertex_attributes=[0-9]+ .* programs_built=[1-9][0-9]* .* gpu_bytes=[1-9][0-9]* resource_copy_bytes=[1-9][0-9]* palette_joints=[1-9][0-9]* .* deformation_scratch_bytes=[0-9]+ particle_bytes=0 peak_rss_kb=[0-9]+\n$"
    FILE ${out}/procedural_gles2.png)
  facet_tool_test(facet_render.gles2_rotate_270 TOOL facet-render STATUS 0 MESA SKIP_STATUS 5
    ARGS --scene fixture_f --backend gles2 --size 61x37 --depth d16 --rotate 270 --out ${out}/fixture_f_gles2_270.png
    FILE ${out}/fixture_f_gles2_270.png SIZE 37x61)
  facet_tool_test(facet_render.gles2_refuses_visibility TOOL facet-render STATUS 2 ENV ${no_egl_vendor}
    ARGS --scene cube --backend gles2 --visibility band:16 --out ${out}/x.png
    STDERR "--visibility and --threads are options of the soft backend, not of --backend gles2")
  facet_tool_test(facet_render.gles2_refuses_threads TOOL facet-render STATUS 2 ENV ${no_egl_vendor}
    ARGS --scene cube --backend gles2 --threads 2 --out ${out}/x.png
    STDERR "--visibility and --threads are options of the soft backend")
elseif(TARGET facet-render)
  facet_tool_test(facet_render.gles2_not_built TOOL facet-render STATUS 5
    ARGS --scene cube --backend gles2 --out ${out}/x.png STDERR "backend 'gles2' is not in this build")
endif()
if(TARGET facet_gles2)
  facet_tool_test(facet_bench.gles2_no_egl TOOL facet-bench STATUS 5 MESA ENV ${no_egl_vendor}
    ARGS --backend gles2 --frames 1 STDERR "${names_egl_call}")
  facet_tool_test(facet_bench.gles2_one_line TOOL facet-bench STATUS 0 MESA SKIP_STATUS 5
    ARGS handheld --backend gles2 --size 320x240 --frames 3 --warmup 1
    STDOUT "^facet-bench scene=handheld backend=gles2 size=320x240 format=XRGB8888 frames=3 warmup=1 visibility=full threads=1 aa=none load_ms=[0-9.]+ first_frame_ms=[0-9.]+ median_ms=[0-9.]+ min_ms=[0-9.]+ fps=[0-9.]+ triangles=0 pixels=0 memory_bytes=[1-9][0-9]*\n$")
  facet_tool_test(facet_bench.gles2_refuses_visibility TOOL facet-bench STATUS 2 ENV ${no_egl_vendor}
    ARGS --backend gles2 --visibility scanline
    STDERR "--visibility and --threads are options of the soft backend, not of --backend gles2")
else()
  facet_tool_test(facet_bench.gles2_not_built TOOL facet-bench STATUS 5 ARGS --backend gles2
    STDERR "backend 'gles2' is not in this build")
endif()
# Cross builds: the tools' GLES2 renders take 8 to 32 s each under qemu-user
# (aarch64, llvmpipe), past the CI budget's gles2-cross line, so there they are
# registered disabled; the refusals and the missing EGL vendor still run, and
# tests/gles2's gles2_smoke set renders on the target.
if(CMAKE_CROSSCOMPILING AND TARGET facet_gles2)
  foreach(render facet_render.gles2_handheld facet_render.gles2_stats facet_render.gles2_rotate_270
                 facet_bench.gles2_one_line)
    if(TEST ${render})
      set_tests_properties(${render} PROPERTIES DISABLED TRUE)
    endif()
  endforeach()
endif()

if(TARGET embed-rgb565)
  facet_tool_test(embed_rgb565.writes_png TOOL embed-rgb565 STATUS 0 ARGS ${out}/embed-rgb565.png
    FILE ${out}/embed-rgb565.png)
endif()

if(TARGET facet_golden_harness)
  facet_add_test(facet_golden_scenes_test SOURCES golden_scenes_test.cpp output_modes.cpp
    LIBS facet_demo facet_golden_harness
    LABELS apps golden bitexact)
endif()

# Animated models copied into tests/data/animation: run everywhere, corpus or not.
if(TARGET facet_golden_harness AND TARGET facet_gltf)
  facet_add_test(facet_animated_golden_test SOURCES animated_golden_test.cpp output_modes.cpp
    LIBS facet_demo facet::gltf facet_golden_harness
    LABELS apps gltf golden bitexact animation)
endif()

# facet-render's animation and sequence options, on the models of tests/data/animation.
if(TARGET facet-render AND TARGET facet_gltf)
  set(animated ${PROJECT_SOURCE_DIR}/tests/data/animation/sample-assets)
  set(seq ${CMAKE_CURRENT_BINARY_DIR}/sequence)
  facet_tool_test(facet_render.animation_time TOOL facet-render STATUS 0
    ARGS ${animated}/BoxAnimated/BoxAnimated.gltf --time 1.25 --size 64x48 --out ${seq}/box_time.png
    FILE ${seq}/box_time.png SIZE 64x48)
  facet_tool_test(facet_render.animation_frames TOOL facet-render STATUS 0
    ARGS ${animated}/RiggedSimple/RiggedSimple.gltf --frames 3 --fps 10 --size 40x30 --out ${seq}/rigged_%03d.png
    FILE ${seq}/rigged_002.png SIZE 40x30)
  facet_tool_test(facet_render.animation_sheet TOOL facet-render STATUS 0
    ARGS ${animated}/SimpleMorph/SimpleMorph.gltf --sheet 3x2 --fps 2 --size 40x30 --out ${seq}/morph_sheet.png
    FILE ${seq}/morph_sheet.png SIZE 120x60)
  if(TARGET facet_gles2)
    facet_tool_test(facet_render.animation_sheet_gles2 TOOL facet-render STATUS 0 MESA SKIP_STATUS 5
      ARGS ${animated}/SimpleSkin/SimpleSkin.gltf --sheet 2x2 --frames 3 --size 40x30 --backend gles2
        --out ${seq}/skin_sheet_gles2.png
      FILE ${seq}/skin_sheet_gles2.png SIZE 80x60)
    if(CMAKE_CROSSCOMPILING)  # as the tools' other GLES2 renders, above
      set_tests_properties(facet_render.animation_sheet_gles2 PROPERTIES DISABLED TRUE)
    endif()
  endif()
  facet_tool_test(facet_render.sequence_needs_pattern TOOL facet-render STATUS 2
    ARGS ${animated}/BoxAnimated/BoxAnimated.gltf --frames 4 --out ${seq}/plain.png
    STDERR "a sequence needs a file name with one %d")
  facet_tool_test(facet_render.animation_out_of_range TOOL facet-render STATUS 3
    ARGS ${animated}/BoxAnimated/BoxAnimated.gltf --animation 4 --out ${seq}/none.png
    STDERR "--animation 4: the file has 1 animation")
  facet_tool_test(facet_render.time_needs_a_file TOOL facet-render STATUS 2
    ARGS --scene cube --time 1 --out ${seq}/none.png STDERR "--time and --animation are for glTF files")
  facet_tool_test(facet_render.sheet_too_many_frames TOOL facet-render STATUS 2
    ARGS --scene cube --sheet 2x2 --frames 5 --out ${seq}/none.png STDERR "do not fit a 2x2 sheet")
  facet_tool_test(facet_render.sheet_layout TOOL facet-render STATUS 2
    ARGS --scene cube --sheet 65x1 --out ${seq}/none.png STDERR "is not COLSxROWS")
  facet_tool_test(facet_render.stats_one_frame TOOL facet-render STATUS 2
    ARGS --scene cube --frames 2 --stats --out ${seq}/c_%d.png STDERR "--stats times one frame")
  facet_tool_test(facet_render.demo_sequence TOOL facet-render STATUS 0
    ARGS --scene cube --frames 2 --size 32x24 --visibility band:8 --out ${seq}/cube_%d.png
    FILE ${seq}/cube_1.png SIZE 32x24)
  file(MAKE_DIRECTORY ${seq})
endif()

# Particles: the built-in scenes, their memory on the stats line, and the glTF
# samples (apps/samples/particles) at a time, as a sequence and a sheet; a
# file without --time is warned that it shows time 0; bad particle data is
# refused with its JSON pointer.
if(TARGET facet-render)
  set(pout ${CMAKE_CURRENT_BINARY_DIR}/particles)
  file(MAKE_DIRECTORY ${pout})
  facet_tool_test(facet_render.particles_scene TOOL facet-render STATUS 0
    ARGS --scene particles --size 80x60 --out ${pout}/particles.png FILE ${pout}/particles.png SIZE 80x60)
  facet_tool_test(facet_render.particles_stats TOOL facet-render STATUS 0
    ARGS --scene particles_flame --size 64x48 --visibility band:16 --threads 2 --stats --out ${pout}/flame_stats.png
    STDOUT "facet-render stats visibility=band:16 threads=2 .* particle_bytes=[1-9][0-9]* peak_rss_kb=[0-9]+\n$"
    FILE ${pout}/flame_stats.png)
  facet_tool_test(facet_render.no_particles_stats TOOL facet-render STATUS 0
    ARGS --scene cube --size 32x24 --stats --out ${pout}/cube_stats.png STDOUT " particle_bytes=0 peak_rss_kb=")
  facet_tool_test(facet_render.particles_sequence TOOL facet-render STATUS 0
    ARGS --scene particles_sparks --frames 3 --size 40x30 --visibility scanline --out ${pout}/sparks_%d.png
    FILE ${pout}/sparks_2.png SIZE 40x30)
  if(TARGET facet_gltf)
    set(samples ${PROJECT_SOURCE_DIR}/apps/samples/particles)
    facet_tool_test(facet_render.particles_gltf_time TOOL facet-render STATUS 0
      ARGS ${samples}/flame.gltf --time 2 --size 64x48 --stats --out ${pout}/flame_gltf.png
      STDOUT " particle_bytes=[1-9][0-9]* " FILE ${pout}/flame_gltf.png SIZE 64x48)
    facet_tool_test(facet_render.particles_gltf_sheet TOOL facet-render STATUS 0
      ARGS ${samples}/sparks.gltf --time 0.5 --sheet 3x2 --fps 4 --size 40x30 --out ${pout}/sparks_sheet.png
      FILE ${pout}/sparks_sheet.png SIZE 120x60)
    facet_tool_test(facet_render.particles_gltf_frames TOOL facet-render STATUS 0
      ARGS ${samples}/fountain.gltf --time 1 --frames 2 --fps 10 --size 40x30 --out ${pout}/fountain_%d.png
      FILE ${pout}/fountain_1.png SIZE 40x30)
    facet_tool_test(facet_render.particles_gltf_time_zero TOOL facet-render STATUS 0
      ARGS ${samples}/smoke.gltf --size 32x24 --out ${pout}/smoke_zero.png
      STDERR "warning: .*smoke.gltf: 1 particle system[(]s[)] drawn at time 0, before any particle is born"
      FILE ${pout}/smoke_zero.png)
    facet_tool_test(facet_info.particle_emitter TOOL facet-info STATUS 0 ARGS ${samples}/sparks.gltf
      STDOUT "particle emitter 0: node=2 name=sparks shape=cone capacity=512 rate=60 bursts=1 affectors=gravity,plane_collision,drag,color_over_life mode=stretched blend=additive bytes=[1-9][0-9]*")
    # Bounded work (issue 20): times past the hour are a bad command line, a
    # simulation past the budget an input that cannot be rendered, before a step.
    facet_tool_test(facet_render.time_past_the_hour TOOL facet-render STATUS 2
      ARGS ${samples}/fountain.gltf --time 1e30 --out ${pout}/late.png STDERR "--time must be a number of seconds within [+]-3600")
    facet_tool_test(facet_render.sequence_past_the_hour TOOL facet-render STATUS 2
      ARGS ${samples}/fountain.gltf --frames 100 --fps 0.01 --out ${pout}/late_%d.png STDERR "end at 9900.* s, past 3600 s")
    facet_tool_test(facet_render.particle_budget TOOL facet-render STATUS 3
      ARGS ${samples}/snow.gltf --time 3600 --size 32x24 --out ${pout}/snow_hour.png
      STDERR "snow.gltf: simulating the particles to 3600.* s would take .* particle updates, past the budget")
    facet_tool_test(facet_render.fifo_out TOOL facet-render STATUS 4
      ARGS ${samples}/fountain.gltf --time 1 --size 32x24 --out ${pout}/fifo.png MKFIFO ${pout}/fifo.png
      STDERR "--out '.*fifo.png' is a FIFO; the output must be a regular file or a new path")
    facet_tool_test(facet_render.particles_gltf_bad TOOL facet-render STATUS 3
      ARGS ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_particles.gltf --time 1 --out ${pout}/bad.png
      STDERR "bad_particles.gltf: /nodes/0/extensions/FACET_particle_emitter/capacity")
  endif()
endif()

# The device configuration under the tools' flags (apps/common/tool_config.h):
# --print-config needs no scene and prints a JSON object; a file
# (tests/apps/data/config), a FACET_* variable and a flag set renderer.visibility
# in rising precedence, and the file's render is the flag's, byte for byte;
# display.rotation turns facet-render's PNG as --rotate does; a file that cannot
# be read, or a value the tool cannot render with, is a bad command line naming
# the file.
set(config_data ${CMAKE_CURRENT_SOURCE_DIR}/data/config)
set(cout ${CMAKE_CURRENT_BINARY_DIR}/config)
file(MAKE_DIRECTORY ${cout})
if(TARGET facet-render)
  facet_tool_test(facet_render.print_config_without_scene TOOL facet-render STATUS 0 ARGS --print-config JSON
    STDOUT "\"renderer\"")
  facet_tool_test(facet_render.print_config_from_file TOOL facet-render STATUS 0
    ARGS --config ${config_data}/band8.json --print-config JSON STDOUT "\"visibility\": \"band:8\"")
  facet_tool_test(facet_render.print_config_flag_wins TOOL facet-render STATUS 0
    ARGS --config ${config_data}/band8.json --visibility scanline:2 --print-config JSON
    STDOUT "\"visibility\": \"scanline:2\"")
  facet_tool_test(facet_render.print_config_origins TOOL facet-render STATUS 0
    ARGS --config ${config_data}/band8.json --visibility band:8 --threads 2 --print-config-origins
    STDOUT "\nrenderer.visibility = \"band:8\" +# flag --visibility\nrenderer.threads = 2 +# flag --threads\n")
  facet_tool_test(facet_render.print_config_origin_of_a_file TOOL facet-render STATUS 0
    ARGS --config ${config_data}/band8.json --print-config-origins
    STDOUT "\nrenderer.visibility = \"band:8\" +# file [^\n]*band8.json at /renderer/visibility\n")
  facet_tool_test(facet_render.print_config_bad_flag TOOL facet-render STATUS 2
    ARGS --print-config --visibility scan STDERR "--visibility 'scan' is not full")
  facet_tool_test(facet_render.flag_band8 TOOL facet-render STATUS 0
    ARGS --scene cube --size 64x48 --visibility band:8 --out ${cout}/cube_flag_band8.png FILE ${cout}/cube_flag_band8.png)
  facet_tool_test(facet_render.config_file_visibility TOOL facet-render STATUS 0
    ARGS --config ${config_data}/band8.json --scene cube --size 64x48 --stats --out ${cout}/cube_file_band8.png
    STDOUT "^facet-render stats visibility=band:8 threads=1 " FILE ${cout}/cube_file_band8.png
    SAME_AS ${cout}/cube_flag_band8.png)
  set_tests_properties(facet_render.flag_band8 PROPERTIES FIXTURES_SETUP config_flag_render)
  set_tests_properties(facet_render.config_file_visibility PROPERTIES FIXTURES_REQUIRED config_flag_render)
  facet_tool_test(facet_render.config_flag_beats_file TOOL facet-render STATUS 0
    ARGS --config ${config_data}/band8.json --visibility scanline --scene cube --size 64x48 --stats
      --out ${cout}/cube_flag_wins.png
    STDOUT "^facet-render stats visibility=scanline threads=1 ")
  facet_tool_test(facet_render.config_environment_beats_file TOOL facet-render STATUS 0
    ENV FACET_RENDERER_VISIBILITY=band:4
    ARGS --config ${config_data}/band8.json --scene cube --size 64x48 --stats --out ${cout}/cube_env_wins.png
    STDOUT "^facet-render stats visibility=band:4 threads=1 ")
  # The effective configuration is logged at start, once any source sets a key.
  facet_tool_test(facet_render.config_logged_at_start TOOL facet-render STATUS 0
    ENV FACET_RENDERER_VISIBILITY=band:4
    ARGS --scene cube --size 64x48 --out ${cout}/cube_logged.png
    STDERR "^facet-render: configuration: .*renderer.visibility=band:4 .*[(]set by file: 0, environment: 1, flags: 0[)]")
  facet_tool_test(facet_render.config_set_beats_environment TOOL facet-render STATUS 0
    ENV FACET_RENDERER_VISIBILITY=band:4
    ARGS --set renderer.visibility=scanline --scene cube --size 64x48 --stats --out ${cout}/cube_set.png
    STDOUT "^facet-render stats visibility=scanline threads=1 ")
  facet_tool_test(facet_render.config_file_from_environment TOOL facet-render STATUS 0
    ENV FACET_CONFIG=${config_data}/band8.json
    ARGS --scene cube --size 64x48 --stats --out ${cout}/cube_env_file.png
    STDOUT "^facet-render stats visibility=band:8 threads=1 ")
  facet_tool_test(facet_render.config_rotation TOOL facet-render STATUS 0
    ARGS --config ${config_data}/rotate90.json --scene fixture_f --size 61x37 --out ${cout}/fixture_f_config_90.png
    FILE ${cout}/fixture_f_config_90.png SIZE 37x61)
  facet_tool_test(facet_render.bad_config_file TOOL facet-render STATUS 2
    ARGS --config ${config_data}/bad_config.json --scene cube --out ${cout}/x.png STDERR "bad_config.json")
  facet_tool_test(facet_render.missing_config_file TOOL facet-render STATUS 2
    ARGS --config ${cout}/no-such-config.json --scene cube --out ${cout}/x.png STDERR "no-such-config.json")
  facet_tool_test(facet_render.config_threads_past_the_soft_backend TOOL facet-render STATUS 2
    ARGS --config ${config_data}/threads32.json --scene cube --out ${cout}/x.png
    STDERR "facet-render: renderer.threads [(]file [^)]*threads32.json at /renderer/threads[)]: 32 threads; the software backend renders 1[.][.]16 bands at once")
  facet_tool_test(facet_render.config_visibility_with_gles2 TOOL facet-render STATUS 2 ENV ${no_egl_vendor}
    ARGS --config ${config_data}/band8.json --backend gles2 --scene cube --out ${cout}/x.png
    STDERR "renderer.visibility [(]file [^)]*band8.json at /renderer/visibility[)]: band:8 is the soft backend's, not --backend gles2's")
endif()
facet_tool_test(facet_bench.print_config_without_scene TOOL facet-bench STATUS 0 ARGS --print-config JSON
  STDOUT "\"renderer\"")
facet_tool_test(facet_bench.config_file_visibility TOOL facet-bench STATUS 0
  ARGS --config ${config_data}/band8.json cube --size 64x48 --frames 1 --warmup 0
  STDOUT "^facet-bench scene=cube backend=soft size=64x48 format=XRGB8888 frames=1 warmup=0 visibility=band:8 threads=1 ")
facet_tool_test(facet_bench.config_flag_beats_file TOOL facet-bench STATUS 0
  ARGS --config ${config_data}/band8.json cube --visibility full --size 64x48 --frames 1 --warmup 0
  STDOUT " visibility=full threads=1 ")
facet_tool_test(facet_bench.config_section_flag TOOL facet-bench STATUS 0
  ARGS cube --renderer soft:visibility=scanline:threads=2 --size 64x48 --frames 1 --warmup 0
  STDOUT " visibility=scanline threads=2 ")
# A section flag takes one value: the scene after it stays the scene.
facet_tool_test(facet_bench.config_section_flag_before_scene TOOL facet-bench STATUS 0
  ARGS --renderer soft:visibility=scanline:threads=2 cube --size 64x48 --frames 1 --warmup 0
  STDOUT "^facet-bench scene=cube .* threads=2 ")
facet_tool_test(facet_bench.config_set_before_scene TOOL facet-bench STATUS 0
  ARGS --set renderer.visibility=scanline --set renderer.threads=2 cube --size 64x48 --frames 1 --warmup 0
  STDOUT "^facet-bench scene=cube .* threads=2 ")
# A colon inside a value: quoted, or escaped with a backslash (docs/CONFIG.md).
facet_tool_test(facet_bench.config_section_flag_quoted_colon TOOL facet-bench STATUS 0
  ARGS cube --renderer "soft:visibility=\"band:4\"" --size 64x48 --frames 1 --warmup 0
  STDOUT " visibility=band:4 ")
facet_tool_test(facet_bench.bad_config_file TOOL facet-bench STATUS 2
  ARGS --config ${config_data}/bad_config.json cube STDERR "facet-bench: .*bad_config.json")
# --display (apps/common/display_flag.h, tool_display.h): facet-bench draws into
# the display's targets and prints its fields; facet-render's PNG sequence
# through the headless display equals its --out sequence byte for byte (the
# display numbers frames from 1, --out from 0); FACET_DISPLAY when no flag; the
# flag's origin in --print-config-origins; a misspelt key named with the nearest
# one; a DRM card that does not open is exit 5, and auto falls back to headless.
# Labelled display as well.
set(dout ${CMAKE_CURRENT_BINARY_DIR}/display)
file(MAKE_DIRECTORY ${dout})
set(display_tests)
facet_tool_test(facet_bench.display_headless TOOL facet-bench STATUS 0
  ARGS cube --size 64x48 --frames 3 --warmup 1 --display headless
  STDOUT "^facet-bench scene=cube backend=soft size=64x48 format=XRGB8888 frames=3 warmup=1 visibility=full threads=1 aa=none load_ms=[0-9.]+ first_frame_ms=[0-9.]+ median_ms=[0-9.]+ min_ms=[0-9.]+ fps=[0-9.]+ triangles=[0-9]+ pixels=[1-9][0-9]* memory_bytes=[0-9]+ display=headless present=vsync refresh_hz=60.000 presented=4 flips=4 missed=[0-9]+ dropped=0 display_bytes=24576 display_fps=[0-9.]+\n$"
  STDERR "facet-bench: display: headless [(]memory[)]: 64x48 XRGB8888, rotation 0, 60.000 Hz, vsync, 2 buffers x 12288 bytes")
facet_tool_test(facet_bench.display_size_and_bands TOOL facet-bench STATUS 0
  ARGS cube --frames 2 --warmup 0 --visibility band:16 --display headless:size=96x64:refresh=240:buffers=3
  STDOUT "^facet-bench scene=cube backend=soft size=96x64 .* visibility=band:16 .* pixels=[1-9][0-9]* .* display=headless present=vsync refresh_hz=240.000 presented=2 flips=2 missed=[0-9]+ dropped=0 display_bytes=73728 ")
facet_tool_test(facet_bench.display_from_environment TOOL facet-bench STATUS 0 ENV FACET_DISPLAY=headless
  ARGS cube --size 32x24 --frames 2 --warmup 0 STDOUT " flips=2 .*display_bytes=6144 ")
facet_tool_test(facet_bench.display_bad_key TOOL facet-bench STATUS 2 ARGS cube --display headless:pgn=x.png
  STDERR "facet-bench: --display: unknown key \"pgn\" [(]did you mean \"png\"[?][)]")
# A DRM card that is not there names the path; a build without libdrm (armel)
# says it has no DRM display. Missed refreshes above depend on the machine's
# speed (qemu-user misses some at 240 Hz), so only their presence is checked.
if(FACET_HAVE_DRM)
  set(drm_missing_message "--display: .*no-such-card")
  set(drm_fallback_reason "[^\n]*no-such-card[^\n]*")
else()
  set(drm_missing_message "--display drm: this build has no DRM display")
  set(drm_fallback_reason "--display drm: this build has no DRM display [(]libdrm not found[)]")
endif()
facet_tool_test(facet_bench.display_drm_card_missing TOOL facet-bench STATUS 5
  ARGS cube --frames 1 --display drm:device=${dout}/no-such-card STDERR "facet-bench: ${drm_missing_message}")
facet_tool_test(facet_bench.display_auto_falls_back TOOL facet-bench STATUS 0
  ARGS cube --size 32x24 --frames 1 --warmup 0 --display auto:device=${dout}/no-such-card
  STDOUT " display=headless present=vsync " STDERR "facet-bench: display: no DRM display [(]${drm_fallback_reason}[)]; drawing headless")
facet_tool_test(facet_bench.display_print_config_origins TOOL facet-bench STATUS 0
  ARGS --display headless:refresh=50:present=mailbox --print-config-origins
  STDOUT "display.driver = \"headless\"  # flag --display [(]driver[)]\n.*display.present = \"mailbox\"  # flag --display [(]present[)]")
list(APPEND display_tests facet_bench.display_headless facet_bench.display_size_and_bands
  facet_bench.display_from_environment facet_bench.display_bad_key facet_bench.display_drm_card_missing
  facet_bench.display_auto_falls_back facet_bench.display_print_config_origins)
if(TARGET facet-render)
  facet_tool_test(facet_render.display_out_sequence TOOL facet-render STATUS 0
    ARGS --scene cube --frames 3 --size 40x30 --out ${dout}/c_%04d.png
    FILE "${dout}/c_0000.png|${dout}/c_0001.png|${dout}/c_0002.png")
  facet_tool_test(facet_render.display_png_sequence TOOL facet-render STATUS 0
    ARGS --scene cube --frames 3 --size 40x30 --display headless:png=${dout}/f_%04d.png
    FILE "${dout}/f_0001.png|${dout}/f_0002.png|${dout}/f_0003.png"
    SAME_AS "${dout}/c_0000.png|${dout}/c_0001.png|${dout}/c_0002.png")
  set_tests_properties(facet_render.display_out_sequence PROPERTIES FIXTURES_SETUP display_out_sequence)
  set_tests_properties(facet_render.display_png_sequence PROPERTIES FIXTURES_REQUIRED display_out_sequence)
  # Turned: the display shows the PNG's pixels, 30x40, turned by facet-render.
  facet_tool_test(facet_render.display_out_turned TOOL facet-render STATUS 0
    ARGS --scene fixture_f --size 40x30 --rotate 90 --out ${dout}/f90.png FILE ${dout}/f90.png SIZE 30x40)
  facet_tool_test(facet_render.display_png_turned TOOL facet-render STATUS 0
    ARGS --scene fixture_f --size 40x30 --rotate 90 --visibility band:8 --display headless:png=${dout}/d90_%d.png
    FILE ${dout}/d90_1.png SAME_AS ${dout}/f90.png)
  set_tests_properties(facet_render.display_out_turned PROPERTIES FIXTURES_SETUP display_out_turned)
  set_tests_properties(facet_render.display_png_turned PROPERTIES FIXTURES_REQUIRED display_out_turned)
  facet_tool_test(facet_render.display_from_environment TOOL facet-render STATUS 0 ENV FACET_DISPLAY=headless
    ARGS --scene cube --size 32x24 STDERR "facet-render: display: headless [(]memory[)]: 32x24 XRGB8888")
  facet_tool_test(facet_render.display_takes_the_displays_size TOOL facet-render STATUS 0
    ARGS --scene cube --display headless:size=48x32:png=${dout}/s_%d.png FILE ${dout}/s_1.png SIZE 48x32)
  facet_tool_test(facet_render.display_or_out_required TOOL facet-render STATUS 2 ARGS --scene cube
    STDERR "--out or --display is required")
  facet_tool_test(facet_render.display_sheet_needs_out TOOL facet-render STATUS 2
    ARGS --scene cube --sheet 2x1 --display headless STDERR "--sheet is written to --out only")
  facet_tool_test(facet_render.display_bad_key TOOL facet-render STATUS 2 ARGS --scene cube --display headless:pgn=x
    STDERR "facet-render: --display: unknown key \"pgn\" [(]did you mean \"png\"[?][)]")
  facet_tool_test(facet_render.display_size_mismatch TOOL facet-render STATUS 2
    ARGS --scene cube --size 40x30 --display headless:size=64x48
    STDERR "--size 40x30 is not the logical size of the display headless [(]memory[)], 64x48")
  facet_tool_test(facet_render.display_format_mismatch TOOL facet-render STATUS 2
    ARGS --scene cube --format XRGB8888 --display headless:format=RGB565
    STDERR "--format XRGB8888 is not the format of the display headless [(]memory[)], RGB565")
  facet_tool_test(facet_render.display_drm_card_missing TOOL facet-render STATUS 5
    ARGS --scene cube --display drm:device=${dout}/no-such-card STDERR "facet-render: ${drm_missing_message}")
  facet_tool_test(facet_render.display_print_config TOOL facet-render STATUS 0
    ARGS --display headless:png=x_%d.png --print-config JSON STDOUT "\"display\": {\n    \"driver\": \"headless\"")
  facet_tool_test(facet_render.display_print_config_origins TOOL facet-render STATUS 0 ENV FACET_DISPLAY=drm
    ARGS --display headless --print-config-origins STDOUT "display.driver = \"headless\"  # flag --display [(]driver[)]")
  list(APPEND display_tests facet_render.display_out_sequence facet_render.display_png_sequence
    facet_render.display_out_turned facet_render.display_png_turned facet_render.display_from_environment
    facet_render.display_takes_the_displays_size facet_render.display_or_out_required
    facet_render.display_sheet_needs_out facet_render.display_bad_key facet_render.display_size_mismatch
    facet_render.display_format_mismatch facet_render.display_drm_card_missing facet_render.display_print_config
    facet_render.display_print_config_origins)
endif()
set_tests_properties(${display_tests} PROPERTIES LABELS "apps;display")
# facet-probe (docs/PROBE.md): a machine with nothing, the options' checks, and
# this machine's own roots (exit 0 whatever it has). Labelled probe as well.
if(TARGET facet-probe)
  set(probe_empty ${out}/probe-empty)
  file(MAKE_DIRECTORY ${probe_empty})
  facet_tool_test(facet_probe.nothing_found TOOL facet-probe STATUS 0 ARGS --sys ${probe_empty} --dev ${probe_empty}
    STDOUT "^no DRM cards\nno fbdev devices\nno input devices\nno GPIO chips\nno V4L2 devices\n$")
  facet_tool_test(facet_probe.nothing_found_json TOOL facet-probe STATUS 0
    ARGS --json --sys ${probe_empty} --dev ${probe_empty}
    STDOUT "\"drm_cards\": \\[\\],\n  \"fbdev\": \\[\\],\n  \"gpio_chips\": \\[\\],\n  \"input\": \\[\\],\n  \"video\": \\[\\]")
  facet_tool_test(facet_probe.nothing_found_config TOOL facet-probe STATUS 0
    ARGS --emit-config --sys ${probe_empty} --dev ${probe_empty}
    STDOUT "\"display\": {\n    \"driver\": \"auto\"" STDERR "found no display, touch screen, named GPIO line or camera")
  facet_tool_test(facet_probe.config_flags TOOL facet-probe STATUS 0
    ARGS --emit-config --sys ${probe_empty} --dev ${probe_empty} --set renderer.threads=3
    STDOUT "\"threads\": 3")
  facet_tool_test(facet_probe.print_config_origins TOOL facet-probe STATUS 0
    ARGS --print-config-origins --display drm:connector=DSI-1 STDOUT "display.connector = \"DSI-1\"  # flag --display")
  facet_tool_test(facet_probe.bad_config_key TOOL facet-probe STATUS 2 ARGS --set display.rotaton=90
    STDERR "unknown key \"display.rotaton\" .did you mean \"display.rotation\"")
  facet_tool_test(facet_probe.this_machine TOOL facet-probe STATUS 0 ARGS --json STDOUT "\"drm_cards\": \\[")
  facet_tool_test(facet_probe.missing_root TOOL facet-probe STATUS 2 ARGS --dev ${out}/no-such-dev
    STDERR "--dev: Directory does not exist: .*no-such-dev")
  facet_tool_test(facet_probe.json_or_config TOOL facet-probe STATUS 2 ARGS --json --emit-config
    STDERR "--json excludes --emit-config")
  foreach(probe_test nothing_found nothing_found_json nothing_found_config config_flags print_config_origins
          bad_config_key this_machine missing_root json_or_config)
    set_tests_properties(facet_probe.${probe_test} PROPERTIES LABELS "apps;probe")
  endforeach()
endif()
