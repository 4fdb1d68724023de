# facet::panel_display: panels without a mappable framebuffer, fed band by
# band through a callback, and the MIPI-DBI (ST7789, ILI9341) sink over Linux
# spidev (FACET_WITH_FBDEV; kernel headers only).
add_library(facet_panel_display
  mipi_dbi_panel.cpp
  panel_display.cpp
  spi_bus.cpp)
add_library(facet::panel_display ALIAS facet_panel_display)
set_target_properties(facet_panel_display PROPERTIES EXPORT_NAME panel_display OUTPUT_NAME facet_panel_display)
facet_target_options(facet_panel_display)
target_link_libraries(facet_panel_display PUBLIC facet::display)
