# facet_demo: the built-in demo scenes and what every facet-* tool shares (exit
# statuses, option parsing, drawing a loaded glTF scene). Used by
# the apps, tests and bench.
add_library(facet_demo STATIC
  color_option.cpp
  demo_registry.cpp
  frame_sequence.cpp
  gltf_view.cpp
  output_path.cpp
  scene_cube.cpp
  scene_fixture_f.cpp
  scene_handheld.cpp
  scene_icosphere.cpp
  scene_overdraw.cpp
  scene_particles.cpp
  scene_procedural.cpp
  scene_resources.cpp
  scene_sphere10k.cpp
  scene_tentacle.cpp
  scene_triangles.cpp
  tool_options.cpp
  touch_scene.cpp
  # After the scenes, so that the unity build's batches of those stay as they are.
  render_options.cpp
  render_request.cpp
  render_stats.cpp)
facet_target_options(facet_demo)
target_link_libraries(facet_demo PUBLIC facet::runtime facet::soft facet::display)
facet_unity_build(facet_demo)

# facet_tool_backend: the backends --backend names (tool_backend.h), for
# facet-render and facet-bench only. GLES2 where the build has it; kept out of
# facet_demo, which tests link with facet::gles2_osmesa (desktop GL must never
# meet libGLESv2 in one binary).
add_library(facet_tool_backend STATIC tool_backend.cpp)
facet_target_options(facet_tool_backend)
target_link_libraries(facet_tool_backend PUBLIC facet::runtime facet::soft)
if(TARGET facet_gles2)
  target_link_libraries(facet_tool_backend PRIVATE facet::gles2)
  target_compile_definitions(facet_tool_backend PRIVATE FACET_HAVE_GLES2=1)
else()
  target_compile_definitions(facet_tool_backend PRIVATE FACET_HAVE_GLES2=0)
endif()

# facet_bench_run: facet-bench's timing (bench_run.h), on the backend --backend names.
add_library(facet_bench_run STATIC bench_run.cpp)
facet_target_options(facet_bench_run)
target_link_libraries(facet_bench_run PUBLIC facet_demo facet_tool_backend facet_tool_display facet::gltf)

# facet_render_run: facet-render's rendering (render_run.h, render_frames.h), on
# the backend --backend names, to PNG files.
if(FACET_WITH_PNG)
  add_library(facet_render_run STATIC render_frames.cpp render_run.cpp touch_run.cpp)
  facet_target_options(facet_render_run)
  target_link_libraries(facet_render_run PUBLIC facet_demo facet_tool_backend facet_tool_display facet::gltf facet::png
    facet::event_loop)
endif()

# facet_cli_pch: CLI11 is header-only and the slowest header the tools compile
# (seconds a file): precompiled once per build, reused by each tool's main.cpp
# (target_precompile_headers(REUSE_FROM)). It links facet::runtime for the tools'
# definitions (FACET_FIXED_POINT): GCC uses a precompiled header only under the
# same options.
find_package(CLI11 REQUIRED)
add_library(facet_cli_pch STATIC cli_precompiled.cpp)
facet_target_options(facet_cli_pch)
target_link_libraries(facet_cli_pch PRIVATE facet::runtime CLI11::CLI11)
target_precompile_headers(facet_cli_pch PRIVATE <CLI/CLI.hpp>)

# facet_tool_cli: the command-line parts every tool shares (tool_cli.h), on CLI11,
# and the device configuration under the tools' flags (tool_config.h).
add_library(facet_tool_cli STATIC tool_cli.cpp tool_config.cpp display_flag.cpp)
facet_target_options(facet_tool_cli)
target_link_libraries(facet_tool_cli PUBLIC facet_demo facet_config_cli facet_tool_display facet::config CLI11::CLI11)
target_precompile_headers(facet_tool_cli REUSE_FROM facet_cli_pch)

# facet_tool_main: run_guarded (tool_main.h), the outermost frame of every
# facet-* tool's main(), which turns an exception into exit status 3.
add_library(facet_tool_main STATIC tool_main.cpp)
facet_target_options(facet_tool_main)
target_link_libraries(facet_tool_main PUBLIC facet::runtime)

# facet_config_cli: the device configuration's flags (config_cli.h) for the
# tools, over facet::config.
add_library(facet_config_cli STATIC config_cli.cpp)
facet_target_options(facet_config_cli)
target_link_libraries(facet_config_cli PUBLIC facet::config facet::runtime PRIVATE CLI11::CLI11)
target_precompile_headers(facet_config_cli REUSE_FROM facet_cli_pch)

# facet_display_option: the display a tool draws to, from --display and the
# configuration's display section (display_option.h): headless, and the DRM
# display where the build has it.
add_library(facet_display_option STATIC display_option.cpp)
facet_target_options(facet_display_option)
target_link_libraries(facet_display_option PUBLIC facet::display facet::config facet::runtime)
if(TARGET facet_drm_display)
  target_link_libraries(facet_display_option PRIVATE facet::drm_display)
  target_compile_definitions(facet_display_option PRIVATE FACET_HAVE_DRM=1)
else()
  target_compile_definitions(facet_display_option PRIVATE FACET_HAVE_DRM=0)
endif()
if(TARGET facet_window_display)
  target_link_libraries(facet_display_option PRIVATE facet::window_display)
  target_compile_definitions(facet_display_option PRIVATE FACET_HAVE_WINDOW=1)
else()
  target_compile_definitions(facet_display_option PRIVATE FACET_HAVE_WINDOW=0)
endif()
if(TARGET facet_fbdev_display)
  target_link_libraries(facet_display_option PRIVATE facet::fbdev_display)
  target_compile_definitions(facet_display_option PRIVATE FACET_HAVE_FBDEV=1)
else()
  target_compile_definitions(facet_display_option PRIVATE FACET_HAVE_FBDEV=0)
endif()

# facet_tool_display: the display facet-render and facet-bench draw to
# (tool_display.h): opened at the tool's size, checked, its flips settled.
add_library(facet_tool_display STATIC tool_display.cpp)
facet_target_options(facet_tool_display)
target_link_libraries(facet_tool_display PUBLIC facet_display_option facet::runtime)
