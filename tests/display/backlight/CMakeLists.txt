# The sysfs backlight against a fake /sys tree of plain files.
facet_add_test(backlight_tests SOURCES backlight_test.cpp LIBS facet::backlight LABELS display backlight)
