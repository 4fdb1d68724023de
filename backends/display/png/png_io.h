// PNG files for the headless display and the golden-image tests, through libpng.
// Writing decodes the surface's pixels to 8-bit RGBA (RGB for formats without
// alpha); reading accepts any 8-bit PNG colour type and gives an ABGR8888 image,
// whose bytes are R, G, B, A in memory, as a PNG row stores them.
#pragma once

#include <string>

#include "runtime/core/error.h"
#include "runtime/render/image.h"
#include "runtime/render/target.h"

namespace facet {

// file_unwritable if the file cannot be created or written; a partly written
// file is removed. The surface must be valid (pixels, a known format, a size).
Status write_png(const std::string& path, const ColorSurface& surface);

// file_not_found, file_unreadable, bad_format (not a PNG, truncated, corrupt),
// out_of_range (larger than max_image_size).
Result<Image> read_png(const std::string& path);

}  // namespace facet
