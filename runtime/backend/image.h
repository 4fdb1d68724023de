// An owned image: pixels in one of facet's pixel formats, held in a vector, with a
// ColorSurface view so it can be a render target, a PNG to write or a golden
// reference. Used by tests, tools and the headless display; a device renders into
// memory it already owns (target.h) and never needs one.
#pragma once

#include <cstdint>
#include <vector>

#include "runtime/backend/pixel_format.h"
#include "runtime/backend/target.h"
#include "runtime/core/error.h"

namespace facet {

// Largest image edge Image::create accepts: the whole buffer then fits a 32-bit size_t.
constexpr std::int32_t max_image_size = 16384;

struct Image {
  std::int32_t width = 0, height = 0;
  PixelFormat format = PixelFormat::undefined;
  std::int32_t stride_bytes = 0;  // always width * bytes_per_pixel(format)
  std::vector<std::uint8_t> pixels;

  // A zeroed image; invalid_argument for a size below 1, unsupported for an
  // unknown format, out_of_range beyond max_image_size, out_of_memory.
  static Result<Image> create(std::int32_t width, std::int32_t height, PixelFormat format);

  ColorSurface surface();
  std::uint8_t* row(std::int32_t y) { return pixels.data() + std::size_t(y) * std::size_t(stride_bytes); }
  const std::uint8_t* row(std::int32_t y) const { return pixels.data() + std::size_t(y) * std::size_t(stride_bytes); }
  Rgba8 pixel(std::int32_t x, std::int32_t y) const;
  void set_pixel(std::int32_t x, std::int32_t y, Rgba8 color);
};

// The stride of a surface once 0 ("tightly packed") is resolved.
std::int32_t surface_stride(const ColorSurface& surface);
// First byte of row y of a surface.
std::uint8_t* surface_row(const ColorSurface& surface, std::int32_t y);

// A copy of source in another format: each pixel decoded and re-encoded, with no
// dither. The source must have pixels (a failed check otherwise); what
// Image::create refuses (a size past max_image_size, no memory for the copy)
// comes back as its error.
Result<Image> convert(const ColorSurface& source, PixelFormat format);

}  // namespace facet
