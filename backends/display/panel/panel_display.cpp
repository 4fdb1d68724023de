// The band-callback panel display (panel_display.h).
#include "backends/display/panel/panel_display.h"

#include <algorithm>
#include <string>
#include <utility>

#include "runtime/core/check.h"

namespace facet::panel {
namespace {

constexpr std::int32_t max_side = 4096;

Error bad_field(const std::string& what) { return make_error(ErrorCode::invalid_argument, "panel display: " + what); }

Status validate(const PanelDisplayDesc& desc) {
  if (desc.width < 1 || desc.width > max_side || desc.height < 1 || desc.height > max_side)
    return bad_field("size " + std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                     ": each side must be 1..4096");
  if (!pixel_format_name(desc.format)) return bad_field("format: not a pixel format facet knows");
  const bool turned = desc.rotation == Rotation::cw90 || desc.rotation == Rotation::cw270;
  const std::int32_t logical_height = turned ? desc.width : desc.height;
  if (desc.band_lines < 1 || desc.band_lines > logical_height)
    return bad_field("band_lines " + std::to_string(desc.band_lines) + ": expected 1.." +
                     std::to_string(logical_height));
  if (!desc.sink) return bad_field("no sink: the callback that sends a band to the panel");
  return {};
}

display::DisplayInfo info_for(const PanelDisplayDesc& desc) {
  const bool turned = desc.rotation == Rotation::cw90 || desc.rotation == Rotation::cw270;
  display::DisplayInfo info;
  info.driver = "panel";
  info.device = desc.name;
  info.width = turned ? desc.height : desc.width;
  info.height = turned ? desc.width : desc.height;
  info.mode_width = desc.width;
  info.mode_height = desc.height;
  info.format = desc.format;
  info.rotation = desc.rotation;
  info.present = display::PresentMode::immediate;
  info.target = display::TargetKind::cpu;
  info.refresh_mhz = desc.refresh_mhz;
  info.buffer_count = 0;  // the panel's own memory is not the host's
  info.bytes_per_buffer = 0;
  info.shadow_bytes = std::size_t(info.width) * std::size_t(info.height) * std::size_t(bytes_per_pixel(desc.format));
  return info;
}

}  // namespace

Result<std::unique_ptr<PanelDisplay>> PanelDisplay::create(const PanelDisplayDesc& desc) {
  if (Status valid = validate(desc); !valid) return valid.error();
  return std::unique_ptr<PanelDisplay>(new PanelDisplay(desc, info_for(desc)));
}

PanelDisplay::PanelDisplay(const PanelDisplayDesc& desc, display::DisplayInfo info)
    : desc_(desc), info_(std::move(info)), shadow_((info_.shadow_bytes + 3) / 4, 0) {
  stride_ = info_.width * bytes_per_pixel(info_.format);
}

Result<display::Target> PanelDisplay::acquire() {
  FACET_CHECK(!acquired_, "PanelDisplay::acquire: the previous target was not presented");
  acquired_ = true;
  band_failure_ = Status{};
  display::Target target;
  target.kind = display::TargetKind::cpu;
  target.frame = next_frame_;
  target.cpu.color = {shadow_.data(), stride_, info_.width, info_.height, info_.format};
  return target;
}

Status PanelDisplay::deliver(const Rect& rect, const std::uint8_t* pixels, std::int32_t stride_bytes) {
  return desc_.sink({rect, pixels, stride_bytes, info_.format}, desc_.sink_user);
}

Status PanelDisplay::send_band(const Rect& rect, const std::uint8_t* pixels, std::int32_t stride_bytes) {
  FACET_CHECK(rect.x >= 0 && rect.y >= 0 && rect.width > 0 && rect.height > 0 && rect.x + rect.width <= info_.width &&
                  rect.y + rect.height <= info_.height,
              "PanelDisplay::send_band: the band lies outside the logical image");
  Status sent = deliver(rect, pixels, stride_bytes);
  if (band_failure_.ok() && !sent.ok()) band_failure_ = sent;
  return sent;
}

Status PanelDisplay::present(const display::PresentDesc& desc) {
  FACET_CHECK(acquired_, "PanelDisplay::present: no target was acquired");
  acquired_ = false;
  Status sent = std::exchange(band_failure_, Status{});
  if (desc.written == display::CpuWritten::color) {
    const auto* image = reinterpret_cast<const std::uint8_t*>(shadow_.data());
    for (std::int32_t y = 0; y < info_.height && sent.ok(); y += desc_.band_lines) {
      const std::int32_t lines = std::min(desc_.band_lines, info_.height - y);
      sent = deliver({0, y, info_.width, lines}, image + std::size_t(y) * std::size_t(stride_), stride_);
    }
  }
  if (!sent) return sent;
  const std::uint64_t frame = next_frame_++;
  ++timing_.presented;
  ++timing_.flips;
  timing_.last = {frame, timing_.flips, (desc_.clock ? *desc_.clock : static_cast<loop::Clock&>(steady_)).now_ns()};
  return {};
}

}  // namespace facet::panel
