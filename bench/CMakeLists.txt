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
