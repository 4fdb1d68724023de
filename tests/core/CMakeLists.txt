facet_add_test(core_tests SOURCES error_test.cpp checked_arithmetic_test.cpp LIBS facet::runtime facet::null LABELS core)
