# Test support code shared by several test binaries.
# counting_allocator: replaces the global operator new (see its header).
add_library(facet_counting_allocator OBJECT counting_allocator.cpp)
facet_target_options(facet_counting_allocator)
target_include_directories(facet_counting_allocator PUBLIC ${PROJECT_SOURCE_DIR})

# test_paths: where a test finds the source tree and the glTF corpus, at run time.
add_library(facet_test_paths STATIC test_paths.cpp)
facet_target_options(facet_test_paths)
target_include_directories(facet_test_paths PUBLIC ${PROJECT_SOURCE_DIR})

# facet_test_pch: the heavy headers every test includes (GoogleTest, GLM, the
# standard library), precompiled once per build and reused by each test target
# (facet_add_test, target_precompile_headers(REUSE_FROM)). It links what the tests
# link, so that it compiles with their flags and definitions (FACET_FIXED_POINT):
# GCC uses a precompiled header only under the same options.
add_library(facet_test_pch STATIC precompiled.cpp)
facet_target_options(facet_test_pch)
target_link_libraries(facet_test_pch PRIVATE facet::runtime GTest::gtest)
target_precompile_headers(facet_test_pch PRIVATE
  <gtest/gtest.h>
  <glm/geometric.hpp> <glm/gtc/matrix_transform.hpp> <glm/gtc/quaternion.hpp> <glm/mat4x4.hpp>
  <algorithm> <array> <cmath> <cstdint> <cstring> <functional> <memory> <optional> <string> <vector>)
