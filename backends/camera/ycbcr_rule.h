// facet's one rule from 8-bit Y'CbCr to 8-bit R'G'B', in integers, so that a
// camera frame gives the same bytes on every CPU (no floating point at run time).
//
// The rule. Kr, Kb are the encoding's (BT.601: 0.299, 0.114; BT.709: 0.2126,
// 0.0722), Kg = 1 - Kr - Kb. The quantization gives Y' = (Y - 16) / 219 and
// Pb, Pr = (C - 128) / 224 (limited range), or Y' = Y / 255 and Pb, Pr =
// (C - 128) / 255 (full range, JFIF's). Then, each scaled by 255:
//   R' = Y' + 2 (1 - Kr) Pr
//   G' = Y' - 2 Kb (1 - Kb) / Kg Pb - 2 Kr (1 - Kr) / Kg Pr
//   B' = Y' + 2 (1 - Kb) Pb
// In fixed point, each of the five factors on the 8-bit values (255/219 for Y,
// 255/224 * 2 (1 - Kr) for Cr in R', ...) is round(factor * 65536), made at
// compile time; a channel is
//   clamp((y_scale * (Y - y_offset) + c1 * (C1 - 128) [+ c2 * (C2 - 128)] + 32768) >> 16, 0, 255)
// (>> of a negative int32 is arithmetic in C++20: the same on every CPU), which
// rounds half up.
//
// How far that is from the exact value in real numbers: each factor is within
// 2^-17 of exact, so the sum before rounding is within (255 + 128 + 128) * 2^-17
// < 0.0039 of the exact channel (|Y - y_offset| <= 255, |C - 128| <= 128). The
// result is the exact channel rounded to nearest and clamped, or one off where
// the exact channel lies within 0.0039 of a half (camera_convert_test.cpp
// checks every Y, Cb, Cr against a reference in double to that bound).
#pragma once

#include <algorithm>
#include <cstdint>

namespace facet::camera {

enum class YcbcrEncoding : std::uint8_t { bt601 = 0, bt709 };
enum class Quantization : std::uint8_t { limited = 0, full };

struct YcbcrRule {
  std::int32_t y_scale = 0, y_offset = 0;  // Y' = y_scale * (Y - y_offset), 16 fractional bits
  std::int32_t r_cr = 0;                   // R' += r_cr * (Cr - 128)
  std::int32_t g_cb = 0, g_cr = 0;         // G' -= g_cb * (Cb - 128) + g_cr * (Cr - 128)
  std::int32_t b_cb = 0;                   // B' += b_cb * (Cb - 128)
};

// The rule's fixed-point factors for an encoding and a quantization.
YcbcrRule ycbcr_rule(YcbcrEncoding encoding, Quantization quantization);

struct Rgb8 {
  std::uint8_t r, g, b;
};

inline std::uint8_t clamp8(std::int32_t v) { return std::uint8_t(std::clamp(v, 0, 255)); }

// One pixel by the rule.
inline Rgb8 to_rgb8(const YcbcrRule& k, std::int32_t y, std::int32_t cb, std::int32_t cr) {
  const std::int32_t luma = k.y_scale * (y - k.y_offset) + 32768;
  const std::int32_t u = cb - 128, v = cr - 128;
  return {clamp8((luma + k.r_cr * v) >> 16), clamp8((luma - k.g_cb * u - k.g_cr * v) >> 16),
          clamp8((luma + k.b_cb * u) >> 16)};
}

}  // namespace facet::camera
