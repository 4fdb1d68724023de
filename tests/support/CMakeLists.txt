# Test support code shared by several test binaries.
# counting_allocator: replaces the global operator new (see its header).
add_library(facet_counting_allocator OBJECT counting_allocator.cpp)
facet_target_options(facet_counting_allocator)
target_include_directories(facet_counting_allocator PUBLIC ${PROJECT_SOURCE_DIR})
