// The report as text (report_text.h).
#include "backends/probe/report_text.h"

#include <sstream>

namespace facet::probe {

namespace {

// A text printed as a list shows this many items, then how many more there are.
constexpr std::size_t kListedKeys = 8;

// "1 key", "2 keys".
std::string count_text(std::size_t count, const std::string& noun) {
  return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

std::string or_none(const std::string& text) { return text.empty() ? "none" : text; }

std::string quoted(const std::string& text) { return "\"" + text + "\""; }

// ", via sysfs (<why the ioctls failed>)" when the details are sysfs's.
std::string origin(const std::string& source, const std::string& error) {
  if (source == source_sysfs) return ", from sysfs (" + error + ")";
  return error.empty() ? "" : ", " + error;
}

std::string mode_text(const DrmMode& mode) {
  std::string text = mode.name;
  if (mode.refresh_hz != 0) text += "@" + std::to_string(mode.refresh_hz);
  return mode.preferred ? text + " (preferred)" : text;
}

void write_drm(std::ostream& out, const std::vector<DrmCard>& cards) {
  if (cards.empty()) out << "no DRM cards\n";
  for (const DrmCard& card : cards) {
    out << "DRM card " << card.path << ": driver " << or_none(card.driver) << ", by-path " << or_none(card.by_path)
        << ", " << count_text(card.connectors.size(), "connector") << origin(card.source, card.error) << "\n";
    for (const DrmConnector& connector : card.connectors) {
      out << "  connector " << connector.name << ": " << connector.status << ", " << connector.width_mm << "x"
          << connector.height_mm << " mm, panel orientation " << or_none(connector.panel_orientation) << ", monitor "
          << (connector.monitor_name.empty() ? "none" : quoted(connector.monitor_name)) << ", DPMS "
          << or_none(connector.dpms) << "\n";
      out << "    modes:";
      for (const DrmMode& mode : connector.modes) out << " " << mode_text(mode);
      out << (connector.modes.empty() ? " none\n" : "\n");
    }
  }
}

void write_fbdev(std::ostream& out, const std::vector<FbDevice>& devices) {
  if (devices.empty()) out << "no fbdev devices\n";
  for (const FbDevice& device : devices) {
    out << "fbdev " << device.path << ": " << quoted(device.name) << ", " << device.width << "x" << device.height
        << ", " << device.bits_per_pixel << " bits a pixel, " << device.line_length << " bytes a line, virtual height "
        << device.virtual_height << ", pan step " << device.pan_step
        << (device.layout.empty() ? "" : ", " + device.layout) << origin(device.source, device.error) << "\n";
  }
}

std::string keys_text(const std::vector<std::string>& keys) {
  std::string text = count_text(keys.size(), "key");
  for (std::size_t i = 0; i < keys.size() && i < kListedKeys; ++i) text += (i == 0 ? " (" : " ") + keys[i];
  if (keys.size() > kListedKeys) text += " and " + std::to_string(keys.size() - kListedKeys) + " more";
  return keys.empty() ? text : text + ")";
}

void write_input(std::ostream& out, const std::vector<InputDevice>& devices) {
  if (devices.empty()) out << "no input devices\n";
  for (const InputDevice& device : devices) {
    out << "input " << device.path << ": " << quoted(device.name) << ", " << device.kind;
    if (device.direct) out << ", direct";
    if (device.pointer) out << ", pointer";
    if (device.multitouch) {
      out << ", multitouch " << (device.mt_slots ? std::to_string(*device.mt_slots) : std::string("?")) << " slots";
    }
    out << ", " << keys_text(device.keys);
    for (const std::string& axis : device.rel_axes) out << ", " << axis;
    out << ", by-path " << or_none(device.by_path) << (device.can_open ? ", can open" : ", cannot open");
    if (!device.calibration.empty()) {
      out << ", udev calibration";
      for (const double value : device.calibration) out << " " << value;
    }
    out << origin(device.source, device.error) << "\n";
  }
}

void write_gpio(std::ostream& out, const std::vector<GpioChip>& chips) {
  if (chips.empty()) out << "no GPIO chips\n";
  for (const GpioChip& chip : chips) {
    out << "GPIO chip " << chip.path << ": " << chip.name << ", label " << quoted(chip.label) << ", "
        << count_text(chip.num_lines, "line") << (chip.error.empty() ? "" : ", " + chip.error) << "\n";
    for (const GpioLine& line : chip.lines) {
      out << "  line " << line.offset << " " << (line.name.empty() ? "unnamed" : quoted(line.name)) << ": "
          << line.direction << (line.active_low ? ", active low" : "")
          << (line.used ? ", used by " + or_none(line.consumer) : ", free") << "\n";
    }
  }
}

std::string size_text(const V4l2FrameSize& size) {
  std::string text = std::to_string(size.width) + "x" + std::to_string(size.height);
  if (size.max_width == 0) return text;
  return text + "-" + std::to_string(size.max_width) + "x" + std::to_string(size.max_height) + " step " +
         std::to_string(size.step_width) + "x" + std::to_string(size.step_height);
}

void write_video(std::ostream& out, const std::vector<V4l2Device>& devices) {
  if (devices.empty()) out << "no V4L2 devices\n";
  for (const V4l2Device& device : devices) {
    out << "V4L2 " << device.path << ": " << quoted(device.name) << ", driver " << or_none(device.driver)
        << (device.capture ? ", capture" : "") << ", by-path " << or_none(device.by_path)
        << origin(device.source, device.error) << "\n";
    for (const V4l2Format& format : device.formats) {
      out << "  format " << format.fourcc << " " << quoted(format.description) << ":";
      for (const V4l2FrameSize& size : format.sizes) out << " " << size_text(size);
      out << (format.sizes.empty() ? " sizes not listed\n" : "\n");
    }
  }
}

}  // namespace

std::string report_text(const ProbeReport& report) {
  std::ostringstream out;
  write_drm(out, report.drm_cards);
  write_fbdev(out, report.fbdev);
  write_input(out, report.input);
  write_gpio(out, report.gpio_chips);
  write_video(out, report.video);
  return out.str();
}

}  // namespace facet::probe
