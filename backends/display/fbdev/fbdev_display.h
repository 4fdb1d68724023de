// facet::fbdev_display: the Linux framebuffer (/dev/fbN) display for the
// software backend, a facet::display::Display (display.h) over the kernel's
// fbdev interface (linux/fb.h). It reads the screen info once, takes the pixel
// format from its bit fields (fb_format.h), maps the screen memory, and keeps
// a cached shadow of the logical image that the backend renders into.
//
// Double buffering is by panning: where the virtual height holds two screens, or FBIOPUT_VSCREENINFO can make it so,
// present() copies the shadow (turned for a rotated panel) into the buffer not shown and pans to it with
// FBIOPAN_DISPLAY; the wait for the refresh that shows it is at the top of the next frame (acquire), with
// FBIO_WAITFORVSYNC while it works (fb_vsync.h) and on the clock at the refresh rate after it stopped; none
// where the pan itself returns after that refresh (DRM's fbdev emulation). Where no pan is
// possible (ypanstep 0, no room) there is one buffer, the visible one, which present() copies into. Closing puts back
// the screen info found and unblanks. set_power blanks with FBIOBLANK.
#pragma once

#include <linux/fb.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "backends/display/display.h"
#include "backends/display/fbdev/fb_device.h"
#include "backends/display/fbdev/fb_vsync.h"
#include "backends/display/fbdev/fbdev_display_desc.h"
#include "runtime/core/error.h"
#include "runtime/loop/clock.h"

namespace facet::fbdev {

// What was found and chosen, beside DisplayInfo: for logs and tests.
struct FbdevOutputInfo {
  std::string id;                    // the driver's name for the framebuffer ("vkmsdrmfb", "simple-framebuffer")
  std::uint32_t virtual_height = 0;  // yres_virtual, after any change
  std::uint32_t line_length = 0;     // bytes a row
  bool panning = false;              // double buffered by FBIOPAN_DISPLAY
  bool grew_virtual = false;         // FBIOPUT_VSCREENINFO made the room for it
  // The pan returns once the screen panned to is shown: DRM's fbdev emulation
  // (its id is "<driver>drmfb"), whose pan is a blocking atomic commit.
  bool pan_shows = false;
};

class FbdevDisplay final : public display::Display {
 public:
  // invalid_argument for a bad desc; device_unavailable or unsupported naming
  // the node and the step that failed.
  static Result<std::unique_ptr<FbdevDisplay>> open(FbdevDisplayDesc desc);
  FbdevDisplay(const FbdevDisplay&) = delete;
  FbdevDisplay& operator=(const FbdevDisplay&) = delete;
  ~FbdevDisplay() override;

  const display::DisplayInfo& info() const override { return info_; }
  const FbdevOutputInfo& output() const { return output_; }
  const VsyncWaiter& vsync() const { return *vsync_; }
  Result<display::Target> acquire() override;
  Status present(const display::PresentDesc& desc = {}) override;
  bool target_ready() const override { return !flip_pending_; }
  display::FlipTiming timing() const override { return timing_; }
  int event_fd() const override { return -1; }
  Status dispatch_events() override { return {}; }
  Status set_power(bool on) override;
  bool powered() const override { return powered_; }

 private:
  FbdevDisplay(const FbdevDisplayDesc& desc, std::unique_ptr<FbDevice> device);
  Status read_screen_info();
  Status check_request();
  void choose_buffers(std::int32_t wanted);
  bool grow_virtual_height(std::int32_t wanted);
  std::int32_t buffers_that_fit() const;
  Status map_screen();
  void describe();
  void wait_for_flip();
  void complete_flip();
  RotatedOutput output_of(std::int32_t buffer) const;
  Status pan_to(std::int32_t buffer);
  void restore();

  display::DisplayDesc desc_;
  FbdevLog log_;
  std::unique_ptr<FbDevice> device_;
  std::unique_ptr<loop::Clock> own_clock_;
  loop::Clock* clock_ = nullptr;
  std::unique_ptr<VsyncWaiter> vsync_;
  fb_fix_screeninfo fixed_{};
  fb_var_screeninfo variable_{};
  fb_var_screeninfo found_{};  // as it was at open, put back at close
  PixelFormat format_ = PixelFormat::undefined;
  display::DisplayInfo info_;
  FbdevOutputInfo output_;
  display::FlipTiming timing_;
  std::uint8_t* screen_ = nullptr;     // the first visible pixel of buffer 0
  std::int32_t buffer_count_ = 1;      // screens in the virtual height that are used
  std::vector<std::uint32_t> shadow_;  // 32-bit words: aligned for every format
  std::int32_t shadow_stride_ = 0;
  std::int64_t refresh_ns_ = 0;    // the pacing period without a vsync wait
  std::int64_t presented_ns_ = 0;  // when the frame waiting for its refresh was presented
  std::uint64_t next_frame_ = 1;
  std::uint64_t pending_frame_ = 0;
  std::int32_t acquired_ = -1;
  std::int32_t front_ = 0;
  bool flip_pending_ = false;
  bool powered_ = true;
};

}  // namespace facet::fbdev
