# facet_probe: what display, input, GPIO and camera devices a machine has
# (probe_report.h), for facet-probe and the board's tests. libdrm, libevdev and
# libgpiod 1.6 from pkg-config (FACET_WITH_PROBE, backends/CMakeLists.txt);
# V4L2 and fbdev are the kernel's headers. nlohmann-json for the JSON report;
# facet::config for the starter configuration (starter_config.h).
find_path(FACET_NLOHMANN_JSON_INCLUDE_DIR nlohmann/json.hpp REQUIRED)
add_library(facet_probe STATIC
  drm_probe.cpp
  edid.cpp
  fbdev_probe.cpp
  gpio_probe.cpp
  input_probe.cpp
  probe_files.cpp
  probe_report.cpp
  report_json.cpp
  report_text.cpp
  starter_config.cpp
  sysfs_bitmap.cpp
  v4l2_probe.cpp)
facet_target_options(facet_probe)
target_include_directories(facet_probe PUBLIC ${PROJECT_SOURCE_DIR} ${FACET_NLOHMANN_JSON_INCLUDE_DIR})
# 64-bit file offsets on 32-bit ARM too, as the board's tests build.
target_compile_definitions(facet_probe PRIVATE _FILE_OFFSET_BITS=64)
target_link_libraries(facet_probe PUBLIC facet::config facet::runtime PRIVATE facet::input_devices PkgConfig::FACET_PROBE_DEVICES)
