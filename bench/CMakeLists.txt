# facet-microbench: Google Benchmark microbenchmarks of the software rasterizer
# (fill and triangle rates); facet-skinning-bench: its CPU deformation. Tools to
# run by hand, not tests. mesa_reference/: facet-image-diff and the software
# backend against its GLES2 backend on Mesa.
find_package(benchmark REQUIRED)
add_executable(facet-microbench raster_rate_bench.cpp)
facet_target_options(facet-microbench)
target_link_libraries(facet-microbench PRIVATE facet::soft benchmark::benchmark)

# facet-animation-bench: sampling one channel, and the player's blend of a clip.
add_executable(facet-animation-bench animation_bench.cpp)
facet_target_options(facet-animation-bench)
target_link_libraries(facet-animation-bench PRIVATE facet::runtime benchmark::benchmark)

# facet-skinning-bench: the CPU deformation of skinned and morphed draws per
# vertex (backends/soft/deform.h); scripts/bench-skinning.sh counts its
# instructions with callgrind.
add_executable(facet-skinning-bench skinning_bench.cpp)
facet_target_options(facet-skinning-bench)
target_link_libraries(facet-skinning-bench PRIVATE facet::soft benchmark::benchmark)

add_subdirectory(mesa_reference)

# facet-particle-bench: a step of 1,000 particles and building their billboards
# (runtime/particles/); scripts/bench-particles.sh counts its instructions with
# callgrind, float against fixed point.
add_executable(facet-particle-bench particle_bench.cpp)
facet_target_options(facet-particle-bench)
target_link_libraries(facet-particle-bench PRIVATE facet::runtime benchmark::benchmark)

# facet-particle-frame-bench: 10,000 additive particles through the render front
# end, the software backend against the GLES2 backend on Mesa llvmpipe in one
# run. It needs the apps' facet_tool_backend (the backends by name).
if(TARGET facet_tool_backend)
  find_package(CLI11 REQUIRED)
  add_executable(facet-particle-frame-bench particle_frame_bench.cpp)
  facet_target_options(facet-particle-frame-bench)
  target_link_libraries(facet-particle-frame-bench PRIVATE facet_tool_backend facet::runtime CLI11::CLI11)
  target_precompile_headers(facet-particle-frame-bench REUSE_FROM facet_cli_pch)
  if(TARGET facet::png)
    target_link_libraries(facet-particle-frame-bench PRIVATE facet::png)
    target_compile_definitions(facet-particle-frame-bench PRIVATE FACET_PARTICLE_FRAME_PNG=1)
  else()
    target_compile_definitions(facet-particle-frame-bench PRIVATE FACET_PARTICLE_FRAME_PNG=0)
  endif()
endif()

# facet-picking-bench: picks a second on DamagedHelmet with and without each
# primitive's hierarchy (runtime/picking/), and building the PickScene. It finds
# the glTF corpus as the tests do (tests/support/test_paths.h).
if(TARGET facet_gltf AND TARGET facet_test_paths)
  add_executable(facet-picking-bench picking_bench.cpp)
  facet_target_options(facet-picking-bench)
  target_link_libraries(facet-picking-bench PRIVATE facet::runtime facet::gltf facet_test_paths benchmark::benchmark)
endif()

# facet-camera-bench: CPU ms per converted 640x480 camera frame, YUYV, NV12 and
# MJPEG (backends/camera); plain C++, so a cross build can run it under qemu-user.
add_executable(facet-camera-bench camera_convert_bench.cpp)
facet_target_options(facet-camera-bench)
target_link_libraries(facet-camera-bench PRIVATE facet::camera)
