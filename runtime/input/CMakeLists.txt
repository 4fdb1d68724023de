# facet::input: the platform-free side of input: the one event form every
# source produces (input_event.h), the frame thread's fixed-capacity queue
# (input_queue.h), a touch device's raw coordinates to logical pixels
# (touch_transform.h), the actions keys trigger (action_map.h), the gestures
# recognised from touches (gesture_recogniser.h, one small recogniser a file)
# and the record and replay of what the frame consumed (input_record.h). The
# drivers that fill the queue are backends/input (evdev), backends/gpio and the
# desktop window (backends/display).
facet_runtime_library(input SOURCES action_map.cpp input_queue.cpp touch_transform.cpp
  gesture.cpp gesture_list.cpp gesture_math.cpp touch_contacts.cpp tap_recogniser.cpp drag_recogniser.cpp
  two_finger_recogniser.cpp gesture_recogniser.cpp input_record.cpp input_recorder.cpp input_replayer.cpp
  USES facet_backend_api facet_math facet_core)
facet_unity_build(facet_input)
