# The frame loop: clocks and ticks, the pacing of game and idle mode, the loop
# on a fake clock with the headless display (runtime/loop, backends/loop), the
# poll() set on the real clock (timerfd, signalfd, idle CPU), and frames that
# allocate nothing (its own binary: it replaces operator new).
facet_add_test(loop_tests SOURCES clock_test.cpp frame_pacer_test.cpp frame_loop_test.cpp
  LIBS facet::event_loop LABELS loop UNITY_SKIP frame_loop_test.cpp)
facet_add_test(loop_event_tests SOURCES event_loop_test.cpp LIBS facet::event_loop LABELS loop)
# The loop's input stage: events, actions and gestures to the app, deadlines in
# the wait, record and replay to the same frames (runtime/loop/input_stage.h).
facet_add_test(loop_input_tests SOURCES input_stage_test.cpp LIBS facet::event_loop LABELS "loop;input")
facet_add_test(loop_allocation_tests SOURCES allocation_test.cpp LIBS facet::event_loop facet_demo
  facet_counting_allocator LABELS loop)
