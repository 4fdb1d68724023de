# The input queue (order, coalescing, refusal when full) and the touch transform (runtime/input).
facet_add_test(input_tests SOURCES input_queue_test.cpp touch_transform_test.cpp action_map_test.cpp LIBS facet::input LABELS input)
# The gestures on hand-made event streams (runtime/input/gesture_recogniser.h).
facet_add_test(gesture_tests SOURCES gesture_test.cpp LIBS facet::input LABELS input)
# The input record file, the recorder and the replayer (runtime/input/input_record.h).
facet_add_test(input_record_tests SOURCES input_record_test.cpp LIBS facet::input LABELS input)
