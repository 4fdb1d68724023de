// PNG files for the headless display and the golden-image tests, through libpng.
// Writing decodes the surface's pixels to 8-bit RGBA (RGB for formats without
// alpha); reading accepts any 8-bit PNG colour type and gives an ABGR8888 image,
// whose bytes are R, G, B, A in memory, as a PNG row stores them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "runtime/backend/image.h"
#include "runtime/backend/target.h"
#include "runtime/core/error.h"

namespace facet {

// file_unwritable if the file cannot be created or written; a partly written
// file is removed. The surface must be valid (pixels, a known format, a size).
Status write_png(const std::string& path, const ColorSurface& surface);

// Pixel count a decode may allocate unless the caller sets a budget.
constexpr std::uint64_t default_max_png_pixels = std::uint64_t(max_image_size) * max_image_size;

// file_not_found, file_unreadable, bad_format (not a PNG, truncated, corrupt),
// out_of_range (larger than max_image_size on a side), budget_exceeded (more
// than max_pixels pixels, checked from the header before anything is decoded).
Result<Image> read_png(const std::string& path, std::uint64_t max_pixels = default_max_png_pixels);

// The same for a PNG held in memory (an embedded image); name is used in messages.
Result<Image> decode_png(const void* data, std::size_t size, const std::string& name,
                         std::uint64_t max_pixels = default_max_png_pixels);

}  // namespace facet
