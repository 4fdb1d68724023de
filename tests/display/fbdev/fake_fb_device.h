// A framebuffer in memory behind the FbDevice seam (fb_device.h), for host
// tests: screen info a test sets, screen memory a test reads back, and a
// record of every pan, vsync wait, blank and FBIOPUT_VSCREENINFO it was asked.
#pragma once

#include <linux/fb.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "backends/display/fbdev/fb_device.h"
#include "runtime/loop/clock.h"

namespace facet::fbdev::testing {

struct FakeFbState {
  std::string path = "/dev/fb-fake";
  fb_fix_screeninfo fixed{};
  fb_var_screeninfo variable{};
  std::vector<std::uint8_t> memory;
  // Largest virtual height FBIOPUT_VSCREENINFO accepts (0: refuses every put, EINVAL).
  std::uint32_t max_virtual_height = 0;
  int vsync_error = 0;              // what FBIO_WAITFORVSYNC answers
  std::int64_t vsync_takes_ns = 0;  // how far a wait moves `clock`
  loop::FakeClock* clock = nullptr;
  int blank_error = 0;
  std::vector<std::uint32_t> pans;  // yoffset of each FBIOPAN_DISPLAY
  std::vector<std::uint32_t> puts;  // yres_virtual of each FBIOPUT_VSCREENINFO
  std::vector<int> blanks;
  int vsync_waits = 0;
  std::size_t mapped = 0;
};

// A screen of width x height in the 32-bit XRGB8888 layout (or 16-bit RGB565
// with bits 16), with `screens` screens of virtual height and ypanstep 1.
inline void set_screen(FakeFbState& state, std::uint32_t width, std::uint32_t height, std::uint32_t screens,
                       std::uint32_t bits = 32) {
  fb_fix_screeninfo& f = state.fixed;
  fb_var_screeninfo& v = state.variable;
  f = {};
  v = {};
  std::snprintf(f.id, sizeof f.id, "fakefb");
  f.type = FB_TYPE_PACKED_PIXELS;
  f.visual = FB_VISUAL_TRUECOLOR;
  f.ypanstep = 1;
  f.line_length = width * bits / 8;
  v.xres = v.xres_virtual = width;
  v.yres = height;
  v.yres_virtual = height * screens;
  v.bits_per_pixel = bits;
  if (bits == 32) {
    v.red = {16, 8, 0};
    v.green = {8, 8, 0};
    v.blue = {0, 8, 0};
  } else {
    v.red = {11, 5, 0};
    v.green = {5, 6, 0};
    v.blue = {0, 5, 0};
  }
  state.max_virtual_height = height * 2;
  f.smem_len = f.line_length * height * std::max<std::uint32_t>(screens, 2);
  state.memory.assign(f.smem_len, 0);
}

class FakeFbDevice final : public FbDevice {
 public:
  explicit FakeFbDevice(FakeFbState& state) : state_(state) {}
  const std::string& path() const override { return state_.path; }
  int get_fixed(fb_fix_screeninfo& fixed) override {
    fixed = state_.fixed;
    return 0;
  }
  int get_variable(fb_var_screeninfo& variable) override {
    variable = state_.variable;
    return 0;
  }
  int put_variable(fb_var_screeninfo& variable) override {
    state_.puts.push_back(variable.yres_virtual);
    if (variable.yres_virtual > state_.max_virtual_height) return EINVAL;
    state_.variable.yres_virtual = variable.yres_virtual;
    state_.variable.yoffset = variable.yoffset;
    return 0;
  }
  int pan(const fb_var_screeninfo& variable) override {
    if (variable.yoffset + variable.yres > state_.variable.yres_virtual) return EINVAL;
    state_.pans.push_back(variable.yoffset);
    state_.variable.yoffset = variable.yoffset;
    return 0;
  }
  int wait_for_vsync() override {
    ++state_.vsync_waits;
    if (state_.clock) state_.clock->advance(state_.vsync_takes_ns);
    return state_.vsync_error;
  }
  int blank(int mode) override {
    state_.blanks.push_back(mode);
    return state_.blank_error;
  }
  std::uint8_t* map(std::size_t length, int& error) override {
    if (length > state_.memory.size()) {
      error = EINVAL;
      return nullptr;
    }
    state_.mapped = length;
    return state_.memory.data();
  }

 private:
  FakeFbState& state_;
};

inline std::unique_ptr<FbDevice> fake_device(FakeFbState& state) { return std::make_unique<FakeFbDevice>(state); }

}  // namespace facet::fbdev::testing
