// facet::panel_display: a display for panels without a framebuffer the CPU
// can map (SPI and parallel MIPI-DBI panels, e-paper, an MCU's LCD
// controller), a facet::display::Display (display.h) whose frames leave as
// rectangles of pixels through a callback: the integrator's, or the MIPI-DBI
// panel's (mipi_dbi_panel.h).
//
// Two ways in, as the software backend draws (docs/FIRMWARE.md):
// - full mode: the backend renders into cpu.color, a shadow of the logical
//   image; present({CpuWritten::color}) sends it in bands of `band_lines`
//   rows, one callback each.
// - band mode: the backend's BandFlush calls send_band() with each band as it
//   is finished (rows of the logical image, no full-size buffer anywhere), and
//   present({CpuWritten::output}) sends nothing more; the first band that
//   failed is its answer. cpu.output is empty: there is no framebuffer.
// The callback returns when the pixels may be reused, so a frame is on the
// panel when present() returns: flips complete at once, and acquire never
// waits. Rotation is the sink's: the rectangles are in logical pixels, and a
// MIPI-DBI controller turns them with its memory access order (MADCTL).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "backends/display/display.h"
#include "runtime/backend/target.h"
#include "runtime/core/error.h"
#include "runtime/loop/clock.h"

namespace facet::panel {

// Logical rows [rect.y, rect.y + rect.height), columns from rect.x, the first
// pixel at `pixels`, rows `stride_bytes` apart. Valid only during the call.
struct PanelBand {
  Rect rect;
  const std::uint8_t* pixels = nullptr;
  std::int32_t stride_bytes = 0;
  PixelFormat format = PixelFormat::rgb565_be;
};

// Sends one band to the panel; returns when `band.pixels` may be reused.
using PanelSink = Status (*)(const PanelBand& band, void* user);

struct PanelDisplayDesc {
  std::int32_t width = 240, height = 240;  // the panel, as mounted before rotation (1..4096)
  Rotation rotation = Rotation::none;      // the sink's turn; the logical size swaps for 90 and 270
  PixelFormat format = PixelFormat::rgb565_be;
  std::int32_t band_lines = 16;   // full mode: rows a callback (1..height)
  std::uint32_t refresh_mhz = 0;  // what the panel refreshes at, for info(); 0: unknown
  PanelSink sink = nullptr;       // required
  void* sink_user = nullptr;
  std::string name = "panel";    // DisplayInfo::device
  loop::Clock* clock = nullptr;  // the flips' times; null: the steady clock
};

class PanelDisplay final : public display::Display {
 public:
  // invalid_argument naming the field out of range.
  static Result<std::unique_ptr<PanelDisplay>> create(const PanelDisplayDesc& desc);

  const display::DisplayInfo& info() const override { return info_; }
  Result<display::Target> acquire() override;
  Status present(const display::PresentDesc& desc = {}) override;
  bool target_ready() const override { return true; }
  display::FlipTiming timing() const override { return timing_; }
  int event_fd() const override { return -1; }
  Status dispatch_events() override { return {}; }

  // One band of the frame being drawn, straight to the panel (band mode). A
  // failure is kept for present({CpuWritten::output}) and returned here too.
  Status send_band(const Rect& rect, const std::uint8_t* pixels, std::int32_t stride_bytes);

 private:
  PanelDisplay(const PanelDisplayDesc& desc, display::DisplayInfo info);
  Status deliver(const Rect& rect, const std::uint8_t* pixels, std::int32_t stride_bytes);

  PanelDisplayDesc desc_;
  loop::SteadyClock steady_;
  display::DisplayInfo info_;
  display::FlipTiming timing_;
  std::vector<std::uint32_t> shadow_;  // 32-bit words: aligned for every format
  std::int32_t stride_ = 0;
  Status band_failure_;  // the first band of this frame that failed
  std::uint64_t next_frame_ = 1;
  bool acquired_ = false;
};

}  // namespace facet::panel
