# facet::display: the display interface (display.h) that every display driver
# implements, and the headless driver (headless/: frames in memory or as a PNG
# sequence, simulated flips). png/ is facet::png, the PNG files it writes.
if(FACET_WITH_PNG)
  add_subdirectory(png)
endif()

add_library(facet_display
  display.cpp
  headless/frame_pattern.cpp
  headless/headless_display.cpp
  headless/simulated_flips.cpp)
add_library(facet::display ALIAS facet_display)
set_target_properties(facet_display PROPERTIES EXPORT_NAME display OUTPUT_NAME facet_display)
facet_target_options(facet_display)
facet_unity_build(facet_display)
target_link_libraries(facet_display PUBLIC facet::runtime)
if(TARGET facet_png)
  target_link_libraries(facet_display PRIVATE facet::png)
  target_compile_definitions(facet_display PRIVATE FACET_HEADLESS_PNG=1)
else()
  target_compile_definitions(facet_display PRIVATE FACET_HEADLESS_PNG=0)
endif()
add_subdirectory(vt)
