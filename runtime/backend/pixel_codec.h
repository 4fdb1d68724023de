// Inline per-format pixel encoders and decoders for the inner loops of the software
// rasterizer. PixelCodec<F> encodes and decodes one pixel of format F with no
// branch on the format; with_pixel_codec() switches on a run-time format once and
// hands the matching codec to a generic lambda, so a span loop is compiled once
// per format. Bytes are written one by one: the layout is the same on any host
// byte order and a pixel needs no alignment.
#pragma once

#include <cstdint>
#include <utility>

#include "runtime/backend/pixel_format.h"
#include "runtime/core/check.h"

namespace facet {
namespace pixel_codec {

// 5- and 6-bit channels widen by bit replication, so 0 -> 0 and full -> 0xFF exactly.
constexpr std::uint8_t expand5(std::uint32_t v5) { return std::uint8_t(v5 << 3 | v5 >> 2); }
constexpr std::uint8_t expand6(std::uint32_t v6) { return std::uint8_t(v6 << 2 | v6 >> 4); }

// Packs with the first colour argument in bits 15..11 (R for RGB565, B for BGR565).
constexpr std::uint16_t pack565(std::uint8_t high, std::uint8_t green, std::uint8_t low) {
  return std::uint16_t((high >> 3) << 11 | (green >> 2) << 5 | (low >> 3));
}
constexpr std::uint8_t high5(std::uint16_t v) { return expand5(v >> 11); }
constexpr std::uint8_t green6(std::uint16_t v) { return expand6((v >> 5) & 0x3F); }
constexpr std::uint8_t low5(std::uint16_t v) { return expand5(v & 0x1F); }

inline void store_le16(std::uint16_t v, std::uint8_t* p) {
  p[0] = std::uint8_t(v);
  p[1] = std::uint8_t(v >> 8);
}
inline void store_be16(std::uint16_t v, std::uint8_t* p) {
  p[0] = std::uint8_t(v >> 8);
  p[1] = std::uint8_t(v);
}
inline std::uint16_t load_le16(const std::uint8_t* p) { return std::uint16_t(p[0] | p[1] << 8); }
inline std::uint16_t load_be16(const std::uint8_t* p) { return std::uint16_t(p[0] << 8 | p[1]); }

template <PixelFormat F>
struct PixelCodec;

template <>
struct PixelCodec<PixelFormat::argb8888> {
  static constexpr PixelFormat format = PixelFormat::argb8888;
  static constexpr int bytes = 4;
  static void encode(Rgba8 c, std::uint8_t* p) { p[0] = c.b, p[1] = c.g, p[2] = c.r, p[3] = c.a; }
  static Rgba8 decode(const std::uint8_t* p) { return {p[2], p[1], p[0], p[3]}; }
};

template <>
struct PixelCodec<PixelFormat::xrgb8888> {
  static constexpr PixelFormat format = PixelFormat::xrgb8888;
  static constexpr int bytes = 4;
  static void encode(Rgba8 c, std::uint8_t* p) { p[0] = c.b, p[1] = c.g, p[2] = c.r, p[3] = 0xFF; }
  static Rgba8 decode(const std::uint8_t* p) { return {p[2], p[1], p[0], 0xFF}; }
};

template <>
struct PixelCodec<PixelFormat::abgr8888> {
  static constexpr PixelFormat format = PixelFormat::abgr8888;
  static constexpr int bytes = 4;
  static void encode(Rgba8 c, std::uint8_t* p) { p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = c.a; }
  static Rgba8 decode(const std::uint8_t* p) { return {p[0], p[1], p[2], p[3]}; }
};

template <>
struct PixelCodec<PixelFormat::rgb565> {
  static constexpr PixelFormat format = PixelFormat::rgb565;
  static constexpr int bytes = 2;
  static void encode(Rgba8 c, std::uint8_t* p) { store_le16(pack565(c.r, c.g, c.b), p); }
  static Rgba8 decode(const std::uint8_t* p) {
    const std::uint16_t v = load_le16(p);
    return {high5(v), green6(v), low5(v), 0xFF};
  }
};

template <>
struct PixelCodec<PixelFormat::bgr565> {
  static constexpr PixelFormat format = PixelFormat::bgr565;
  static constexpr int bytes = 2;
  static void encode(Rgba8 c, std::uint8_t* p) { store_le16(pack565(c.b, c.g, c.r), p); }
  static Rgba8 decode(const std::uint8_t* p) {
    const std::uint16_t v = load_le16(p);
    return {low5(v), green6(v), high5(v), 0xFF};
  }
};

template <>
struct PixelCodec<PixelFormat::rgb565_be> {
  static constexpr PixelFormat format = PixelFormat::rgb565_be;
  static constexpr int bytes = 2;
  static void encode(Rgba8 c, std::uint8_t* p) { store_be16(pack565(c.r, c.g, c.b), p); }
  static Rgba8 decode(const std::uint8_t* p) {
    const std::uint16_t v = load_be16(p);
    return {high5(v), green6(v), low5(v), 0xFF};
  }
};

// Calls fn(PixelCodec<format>{}) and returns its result. An unknown format is a
// caller's bug: targets are validated before anything is drawn.
template <class Fn>
decltype(auto) with_pixel_codec(PixelFormat format, Fn&& fn) {
  switch (format) {
    case PixelFormat::argb8888: return std::forward<Fn>(fn)(PixelCodec<PixelFormat::argb8888>{});
    case PixelFormat::xrgb8888: return std::forward<Fn>(fn)(PixelCodec<PixelFormat::xrgb8888>{});
    case PixelFormat::abgr8888: return std::forward<Fn>(fn)(PixelCodec<PixelFormat::abgr8888>{});
    case PixelFormat::rgb565: return std::forward<Fn>(fn)(PixelCodec<PixelFormat::rgb565>{});
    case PixelFormat::bgr565: return std::forward<Fn>(fn)(PixelCodec<PixelFormat::bgr565>{});
    case PixelFormat::rgb565_be: return std::forward<Fn>(fn)(PixelCodec<PixelFormat::rgb565_be>{});
    case PixelFormat::undefined: break;
  }
  FACET_CHECK(false, "unknown pixel format");
}

// 4x4 Bayer matrix: each value 0..15 once, neighbours far apart, so a flat colour
// between two 565 levels turns into an even pattern of the two.
inline constexpr std::uint8_t bayer4[4][4] = {
    {0, 8, 2, 10},
    {12, 4, 14, 6},
    {3, 11, 1, 9},
    {15, 7, 13, 5},
};

inline std::uint8_t add_saturated(std::uint8_t v, std::uint32_t add) {
  const std::uint32_t sum = v + add;
  return std::uint8_t(sum > 0xFF ? 0xFF : sum);
}

// 4x4 ordered (Bayer) dither for 565 targets, keyed to logical pixel coordinates
// so that bands, tiles and rotated outputs dither identically, the one every
// backend applies (the GLES2 backend at read-back). Returns the colour to
// truncate: each channel raised by a threshold below one 5- or 6-bit step.
// The thresholds cover one quantisation step evenly (0..7 for the 8-wide steps of a
// 5-bit channel, 0..3 for the 4-wide steps of 6-bit green), so truncating the
// dithered value rounds v up with probability (v mod step) / step: the average
// over a 4x4 block is v. Alpha is not quantised and stays as it is.
inline Rgba8 dither_565(Rgba8 c, std::int32_t x, std::int32_t y) {
  const std::uint32_t t = bayer4[y & 3][x & 3];
  return {add_saturated(c.r, t >> 1), add_saturated(c.g, t >> 2), add_saturated(c.b, t >> 1), c.a};
}

}  // namespace pixel_codec
}  // namespace facet
