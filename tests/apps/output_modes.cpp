#include "tests/apps/output_modes.h"

#include <cstring>

namespace facet::test {
namespace {

bool swaps_sides(Rotation rotation) { return rotation == Rotation::cw90 || rotation == Rotation::cw270; }

// Where a width x height image's logical pixel (x, y) lies in its turned
// output, written here apart from rotation.cpp.
void turned_place(Rotation rotation, std::int32_t width, std::int32_t height, std::int32_t x, std::int32_t y,
                  std::int32_t& out_x, std::int32_t& out_y) {
  switch (rotation) {
    case Rotation::none: out_x = x, out_y = y; return;
    case Rotation::cw90: out_x = height - 1 - y, out_y = x; return;
    case Rotation::cw180: out_x = width - 1 - x, out_y = height - 1 - y; return;
    case Rotation::cw270: out_x = y, out_y = width - 1 - x; return;
  }
}

// The output a frame turned by `rotation` starts as: every byte 0xA5, so a pixel
// no band reached fails the comparison (always in XRGB8888, whose fourth byte a
// frame writes as 0xFF; in a 565 format unless the reference has that colour).
Image blank_output(Rotation rotation, std::int32_t width, std::int32_t height, PixelFormat format) {
  Image output = swaps_sides(rotation) ? Image::create(height, width, format).value()
                                       : Image::create(width, height, format).value();
  std::memset(output.pixels.data(), 0xA5, output.pixels.size());
  return output;
}

soft::SoftBackendDesc backend_desc(const OutputMode& mode, RotatedOutput* output) {
  soft::SoftBackendDesc desc;
  desc.visibility = mode.visibility;
  desc.band_lines = mode.band_lines;
  desc.threads = mode.threads;
  desc.flush = soft::flush_to_output;
  desc.flush_user = output;
  return desc;
}

}  // namespace

ModeRender::ModeRender(const OutputMode& mode, std::int32_t width, std::int32_t height, PixelFormat format)
    : mode_(mode),
      output_(blank_output(mode.rotation, width, height, format)),
      logical_(mode.visibility == soft::Visibility::full && mode.rotation != Rotation::none
                   ? std::optional<Image>(Image::create(width, height, format).value())
                   : std::nullopt),
      rotated_{output_.surface(), mode.rotation, width, height},
      backend_(backend_desc(mode, &rotated_)) {}

void ModeRender::use_format(PixelFormat format) {
  output_ = blank_output(mode_.rotation, rotated_.width, rotated_.height, format);
  if (logical_) logical_ = Image::create(rotated_.width, rotated_.height, format).value();
  rotated_.surface = output_.surface();
}

RenderTarget ModeRender::target() {
  RenderTarget target;
  if (mode_.visibility != soft::Visibility::full)  // bands go to flush_to_output
    target.color = {nullptr, 0, rotated_.width, rotated_.height, output_.format};
  else target.color = logical_ ? logical_->surface() : output_.surface();
  return target;
}

Image ModeRender::logical_image() {
  if (logical_)
    copy_rotated(rotated_, logical_->pixels.data(), logical_->stride_bytes, {0, 0, logical_->width, logical_->height});
  Image image = Image::create(rotated_.width, rotated_.height, output_.format).value();
  const int bpp = bytes_per_pixel(output_.format);
  for (std::int32_t y = 0; y < image.height; ++y)
    for (std::int32_t x = 0; x < image.width; ++x) {
      std::int32_t out_x = 0, out_y = 0;
      turned_place(mode_.rotation, image.width, image.height, x, y, out_x, out_y);
      std::memcpy(image.row(y) + x * bpp, output_.row(out_y) + out_x * bpp, std::size_t(bpp));
    }
  return image;
}

}  // namespace facet::test
