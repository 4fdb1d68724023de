// The MIPI-DBI panel (mipi_dbi_panel.h).
#include "backends/display/panel/mipi_dbi_panel.h"

#include <algorithm>
#include <array>
#include <string>

namespace facet::panel {
namespace {

constexpr std::int32_t max_side = 4096;
constexpr std::size_t max_staging = 65536;

// MADCTL bits (ST7789V 9.1.28, ILI9341 8.2.29): row order, column order,
// row/column exchange, BGR.
constexpr std::uint8_t madctl_my = 0x80, madctl_mx = 0x40, madctl_mv = 0x20, madctl_bgr = 0x08;

Error bad_field(const std::string& what) { return make_error(ErrorCode::invalid_argument, "MIPI-DBI panel: " + what); }

Status validate(const MipiDbiDesc& desc) {
  if (desc.width < 1 || desc.width > max_side || desc.height < 1 || desc.height > max_side)
    return bad_field("size " + std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                     ": each side must be 1..4096");
  if (desc.x_offset < 0 || desc.y_offset < 0 || desc.x_offset + max_side > 0xFFFF || desc.y_offset + max_side > 0xFFFF)
    return bad_field("offset " + std::to_string(desc.x_offset) + "," + std::to_string(desc.y_offset) +
                     ": expected 0..61439");
  if (!desc.dc.set) return bad_field("no D/C line");
  return {};
}

std::array<std::uint8_t, 4> address_range(std::int32_t first, std::int32_t count) {
  const std::int32_t last = first + count - 1;
  return {std::uint8_t(first >> 8), std::uint8_t(first), std::uint8_t(last >> 8), std::uint8_t(last)};
}

}  // namespace

Result<std::unique_ptr<MipiDbiPanel>> MipiDbiPanel::create(SpiBus& bus, const MipiDbiDesc& desc) {
  if (Status valid = validate(desc); !valid) return valid.error();
  return std::unique_ptr<MipiDbiPanel>(new MipiDbiPanel(bus, desc));
}

MipiDbiPanel::MipiDbiPanel(SpiBus& bus, const MipiDbiDesc& desc)
    : bus_(bus), desc_(desc), clock_(desc.clock ? desc.clock : &steady_) {
  // Whole pixels only: a transfer never splits one.
  staging_.resize(std::clamp<std::size_t>(bus.max_transfer(), 2, max_staging) & ~std::size_t(1));
}

std::uint8_t MipiDbiPanel::address_mode() const {
  std::uint8_t mode = 0;
  switch (desc_.rotation) {
    case Rotation::none: break;
    case Rotation::cw90: mode = madctl_mx | madctl_mv; break;
    case Rotation::cw180: mode = madctl_mx | madctl_my; break;
    case Rotation::cw270: mode = madctl_my | madctl_mv; break;
  }
  return desc_.bgr ? std::uint8_t(mode | madctl_bgr) : mode;
}

Status MipiDbiPanel::set_dc(bool data) {
  if (dc_ == int(data)) return {};
  if (Status set = desc_.dc.set(desc_.dc.user, data); !set) return set;
  dc_ = int(data);
  return {};
}

Status MipiDbiPanel::command(std::uint8_t code, std::span<const std::uint8_t> parameters) {
  if (Status low = set_dc(false); !low) return low;
  if (Status sent = bus_.transfer({&code, 1}); !sent) return sent;
  if (parameters.empty()) return {};
  if (Status high = set_dc(true); !high) return high;
  return spi_write(bus_, parameters);
}

void MipiDbiPanel::wait_ms(std::int64_t ms) { clock_->sleep_until(clock_->now_ns() + ms * 1'000'000); }

// RESX low for at least 10 us, then 120 ms before the first command (ST7789V 7.4.5).
Status MipiDbiPanel::pulse_reset() {
  if (!desc_.reset.set) return {};
  if (Status low = desc_.reset.set(desc_.reset.user, false); !low) return low;
  wait_ms(1);
  if (Status high = desc_.reset.set(desc_.reset.user, true); !high) return high;
  wait_ms(120);
  return {};
}

Status MipiDbiPanel::init() {
  if (Status reset = pulse_reset(); !reset) return reset;
  // 120 ms after SWRESET before SLPOUT, 120 ms after SLPOUT before the next
  // sleep command, 5 ms before any (ST7789V 9.1.2, 9.1.12; ILI9341 8.2.2, 8.2.12).
  if (Status sent = command(dcs::soft_reset); !sent) return sent;
  wait_ms(120);
  if (Status sent = command(dcs::exit_sleep_mode); !sent) return sent;
  wait_ms(120);
  const std::uint8_t colmod = dcs::pixel_format_rgb565, madctl = address_mode();
  if (Status sent = command(dcs::set_pixel_format, {&colmod, 1}); !sent) return sent;
  if (Status sent = command(dcs::set_address_mode, {&madctl, 1}); !sent) return sent;
  if (desc_.invert)
    if (Status sent = command(dcs::enter_invert_mode); !sent) return sent;
  if (Status sent = command(dcs::enter_normal_mode); !sent) return sent;
  return command(dcs::set_display_on);
}

Status MipiDbiPanel::set_window(const Rect& rect) {
  const auto columns = address_range(rect.x + desc_.x_offset, rect.width);
  const auto rows = address_range(rect.y + desc_.y_offset, rect.height);
  if (Status sent = command(dcs::set_column_address, columns); !sent) return sent;
  if (Status sent = command(dcs::set_page_address, rows); !sent) return sent;
  return command(dcs::write_memory_start);
}

Status MipiDbiPanel::flush_staging() {
  if (staged_ == 0) return {};
  Status sent = bus_.transfer({staging_.data(), staged_});
  staged_ = 0;
  return sent;
}

// RGB565_BE rows that follow each other go as they are; other rows are
// packed (and RGB565's bytes swapped) into transfers of the staging buffer.
Status MipiDbiPanel::write_pixels(const PanelBand& band) {
  const std::size_t row_bytes = std::size_t(band.rect.width) * 2;
  if (Status high = set_dc(true); !high) return high;
  if (band.format == PixelFormat::rgb565_be && std::size_t(band.stride_bytes) == row_bytes)
    return spi_write(bus_, {band.pixels, row_bytes * std::size_t(band.rect.height)});
  const bool swap = band.format == PixelFormat::rgb565;
  for (std::int32_t y = 0; y < band.rect.height; ++y) {
    const std::uint8_t* row = band.pixels + std::size_t(y) * std::size_t(band.stride_bytes);
    for (std::size_t at = 0; at < row_bytes; at += 2) {
      if (staged_ == staging_.size())
        if (Status sent = flush_staging(); !sent) return sent;
      staging_[staged_] = swap ? row[at + 1] : row[at];
      staging_[staged_ + 1] = swap ? row[at] : row[at + 1];
      staged_ += 2;
    }
  }
  return flush_staging();
}

Status MipiDbiPanel::write_band(const PanelBand& band) {
  if (band.format != PixelFormat::rgb565_be && band.format != PixelFormat::rgb565)
    return make_error(ErrorCode::unsupported,
                      std::string("MIPI-DBI panel: bands in ") +
                          (pixel_format_name(band.format) ? pixel_format_name(band.format) : "?") +
                          ": the controller is set to RGB565 (COLMOD 0x55): render RGB565_BE");
  if (band.rect.x < 0 || band.rect.y < 0 || band.rect.width < 1 || band.rect.height < 1 ||
      band.rect.x + band.rect.width > width() || band.rect.y + band.rect.height > height())
    return make_error(ErrorCode::out_of_range, "MIPI-DBI panel: a band outside its " + std::to_string(width()) + "x" +
                                                   std::to_string(height()) + " pixels");
  if (Status window = set_window(band.rect); !window) return window;
  return write_pixels(band);
}

Status MipiDbiPanel::send(const PanelBand& band, void* user) {
  return static_cast<MipiDbiPanel*>(user)->write_band(band);
}

}  // namespace facet::panel
