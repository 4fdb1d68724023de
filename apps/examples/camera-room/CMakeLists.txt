# camera-room: a camera's picture on a screen in a room (backends/camera).
add_executable(camera-room main.cpp)
facet_target_options(camera-room)
target_link_libraries(camera-room PRIVATE facet::camera facet::soft facet::png facet::config)
