# backends/input: evdev input devices.
# - facet::input_devices: what kind of device a node is by its capabilities
#   (device_class.h) and udev's calibration property (udev_calibration.h);
#   kernel headers only, built everywhere, shared with the device probe.
# - facet::evdev_input (FACET_WITH_EVDEV, libevdev): the devices read into the
#   frame thread's InputQueue, hotplug, permissions (evdev_input.h).
add_library(facet_input_devices device_class.cpp udev_calibration.cpp)
add_library(facet::input_devices ALIAS facet_input_devices)
set_target_properties(facet_input_devices PROPERTIES EXPORT_NAME input_devices OUTPUT_NAME facet_input_devices)
facet_target_options(facet_input_devices)
target_include_directories(facet_input_devices PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)

# The translator and the read loop over the seam (evdev_reader.h) need no
# libevdev either: the host tests and the fuzz target link them alone.
add_library(facet_evdev_events evdev_translator.cpp evdev_reader.cpp scripted_reader.cpp)
add_library(facet::evdev_events ALIAS facet_evdev_events)
set_target_properties(facet_evdev_events PROPERTIES EXPORT_NAME evdev_events OUTPUT_NAME facet_evdev_events)
facet_target_options(facet_evdev_events)
target_link_libraries(facet_evdev_events PUBLIC facet::runtime)

if(FACET_HAVE_EVDEV)
  add_library(facet_evdev_input
    evdev_device.cpp
    evdev_input.cpp
    hotplug_watch.cpp
    key_names.cpp
    node_access.cpp)
  add_library(facet::evdev_input ALIAS facet_evdev_input)
  set_target_properties(facet_evdev_input PROPERTIES EXPORT_NAME evdev_input OUTPUT_NAME facet_evdev_input)
  facet_target_options(facet_evdev_input)
  facet_unity_build(facet_evdev_input)
  target_link_libraries(facet_evdev_input PUBLIC facet::evdev_events facet::input_devices facet::runtime
    PRIVATE PkgConfig::FACET_LIBEVDEV)
endif()
