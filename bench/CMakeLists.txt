# facet-microbench: Google Benchmark microbenchmarks of the software rasterizer
# (fill and triangle rates). A tool to run by hand, not a test. mesa_reference/:
# facet-image-diff and the software backend against its GLES2 backend on Mesa.
find_package(benchmark REQUIRED)
add_executable(facet-microbench raster_rate_bench.cpp)
facet_target_options(facet-microbench)
target_link_libraries(facet-microbench PRIVATE facet::soft benchmark::benchmark)

add_subdirectory(mesa_reference)
