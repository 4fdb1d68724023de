# facet::png: PNG files through libpng, for the headless display and golden tests.
add_library(facet_png png_io.cpp)
add_library(facet::png ALIAS facet_png)
set_target_properties(facet_png PROPERTIES EXPORT_NAME png OUTPUT_NAME facet_png)
facet_target_options(facet_png)
target_link_libraries(facet_png PUBLIC facet::runtime PRIVATE PNG::PNG)
