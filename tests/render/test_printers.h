// Readable gtest failure output for render types: RGBA(1, 2, 3, 4), not raw bytes.
#pragma once

#include <ostream>

#include "runtime/backend/pixel_format.h"
#include "runtime/backend/rotation.h"

namespace facet {

inline void PrintTo(const Rgba8& c, std::ostream* out) {
  *out << "RGBA(" << int(c.r) << ", " << int(c.g) << ", " << int(c.b) << ", " << int(c.a) << ")";
}

inline void PrintTo(PixelFormat format, std::ostream* out) {
  const char* name = pixel_format_name(format);
  *out << (name ? name : "unknown pixel format");
}

inline void PrintTo(Rotation rotation, std::ostream* out) { *out << "cw" << rotation_degrees(rotation); }

}  // namespace facet
