# facet-microbench: Google Benchmark microbenchmarks of the software rasterizer
# (fill and triangle rates). A tool to run by hand, not a test. mesa_reference/:
# the Mesa peer picture and timing (FACET_BUILD_MESA_REFERENCE).
find_package(benchmark REQUIRED)
add_executable(facet-microbench raster_rate_bench.cpp)
facet_target_options(facet-microbench)
target_link_libraries(facet-microbench PRIVATE facet::soft benchmark::benchmark)

add_subdirectory(mesa_reference)
