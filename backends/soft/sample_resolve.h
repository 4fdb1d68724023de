// The resolve of ordered-grid supersampling (book 4.3, "supersampling"): a
// frame rendered at k x k samples a pixel, each pixel made the rounded mean of
// its samples' stored 8-bit channels (what a GPU's multisample resolve does
// without an sRGB framebuffer), then encoded into the target's format and, for
// a 565 target that dithers, dithered at its logical pixel.
#pragma once

#include <cstdint>

#include "runtime/backend/pixel_format.h"
#include "runtime/backend/target.h"

namespace facet::soft {

// The samples' format for a target's: the target's own where it holds 8 bits
// a channel, else argb8888 (a 565 target's samples keep their 8 bits until the
// resolve).
PixelFormat sample_format(PixelFormat target);

// Resolves the pixels of `pixels` (logical, x y width height) from the samples
// whose first row, the top row of pixel row pixels.y, starts at `samples`
// (sample pixel k * pixels.x first), `sample_stride` bytes a row, into `out`
// (pixel pixels.x of row pixels.y), `out_stride` bytes a row. k is 2 or 4.
void resolve_samples(const std::uint8_t* samples, std::int32_t sample_stride, PixelFormat samples_format, int k,
                     std::uint8_t* out, std::int32_t out_stride, PixelFormat out_format, const Rect& pixels,
                     bool dither);

}  // namespace facet::soft
