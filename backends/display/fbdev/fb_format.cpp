// Framebuffer bit fields to facet pixel formats (fb_format.h).
#include "backends/display/fbdev/fb_format.h"

#include <array>

namespace facet::fbdev {
namespace {

struct Layout {
  std::uint32_t bits;
  std::uint32_t red, green, blue;  // offsets; lengths are 8 (32 bits) or 5, 6, 5 (16 bits)
  bool transparency;               // transp 24/8 rather than unused
  PixelFormat format;
};

// XRGB8888's X byte is ignored by a framebuffer whose transp length is 0; so
// is ABGR8888's alpha byte there: facet writes 0xFF, which changes nothing.
constexpr std::array<Layout, 6> layouts = {{
    {32, 16, 8, 0, false, PixelFormat::xrgb8888},
    {32, 16, 8, 0, true, PixelFormat::argb8888},
    {32, 0, 8, 16, false, PixelFormat::abgr8888},
    {32, 0, 8, 16, true, PixelFormat::abgr8888},
    {16, 11, 5, 0, false, PixelFormat::rgb565},
    {16, 0, 5, 11, false, PixelFormat::bgr565},
}};

bool lengths_fit(const fb_var_screeninfo& v, std::uint32_t bits) {
  if (bits == 32) return v.red.length == 8 && v.green.length == 8 && v.blue.length == 8;
  return v.red.length == 5 && v.green.length == 6 && v.blue.length == 5;
}

bool transparency_fits(const fb_var_screeninfo& v, bool transparency) {
  if (!transparency) return v.transp.length == 0;
  return v.transp.offset == 24 && v.transp.length == 8;
}

bool matches(const Layout& layout, const fb_var_screeninfo& v) {
  return v.bits_per_pixel == layout.bits && lengths_fit(v, layout.bits) && v.red.offset == layout.red &&
         v.green.offset == layout.green && v.blue.offset == layout.blue && transparency_fits(v, layout.transparency) &&
         !v.red.msb_right && !v.green.msb_right && !v.blue.msb_right;
}

std::string field_text(const char* name, const fb_bitfield& field) {
  std::string text = std::string(name) + " " + std::to_string(field.offset) + "/" + std::to_string(field.length);
  if (field.msb_right) text += " (msb right)";
  return text;
}

Error refused(const std::string& device, const std::string& why) {
  return make_error(ErrorCode::unsupported, "fbdev: " + device + ": " + why +
                                                ": facet renders XRGB8888, ARGB8888, ABGR8888, RGB565 and BGR565");
}

}  // namespace

std::string bitfields_text(const fb_var_screeninfo& v) {
  return std::to_string(v.bits_per_pixel) + " bits per pixel, " + field_text("red", v.red) + ", " +
         field_text("green", v.green) + ", " + field_text("blue", v.blue) + ", " + field_text("transp", v.transp);
}

Result<PixelFormat> pixel_format_of(const std::string& device, const fb_fix_screeninfo& fixed,
                                    const fb_var_screeninfo& variable) {
  if (fixed.type != FB_TYPE_PACKED_PIXELS)
    return refused(device, "not packed pixels (type " + std::to_string(fixed.type) + ")");
  if (fixed.visual != FB_VISUAL_TRUECOLOR && fixed.visual != FB_VISUAL_DIRECTCOLOR)
    return refused(device, "not true colour (visual " + std::to_string(fixed.visual) + ", a palette or grayscale)");
  if (variable.grayscale != 0)
    return refused(device, "grayscale or a FOURCC format (grayscale " + std::to_string(variable.grayscale) + ")");
  if (variable.nonstd != 0)
    return refused(device, "a non-standard format (nonstd " + std::to_string(variable.nonstd) + ")");
  for (const Layout& layout : layouts)
    if (matches(layout, variable)) return layout.format;
  return refused(device, bitfields_text(variable));
}

}  // namespace facet::fbdev
