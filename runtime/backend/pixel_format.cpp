#include "runtime/backend/pixel_format.h"

#include <array>
#include <cstring>

#include "runtime/backend/pixel_codec.h"

namespace facet {
namespace {

struct FormatInfo {
  PixelFormat format;
  const char* name;
  int bytes_per_pixel;
  bool has_alpha;
};

constexpr std::array<FormatInfo, 6> formats = {{
    {PixelFormat::argb8888, "ARGB8888", 4, true},
    {PixelFormat::xrgb8888, "XRGB8888", 4, false},
    {PixelFormat::abgr8888, "ABGR8888", 4, true},
    {PixelFormat::rgb565, "RGB565", 2, false},
    {PixelFormat::bgr565, "BGR565", 2, false},
    {PixelFormat::rgb565_be, "RGB565_BE", 2, false},
}};

const FormatInfo* info_of(PixelFormat format) {
  for (const FormatInfo& info : formats)
    if (info.format == format) return &info;
  return nullptr;
}

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

}  // namespace

int bytes_per_pixel(PixelFormat format) {
  const FormatInfo* info = info_of(format);
  return info ? info->bytes_per_pixel : 0;
}

bool has_alpha(PixelFormat format) {
  const FormatInfo* info = info_of(format);
  return info && info->has_alpha;
}

const char* pixel_format_name(PixelFormat format) {
  const FormatInfo* info = info_of(format);
  return info ? info->name : nullptr;
}

std::optional<PixelFormat> parse_pixel_format(std::string_view name) {
  for (const FormatInfo& info : formats)
    if (equal_ignoring_case(name, info.name)) return info.format;
  return std::nullopt;
}

void encode_pixel(PixelFormat format, Rgba8 color, void* p) {
  pixel_codec::with_pixel_codec(format, [&](auto codec) { codec.encode(color, static_cast<std::uint8_t*>(p)); });
}

Rgba8 decode_pixel(PixelFormat format, const void* p) {
  return pixel_codec::with_pixel_codec(format,
                                       [&](auto codec) { return codec.decode(static_cast<const std::uint8_t*>(p)); });
}

void fill_row(PixelFormat format, void* row, std::int32_t count, Rgba8 color) {
  pixel_codec::with_pixel_codec(format, [&](auto codec) {
    constexpr int bytes = decltype(codec)::bytes;
    std::uint8_t encoded[bytes];
    codec.encode(color, encoded);
    auto* out = static_cast<std::uint8_t*>(row);
    for (std::int32_t i = 0; i < count; ++i, out += bytes) std::memcpy(out, encoded, bytes);
  });
}

void encode_row(PixelFormat format, const Rgba8* colors, std::int32_t count, void* row) {
  pixel_codec::with_pixel_codec(format, [&](auto codec) {
    auto* out = static_cast<std::uint8_t*>(row);
    for (std::int32_t i = 0; i < count; ++i, out += codec.bytes) codec.encode(colors[i], out);
  });
}

void decode_row(PixelFormat format, const void* row, std::int32_t count, Rgba8* colors) {
  pixel_codec::with_pixel_codec(format, [&](auto codec) {
    const auto* in = static_cast<const std::uint8_t*>(row);
    for (std::int32_t i = 0; i < count; ++i, in += codec.bytes) colors[i] = codec.decode(in);
  });
}

}  // namespace facet
