// A ready-made panel sink: MIPI-DBI type C (4-line SPI with a D/C line)
// controllers of the ST7789 and ILI9341 class, driven by MIPI DCS commands
// (MIPI Alliance DCS 1.x; the ST7789V and ILI9341 datasheets). init() resets
// the controller and sets it up once: SWRESET, SLPOUT, COLMOD 0x55 (16 bits a
// pixel, RGB565), MADCTL (the memory access order that turns the image for
// the rotation, and RGB or BGR), INVON where the panel needs it, NORON and
// DISPON. Each band is then a window and its pixels: CASET (columns), RASET
// (rows), RAMWR and the band's RGB565 pixels, big-endian (the controller takes
// the high byte first), sent in transfers the bus allows (spi_bus.h).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "backends/display/panel/panel_display.h"
#include "backends/display/panel/spi_bus.h"
#include "runtime/backend/rotation.h"
#include "runtime/core/error.h"
#include "runtime/loop/clock.h"

namespace facet::panel {

// The DCS commands sent (MIPI DCS 1.x, table 5).
namespace dcs {
constexpr std::uint8_t soft_reset = 0x01;
constexpr std::uint8_t exit_sleep_mode = 0x11;
constexpr std::uint8_t enter_normal_mode = 0x13;
constexpr std::uint8_t enter_invert_mode = 0x21;
constexpr std::uint8_t set_display_on = 0x29;
constexpr std::uint8_t set_column_address = 0x2A;
constexpr std::uint8_t set_page_address = 0x2B;
constexpr std::uint8_t write_memory_start = 0x2C;
constexpr std::uint8_t set_address_mode = 0x36;
constexpr std::uint8_t set_pixel_format = 0x3A;
constexpr std::uint8_t pixel_format_rgb565 = 0x55;  // COLMOD: 16 bits a pixel on the interface and in memory
}  // namespace dcs

struct MipiDbiDesc {
  std::int32_t width = 240, height = 320;  // the visible area, in the controller's own orientation (1..4096)
  Rotation rotation = Rotation::none;      // turns by MADCTL: the logical size swaps for 90 and 270
  // The visible area's first column and row in the controller's memory, as the
  // controller addresses it in this rotation (a 240x240 ST7789 on its 240x320
  // memory: 0, 0 unturned, 0, 80 turned by 180).
  std::int32_t x_offset = 0, y_offset = 0;
  bool bgr = false;              // MADCTL's BGR bit: the panel's colour filter is in BGR order
  bool invert = false;           // INVON: the IPS panels of ST7789 modules show inverted colours without it
  OutputLine dc;                 // required: low for a command byte, high for its parameters and pixels
  OutputLine reset;              // optional: RESX, held low 10 us and released at init
  loop::Clock* clock = nullptr;  // the waits after reset and sleep out; null: the steady clock
};

class MipiDbiPanel {
 public:
  // invalid_argument naming the field out of range. The bus outlives the panel.
  static Result<std::unique_ptr<MipiDbiPanel>> create(SpiBus& bus, const MipiDbiDesc& desc);

  // Resets the controller and sets it up; the panel shows what its memory
  // holds (garbage until the first frame).
  Status init();
  // The band's window and pixels (RGB565 or RGB565_BE; others unsupported).
  Status write_band(const PanelBand& band);
  // A PanelSink: user is the MipiDbiPanel.
  static Status send(const PanelBand& band, void* user);

  // The logical size: width x height, swapped for 90 and 270.
  std::int32_t width() const { return turned() ? desc_.height : desc_.width; }
  std::int32_t height() const { return turned() ? desc_.width : desc_.height; }
  // MADCTL's value for the rotation: 0x00, 0x60 (MX MV), 0xC0 (MX MY), 0xA0 (MY MV), | 0x08 for BGR.
  std::uint8_t address_mode() const;
  Status command(std::uint8_t code, std::span<const std::uint8_t> parameters = {});

 private:
  MipiDbiPanel(SpiBus& bus, const MipiDbiDesc& desc);
  bool turned() const { return desc_.rotation == Rotation::cw90 || desc_.rotation == Rotation::cw270; }
  Status set_dc(bool data);
  Status pulse_reset();
  void wait_ms(std::int64_t ms);
  Status set_window(const Rect& rect);
  Status write_pixels(const PanelBand& band);
  Status flush_staging();

  SpiBus& bus_;
  MipiDbiDesc desc_;
  loop::SteadyClock steady_;
  loop::Clock* clock_ = nullptr;
  std::vector<std::uint8_t> staging_;  // pixels packed or swapped, one transfer's worth
  std::size_t staged_ = 0;
  int dc_ = -1;  // the D/C line's level as last set; -1: not yet
};

}  // namespace facet::panel
