// The band-callback panel display and the MIPI-DBI sink against a fake SPI
// bus that records each transfer with the D/C line's level: the init
// sequence, each band's window commands and pixel bytes exact, for two band
// heights, a turned panel with offsets, the bus's transfer limit, bands with
// padding and little-endian RGB565, and the errors.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "backends/display/panel/mipi_dbi_panel.h"
#include "backends/display/panel/panel_display.h"
#include "backends/display/panel/spi_bus.h"

namespace facet::panel {
namespace {

// A command byte and every byte sent with D/C high after it, up to the next command.
struct Sent {
  std::uint8_t command = 0;
  std::vector<std::uint8_t> data;
  friend bool operator==(const Sent&, const Sent&) = default;
};

class FakeSpi final : public SpiBus {
 public:
  explicit FakeSpi(std::size_t max_transfer = 4096) : max_(max_transfer) {}
  std::size_t max_transfer() const override { return max_; }
  Status transfer(std::span<const std::uint8_t> bytes) override {
    if (fail_) return make_error(ErrorCode::device_unavailable, "fake spi: failed");
    largest = std::max(largest, bytes.size());
    ++transfers;
    if (!dc_high) {
      EXPECT_EQ(bytes.size(), 1u) << "a command is one byte";
      sent.push_back({bytes[0], {}});
      return {};
    }
    EXPECT_FALSE(sent.empty()) << "data before any command";
    if (!sent.empty()) sent.back().data.insert(sent.back().data.end(), bytes.begin(), bytes.end());
    return {};
  }
  static Status set_dc(void* user, bool high) {
    static_cast<FakeSpi*>(user)->dc_high = high;
    ++static_cast<FakeSpi*>(user)->dc_changes;
    return {};
  }
  OutputLine dc() { return {set_dc, this}; }
  void fail() { fail_ = true; }

  std::vector<Sent> sent;
  std::size_t largest = 0;
  int transfers = 0, dc_changes = 0;
  bool dc_high = true;

 private:
  std::size_t max_;
  bool fail_ = false;
};

std::vector<std::uint8_t> bytes(std::initializer_list<int> values) {
  std::vector<std::uint8_t> out;
  for (int v : values) out.push_back(std::uint8_t(v));
  return out;
}

Sent window_command(std::uint8_t command, int first, int count) {
  const int last = first + count - 1;
  return {command, bytes({first >> 8, first & 0xFF, last >> 8, last & 0xFF})};
}

struct Rig {
  FakeSpi spi;
  loop::FakeClock clock;
  std::unique_ptr<MipiDbiPanel> panel;
  std::unique_ptr<PanelDisplay> display;

  Rig(MipiDbiDesc desc, std::int32_t band_lines, std::size_t max_transfer = 4096) : spi(max_transfer) {
    desc.dc = spi.dc();
    desc.clock = &clock;
    auto made = MipiDbiPanel::create(spi, desc);
    EXPECT_TRUE(made) << made.error().message;
    panel = std::move(*made);
    PanelDisplayDesc display_desc;
    display_desc.width = desc.width;
    display_desc.height = desc.height;
    display_desc.rotation = desc.rotation;
    display_desc.band_lines = band_lines;
    display_desc.sink = MipiDbiPanel::send;
    display_desc.sink_user = panel.get();
    display_desc.clock = &clock;
    auto opened = PanelDisplay::create(display_desc);
    EXPECT_TRUE(opened) << opened.error().message;
    display = std::move(*opened);
  }
};

// A frame whose pixel (x, y) is the u16 x * 256 + y, stored big-endian; returns its bytes.
std::vector<std::uint8_t> draw_pattern(PanelDisplay& display) {
  auto target = display.acquire();
  EXPECT_TRUE(target);
  const ColorSurface& color = target->cpu.color;
  std::vector<std::uint8_t> image;
  for (std::int32_t y = 0; y < color.height; ++y)
    for (std::int32_t x = 0; x < color.width; ++x) {
      auto* p = static_cast<std::uint8_t*>(color.pixels) + y * color.stride_bytes + x * 2;
      p[0] = std::uint8_t(x);
      p[1] = std::uint8_t(y);
      image.push_back(p[0]);
      image.push_back(p[1]);
    }
  return image;
}

// What a frame of `image` (width x height, rows of width * 2 bytes) in bands of `lines` rows sends.
std::vector<Sent> expected_bands(const std::vector<std::uint8_t>& image, int width, int height, int lines,
                                 int x_offset = 0, int y_offset = 0) {
  std::vector<Sent> out;
  for (int y = 0; y < height; y += lines) {
    const int count = std::min(lines, height - y);
    out.push_back(window_command(dcs::set_column_address, x_offset, width));
    out.push_back(window_command(dcs::set_page_address, y + y_offset, count));
    const auto first = image.begin() + std::ptrdiff_t(y) * width * 2;
    out.push_back(
        {dcs::write_memory_start, std::vector<std::uint8_t>(first, first + std::ptrdiff_t(count) * width * 2)});
  }
  return out;
}

TEST(MipiDbiPanel, InitResetsWakesSetsRgb565AndTheAddressModeAndTurnsOn) {
  FakeSpi spi;
  loop::FakeClock clock;
  std::vector<bool> reset_levels;
  MipiDbiDesc desc;
  desc.dc = spi.dc();
  desc.clock = &clock;
  desc.invert = true;
  desc.reset = {[](void* user, bool high) -> Status {
                  static_cast<std::vector<bool>*>(user)->push_back(high);
                  return {};
                },
                &reset_levels};
  auto panel = MipiDbiPanel::create(spi, desc);
  ASSERT_TRUE(panel);
  ASSERT_TRUE((*panel)->init());
  EXPECT_EQ(reset_levels, (std::vector<bool>{false, true}));
  const std::vector<Sent> init = {{0x01, {}}, {0x11, {}}, {0x3A, bytes({0x55})}, {0x36, bytes({0x00})}, {0x21, {}},
                                  {0x13, {}}, {0x29, {}}};
  EXPECT_EQ(spi.sent, init);
  EXPECT_GE(clock.now_ns(), 360'000'000) << "120 ms after reset, SWRESET and SLPOUT each";
}

TEST(MipiDbiPanel, TheAddressModeTurnsTheImage) {
  FakeSpi spi;
  MipiDbiDesc desc;
  desc.dc = spi.dc();
  const std::pair<Rotation, int> modes[] = {
      {Rotation::none, 0x00}, {Rotation::cw90, 0x60}, {Rotation::cw180, 0xC0}, {Rotation::cw270, 0xA0}};
  for (auto [rotation, mode] : modes) {
    desc.rotation = rotation;
    desc.bgr = false;
    EXPECT_EQ((*MipiDbiPanel::create(spi, desc))->address_mode(), mode);
    desc.bgr = true;
    EXPECT_EQ((*MipiDbiPanel::create(spi, desc))->address_mode(), mode | 0x08);
  }
}

TEST(PanelDisplay, AFrameInBandsOfEightRowsIsAWindowAndItsBytesPerBand) {
  MipiDbiDesc desc;
  desc.width = 40;
  desc.height = 24;
  Rig rig(desc, 8);
  const std::vector<std::uint8_t> image = draw_pattern(*rig.display);
  ASSERT_TRUE(rig.display->present());
  EXPECT_EQ(rig.spi.sent, expected_bands(image, 40, 24, 8));
  EXPECT_EQ(rig.spi.sent.size(), 9u);
  EXPECT_EQ(rig.display->timing().flips, 1u);
}

TEST(PanelDisplay, BandsOfFiveRowsEndWithAShorterOne) {
  MipiDbiDesc desc;
  desc.width = 40;
  desc.height = 24;
  Rig rig(desc, 5);
  const std::vector<std::uint8_t> image = draw_pattern(*rig.display);
  ASSERT_TRUE(rig.display->present());
  const std::vector<Sent> expected = expected_bands(image, 40, 24, 5);
  ASSERT_EQ(rig.spi.sent, expected);
  EXPECT_EQ(rig.spi.sent.size(), 15u);
  EXPECT_EQ(rig.spi.sent[13], window_command(dcs::set_page_address, 20, 4));
}

TEST(PanelDisplay, ATurnedPanelWithOffsetsGetsLogicalWindowsMovedByTheOffsets) {
  MipiDbiDesc desc;
  desc.width = 24;  // the controller's orientation: 24 wide, 40 high
  desc.height = 40;
  desc.rotation = Rotation::cw90;
  desc.x_offset = 2;
  desc.y_offset = 80;
  Rig rig(desc, 8);
  ASSERT_TRUE(rig.panel->init());
  EXPECT_EQ(rig.spi.sent[3], (Sent{0x36, bytes({0x60})}));
  rig.spi.sent.clear();
  EXPECT_EQ(rig.display->info().width, 40);
  EXPECT_EQ(rig.display->info().height, 24);
  const std::vector<std::uint8_t> image = draw_pattern(*rig.display);
  ASSERT_TRUE(rig.display->present());
  EXPECT_EQ(rig.spi.sent, expected_bands(image, 40, 24, 8, 2, 80));
}

TEST(PanelDisplay, PixelsGoInTransfersTheBusAllows) {
  MipiDbiDesc desc;
  desc.width = 40;
  desc.height = 24;
  Rig rig(desc, 8, 100);
  const std::vector<std::uint8_t> image = draw_pattern(*rig.display);
  ASSERT_TRUE(rig.display->present());
  EXPECT_EQ(rig.spi.sent, expected_bands(image, 40, 24, 8));
  EXPECT_LE(rig.spi.largest, 100u);
  // Each band's 640 bytes in 7 transfers, 9 command bytes and 6 window parameter transfers.
  EXPECT_EQ(rig.spi.transfers, 3 * (7 + 3 + 2));
}

TEST(PanelDisplay, BandsStraightFromABandBufferArePackedAndLittleEndianRgb565IsSwapped) {
  MipiDbiDesc desc;
  desc.width = 4;
  desc.height = 4;
  FakeSpi spi;
  desc.dc = spi.dc();
  auto panel = MipiDbiPanel::create(spi, desc);
  ASSERT_TRUE(panel);
  // Two rows of 3 pixels from column 1, rows 10 bytes apart, RGB565 little-endian.
  const std::uint8_t band[] = {0x01, 0xA0, 0x02, 0xA0, 0x03, 0xA0, 0, 0, 0, 0,
                               0x04, 0xB0, 0x05, 0xB0, 0x06, 0xB0, 0, 0, 0, 0};
  ASSERT_TRUE((*panel)->write_band({{1, 2, 3, 2}, band, 10, PixelFormat::rgb565}));
  const std::vector<Sent> expected = {
      window_command(dcs::set_column_address, 1, 3),
      window_command(dcs::set_page_address, 2, 2),
      {dcs::write_memory_start, bytes({0xA0, 0x01, 0xA0, 0x02, 0xA0, 0x03, 0xB0, 0x04, 0xB0, 0x05, 0xB0, 0x06})}};
  EXPECT_EQ(spi.sent, expected);
}

TEST(PanelDisplay, BandModeSendsEachBandAndPresentSendsNothingMore) {
  MipiDbiDesc desc;
  desc.width = 8;
  desc.height = 8;
  Rig rig(desc, 8);
  auto target = rig.display->acquire();
  ASSERT_TRUE(target);
  EXPECT_EQ(target->cpu.output.surface.pixels, nullptr) << "no framebuffer";
  const std::vector<std::uint8_t> rows(8 * 2 * 4, 0x5A);
  ASSERT_TRUE(rig.display->send_band({0, 0, 8, 4}, rows.data(), 16));
  ASSERT_TRUE(rig.display->send_band({0, 4, 8, 4}, rows.data(), 16));
  ASSERT_TRUE(rig.display->present({display::CpuWritten::output}));
  ASSERT_EQ(rig.spi.sent.size(), 6u);
  EXPECT_EQ(rig.spi.sent[4], window_command(dcs::set_page_address, 4, 4));
  EXPECT_EQ(rig.spi.sent[5].data, rows);
}

TEST(PanelDisplay, AFailedBandIsWhatPresentAnswers) {
  MipiDbiDesc desc;
  desc.width = 8;
  desc.height = 8;
  Rig rig(desc, 4);
  auto target = rig.display->acquire();
  ASSERT_TRUE(target);
  rig.spi.fail();
  const std::vector<std::uint8_t> rows(8 * 2 * 4, 0);
  EXPECT_FALSE(rig.display->send_band({0, 0, 8, 4}, rows.data(), 16));
  Status presented = rig.display->present({display::CpuWritten::output});
  EXPECT_EQ(presented.code(), ErrorCode::device_unavailable);
  EXPECT_EQ(rig.display->timing().presented, 0u);
  ASSERT_TRUE(rig.display->acquire());
  EXPECT_FALSE(rig.display->present());
}

TEST(PanelDisplay, RefusesBadSettings) {
  PanelDisplayDesc desc;
  desc.sink = MipiDbiPanel::send;
  desc.width = 0;
  EXPECT_EQ(PanelDisplay::create(desc).code(), ErrorCode::invalid_argument);
  desc.width = 240;
  desc.band_lines = 0;
  auto made = PanelDisplay::create(desc);
  ASSERT_FALSE(made);
  EXPECT_NE(made.error().message.find("band_lines"), std::string::npos);
  desc.band_lines = 8;
  desc.sink = nullptr;
  EXPECT_EQ(PanelDisplay::create(desc).code(), ErrorCode::invalid_argument);

  FakeSpi spi;
  MipiDbiDesc dbi;
  auto panel = MipiDbiPanel::create(spi, dbi);
  ASSERT_FALSE(panel);
  EXPECT_NE(panel.error().message.find("D/C"), std::string::npos);
  dbi.dc = spi.dc();
  auto made_panel = MipiDbiPanel::create(spi, dbi);
  ASSERT_TRUE(made_panel);
  const std::uint8_t pixel[4] = {};
  Status wrong = (*made_panel)->write_band({{0, 0, 1, 1}, pixel, 4, PixelFormat::xrgb8888});
  EXPECT_EQ(wrong.code(), ErrorCode::unsupported);
  EXPECT_NE(wrong.message().find("XRGB8888"), std::string::npos);
  EXPECT_EQ((*made_panel)->write_band({{0, 319, 1, 2}, pixel, 2, PixelFormat::rgb565_be}).code(),
            ErrorCode::out_of_range);
}

TEST(Spidev, ANodeThatIsNotThereIsNamed) {
  SpidevDesc desc;
  desc.device = "/nonexistent/spidev9.9";
  auto bus = open_spidev(desc);
  ASSERT_FALSE(bus);
  EXPECT_EQ(bus.code(), ErrorCode::device_unavailable);
  EXPECT_NE(bus.error().message.find("/nonexistent/spidev9.9"), std::string::npos);
}

TEST(Spidev, TheTransferLimitIsTheModulesBufsiz) {
  const std::filesystem::path root = std::filesystem::path(::testing::TempDir()) / "fake-sys-spidev";
  std::filesystem::remove_all(root);
  EXPECT_EQ(spidev_buffer_size(root.string()), 4096u) << "the kernel's default where the parameter is not there";
  std::filesystem::create_directories(root / "module/spidev/parameters");
  std::ofstream(root / "module/spidev/parameters/bufsiz") << "65536\n";
  EXPECT_EQ(spidev_buffer_size(root.string()), 65536u);
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace facet::panel
