# The console session's choices without a console (backends/display/vt); the
# console itself is tested on the emulated board.
facet_add_test(vt_session_tests SOURCES vt_session_test.cpp LIBS facet::vt LABELS display)
