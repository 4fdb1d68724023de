# facet::loop: the frame loop's platform-free part: clocks (clock.h), the
# pacing of game and idle mode (frame_pacer.h), frame statistics
# (frame_stats.h), the interface of the loop's wait (event_source.h) and its
# fake for tests (fake_events.h), and the input stage a frame runs first
# (input_stage.h: the queue popped, actions, record, replay, gestures). The poll() set and the loop that drives a
# display are backends/loop.
facet_runtime_library(loop SOURCES clock.cpp fake_events.cpp frame_pacer.cpp frame_stats.cpp input_stage.cpp
  USES facet_input facet_scene facet_core)
facet_unity_build(facet_loop)
