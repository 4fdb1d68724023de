# The input queue: order, coalescing of moves, refusal when full (runtime/input).
facet_add_test(input_queue_tests SOURCES input_queue_test.cpp LIBS facet::input LABELS input)
