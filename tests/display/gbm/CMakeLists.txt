# The GBM display's checks that need no card (the card is tested on the
# emulated board).
facet_add_test(gbm_display_tests SOURCES gbm_display_test.cpp LIBS facet::gbm_display LABELS display)
