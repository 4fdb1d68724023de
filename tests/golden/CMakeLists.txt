# facet_golden_harness: matches_golden() for tests that compare what they rendered
# with a reference PNG under tests/golden/reference. It reads and writes PNG files,
# so it exists only in builds with FACET_WITH_PNG.
if(NOT FACET_WITH_PNG)
  return()
endif()

add_library(facet_golden_harness STATIC golden.cpp)
facet_target_options(facet_golden_harness)
target_link_libraries(facet_golden_harness PUBLIC facet::png facet::runtime facet_test_paths GTest::gtest)
