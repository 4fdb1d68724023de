# facet::input: the platform-free side of input: the one event form every
# source produces (input_event.h) and the frame thread's fixed-capacity queue
# (input_queue.h), and a touch device's raw coordinates to logical pixels
# (touch_transform.h). The drivers that fill it are backends/input (evdev),
# backends/gpio and the desktop window (backends/display).
facet_runtime_library(input SOURCES input_queue.cpp touch_transform.cpp USES facet_backend_api facet_core)
facet_unity_build(facet_input)
