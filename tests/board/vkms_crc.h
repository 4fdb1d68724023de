// The CRC vkms reports for a frame (debugfs dri/N/crtc-M/crc/data), computed
// on the test's side from the bytes it drew, as Linux 6.1's vkms_composer.c
// computes it: every row of the CRTC's mode is composed into a line of
// struct pixel_argb_u16 {u16 a, r, g, b} (8 bytes a pixel, little-endian on
// the board), the background opaque black, and crc32_le() runs over each line
// in turn from a seed of 0. An XRGB8888 pixel becomes a = 0xffff and each
// channel c * 257 (vkms_formats.c); an opaque plane that covers the mode
// replaces the background (pre_mul_alpha_blend with alpha 0xffff).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace facet::board {

// Linux's crc32_le(): the reflected CRC-32 polynomial 0xedb88320, with neither
// the initial nor the final inversion that zlib's crc32() adds.
std::uint32_t crc32_le(std::uint32_t crc, std::span<const std::uint8_t> bytes);

// vkms's CRC of a frame whose only plane is an XRGB8888 buffer of exactly the
// mode's size: `pixels` holds `height` rows of `pitch_pixels` pixels each.
std::uint32_t vkms_frame_crc_xrgb8888(std::span<const std::uint32_t> pixels, std::size_t width, std::size_t height,
                                      std::size_t pitch_pixels);

}  // namespace facet::board
