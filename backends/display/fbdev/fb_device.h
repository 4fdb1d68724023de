// The fbdev driver's seam to the kernel: the few calls it makes on a
// /dev/fbN node (linux/fb.h: FBIOGET_VSCREENINFO, FBIOGET_FSCREENINFO,
// FBIOPUT_VSCREENINFO, FBIOPAN_DISPLAY, FBIO_WAITFORVSYNC, FBIOBLANK) and the
// mmap of its screen memory, as an interface, so that the display is tested on
// a host without a framebuffer through a fake that records what it was asked.
// LinuxFbDevice is the real one: an open node and its mapping.
#pragma once

#include <linux/fb.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "runtime/core/error.h"

namespace facet::fbdev {

// Each call returns 0 or the errno it failed with.
class FbDevice {
 public:
  virtual ~FbDevice() = default;
  virtual const std::string& path() const = 0;
  virtual int get_fixed(fb_fix_screeninfo& fixed) = 0;
  virtual int get_variable(fb_var_screeninfo& variable) = 0;
  // The kernel may change the fields it cannot honour: read them again after.
  virtual int put_variable(fb_var_screeninfo& variable) = 0;
  // Shows the rows from variable.yoffset (the other fields as get_variable gave them).
  virtual int pan(const fb_var_screeninfo& variable) = 0;
  // Blocks until the next vertical blank of the first output (FBIO_WAITFORVSYNC with 0).
  virtual int wait_for_vsync() = 0;
  virtual int blank(int mode) = 0;  // FB_BLANK_UNBLANK, FB_BLANK_POWERDOWN
  // The screen memory, `length` bytes from its start, mapped shared and
  // writable; stays mapped while the device lives. nullptr and the errno in
  // `error` when it fails.
  virtual std::uint8_t* map(std::size_t length, int& error) = 0;
};

// Opens a framebuffer node read-write. device_unavailable naming the node when
// it cannot be opened (for EACCES the `video` group the node usually belongs to).
Result<std::unique_ptr<FbDevice>> open_fb_device(const std::string& path);

// "<device>: <what>: <strerror(error)>".
std::string fb_error_text(const std::string& device, const std::string& what, int error);

}  // namespace facet::fbdev
