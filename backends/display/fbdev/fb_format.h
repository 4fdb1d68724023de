// The pixel format of a framebuffer, from its screen info (linux/fb.h): a
// packed-pixel, true-colour framebuffer whose bit fields (offset and length
// of red, green, blue and transparency in a pixel) are one of the layouts
// facet renders. Anything else (palettes, grayscale, planes, 24 bits per pixel,
// FB_NONSTD formats, bit fields read from the right) is refused with the
// layout it has, so that the message says what the device offers.
#pragma once

#include <linux/fb.h>

#include <string>

#include "runtime/backend/pixel_format.h"
#include "runtime/core/error.h"

namespace facet::fbdev {

// The facet format of the framebuffer's layout: XRGB8888 or ARGB8888
// (red 16, green 8, blue 0, transparency unused or at 24), ABGR8888 (red 0,
// green 8, blue 16), RGB565 (red 11, green 5, blue 0), BGR565 (red 0, green 5,
// blue 11); unsupported naming `device` and the bit fields otherwise.
Result<PixelFormat> pixel_format_of(const std::string& device, const fb_fix_screeninfo& fixed,
                                    const fb_var_screeninfo& variable);

// "32 bits per pixel, red 16/8, green 8/8, blue 0/8, transp 24/8" (offset/length).
std::string bitfields_text(const fb_var_screeninfo& variable);

}  // namespace facet::fbdev
