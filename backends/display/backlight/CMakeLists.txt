# facet::backlight: a panel's backlight through /sys/class/backlight (FACET_WITH_FBDEV).
add_library(facet_backlight backlight.cpp)
add_library(facet::backlight ALIAS facet_backlight)
set_target_properties(facet_backlight PROPERTIES EXPORT_NAME backlight OUTPUT_NAME facet_backlight)
facet_target_options(facet_backlight)
target_link_libraries(facet_backlight PUBLIC facet::runtime)
