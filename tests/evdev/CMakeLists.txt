# backends/input on the host: device kinds, udev's calibration, and recorded
# event streams (streams/) through the seam under the translator
# (evdev_reader.h); with libevdev, key names, node access and permissions,
# hotplug in a temporary folder and the device pool on the real poll() loop.
facet_add_test(evdev_events_tests
  SOURCES device_class_test.cpp event_script.cpp translator_test.cpp udev_calibration_test.cpp
  LIBS facet::evdev_events facet::input_devices
  LABELS input evdev)
if(TARGET facet_evdev_input)
  facet_add_test(evdev_input_tests
    SOURCES evdev_input_test.cpp hotplug_test.cpp key_names_test.cpp node_access_test.cpp
    LIBS facet::evdev_input facet::event_loop
    LABELS input evdev)
endif()
