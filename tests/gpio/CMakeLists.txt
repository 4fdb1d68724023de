# facet::gpio on the host: the quadrature decoder and the software debounce on
# synthetic edges, a line's edges to input events, gpio.lines to line requests
# (and to the uAPI v2's struct where it is built), and GpioInput without a chip
# in the poll() loop. The chips themselves are tested on the board's gpio-sim
# (tests/board).
set(gpio_test_sources quadrature_decoder_test.cpp debouncer_test.cpp line_plan_test.cpp line_state_test.cpp
  gpio_input_test.cpp)
if(FACET_HAVE_GPIO_UAPI2)
  list(APPEND gpio_test_sources uapi2_request_test.cpp)
endif()
facet_add_test(gpio_tests SOURCES ${gpio_test_sources} LIBS facet::gpio facet::event_loop LABELS gpio)
