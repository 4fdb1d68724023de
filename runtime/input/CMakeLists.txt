# facet::input: the platform-free side of input: the one event form every
# source produces (input_event.h), the frame thread's fixed-capacity queue
# (input_queue.h), a touch device's raw coordinates to logical pixels
# (touch_transform.h) and the actions keys trigger (action_map.h). The drivers
# that fill the queue are backends/input (evdev), backends/gpio and the
# desktop window (backends/display).
facet_runtime_library(input SOURCES action_map.cpp input_queue.cpp touch_transform.cpp
  USES facet_backend_api facet_core)
facet_unity_build(facet_input)
