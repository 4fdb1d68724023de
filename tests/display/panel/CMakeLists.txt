# The band-callback panel display and the MIPI-DBI sink against a fake SPI bus.
facet_add_test(panel_display_tests SOURCES panel_test.cpp LIBS facet::panel_display LABELS display panel)
