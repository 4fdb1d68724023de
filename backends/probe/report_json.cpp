// The report as JSON (report_json.h): nlohmann's serializers for each struct.
#include "backends/probe/report_json.h"

namespace facet::probe {

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(DrmMode, name, width, height, refresh_hz, preferred)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(DrmConnector, name, status, modes, panel_orientation, monitor_name, width_mm,
                                   height_mm, dpms)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(DrmCard, path, by_path, driver, source, error, connectors)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(FbDevice, path, name, width, height, bits_per_pixel, line_length, virtual_height,
                                   pan_step, layout, source, error)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(GpioLine, offset, name, consumer, direction, active_low, used)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(GpioChip, path, name, label, num_lines, lines, error)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(V4l2FrameSize, width, height, max_width, max_height, step_width, step_height)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(V4l2Format, fourcc, description, sizes)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(V4l2Device, path, by_path, name, driver, bus_info, capture, formats, source, error)

// By hand: mt_slots is null where the count is not known.
void to_json(nlohmann::json& json, const InputDevice& device) {
  json = {{"path", device.path},
          {"by_path", device.by_path},
          {"name", device.name},
          {"kind", device.kind},
          {"can_open", device.can_open},
          {"error", device.error},
          {"direct", device.direct},
          {"pointer", device.pointer},
          {"absolute_xy", device.absolute_xy},
          {"multitouch", device.multitouch},
          {"mt_slots", device.mt_slots ? nlohmann::json(*device.mt_slots) : nlohmann::json()},
          {"keys", device.keys},
          {"rel_axes", device.rel_axes},
          {"calibration", device.calibration},
          {"source", device.source}};
}

nlohmann::json report_json(const ProbeReport& report) {
  return {{"drm_cards", report.drm_cards},
          {"fbdev", report.fbdev},
          {"input", report.input},
          {"gpio_chips", report.gpio_chips},
          {"video", report.video}};
}

}  // namespace facet::probe
