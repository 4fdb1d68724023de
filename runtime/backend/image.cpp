#include "runtime/backend/image.h"

#include <new>
#include <string>

#include "runtime/core/check.h"

namespace facet {

Result<Image> Image::create(std::int32_t width, std::int32_t height, PixelFormat format) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const int bpp = bytes_per_pixel(format);
  if (bpp == 0) return make_error(ErrorCode::unsupported, "image " + size + ": unknown pixel format");
  if (width < 1 || height < 1) return make_error(ErrorCode::invalid_argument, "image " + size + ": empty");
  if (width > max_image_size || height > max_image_size)
    return make_error(ErrorCode::out_of_range,
                      "image " + size + ": larger than " + std::to_string(max_image_size) + " pixels on a side");
  Image image;
  image.width = width;
  image.height = height;
  image.format = format;
  image.stride_bytes = width * bpp;
  try {
    image.pixels.assign(std::size_t(image.stride_bytes) * std::size_t(height), 0);
  } catch (const std::bad_alloc&) {
    return make_error(ErrorCode::out_of_memory, "image " + size + ": no memory for its pixels");
  }
  return image;
}

ColorSurface Image::surface() { return ColorSurface{pixels.data(), stride_bytes, width, height, format}; }

Rgba8 Image::pixel(std::int32_t x, std::int32_t y) const {
  FACET_CHECK(x >= 0 && x < width && y >= 0 && y < height, "pixel outside the image");
  return decode_pixel(format, row(y) + x * bytes_per_pixel(format));
}

void Image::set_pixel(std::int32_t x, std::int32_t y, Rgba8 color) {
  FACET_CHECK(x >= 0 && x < width && y >= 0 && y < height, "pixel outside the image");
  encode_pixel(format, color, row(y) + x * bytes_per_pixel(format));
}

std::int32_t surface_stride(const ColorSurface& surface) {
  return surface.stride_bytes != 0 ? surface.stride_bytes : surface.width * bytes_per_pixel(surface.format);
}

std::uint8_t* surface_row(const ColorSurface& surface, std::int32_t y) {
  return static_cast<std::uint8_t*>(surface.pixels) + std::ptrdiff_t(y) * surface_stride(surface);
}

Result<Image> convert(const ColorSurface& source, PixelFormat format) {
  FACET_CHECK(source.pixels != nullptr, "convert: surface has no pixels");
  Result<Image> created = Image::create(source.width, source.height, format);
  if (!created) return created.error();
  Image& image = *created;
  std::vector<Rgba8> colors(std::size_t(source.width));
  for (std::int32_t y = 0; y < source.height; ++y) {
    decode_row(source.format, surface_row(source, y), source.width, colors.data());
    encode_row(format, colors.data(), source.width, image.row(y));
  }
  return std::move(image);
}

}  // namespace facet
