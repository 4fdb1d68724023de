// The output modes the golden tests render every reference in: full mode (what
// they always did), band mode at several band heights and thread counts,
// scanline mode, and rotated outputs, full and band. Each mode's frame is turned back to logical
// orientation by this file's own loop (not copy_rotated) and compared with the
// one reference full mode has, so a reference holds for every way a device can
// take its frame: band mode must give full mode's bytes, rotation must move
// pixels and change none, and dither must stay keyed to logical coordinates.
// A new mode (another visibility, anti-aliasing) is one more line of
// output_modes.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <span>
#include <string>

#include "backends/soft/soft_backend.h"
#include "runtime/backend/image.h"
#include "runtime/backend/rotation.h"
#include "runtime/backend/target.h"

namespace facet::test {

struct OutputMode {
  const char* name;  // part of test names: letters, digits and '_'
  soft::Visibility visibility;
  std::uint32_t band_lines;  // modes that flush bands: rows per band
  std::uint32_t threads;     // modes that flush bands: bands rendered at once
  Rotation rotation;
};

// The first is full mode without rotation, the golden tests' mode before there were others.
inline constexpr OutputMode output_modes[] = {
    {"full", soft::Visibility::full, 16, 1, Rotation::none},
    {"band7", soft::Visibility::band, 7, 1, Rotation::none},
    {"band1_t3", soft::Visibility::band, 1, 3, Rotation::none},
    {"band16_t2_rot90", soft::Visibility::band, 16, 2, Rotation::cw90},
    {"band5_t2_rot180", soft::Visibility::band, 5, 2, Rotation::cw180},
    {"full_rot270", soft::Visibility::full, 16, 1, Rotation::cw270},
    {"band32_rot270", soft::Visibility::band, 32, 1, Rotation::cw270},
    {"scanline_t2", soft::Visibility::scanline, 1, 2, Rotation::none},
    {"scanline8_rot90", soft::Visibility::scanline, 8, 1, Rotation::cw90},
};

inline void PrintTo(const OutputMode& mode, std::ostream* out) { *out << mode.name; }

// One frame in an output mode: construct it, load the scene onto backend(),
// render one frame into target() (the caller adds dither and the like), then
// take logical_image(). The backend is a SoftBackend built for the mode whose
// bands go (soft::flush_to_output) to an output image of the turned size; full
// mode renders into that image, or, turned, into a logical image that
// logical_image() copies to it with copy_rotated. The scene must not outlive it.
// One scene loaded once may draw its frame in several formats (use_format), so
// a scene whose particles take long to simulate simulates once a mode.
class ModeRender {
 public:
  ModeRender(const OutputMode& mode, std::int32_t width, std::int32_t height, PixelFormat format);
  ModeRender(const ModeRender&) = delete;
  ModeRender& operator=(const ModeRender&) = delete;

  soft::SoftBackend& backend() { return backend_; }
  // The next frame in another format, on the same backend (and so the same
  // loaded scene): the output starts blank again.
  void use_format(PixelFormat format);
  // Full mode: the output, or the logical image when turned. The modes that
  // flush bands: the image's size and format only, with no pixels.
  RenderTarget target();
  // The output once the frame is done, turned back to width x height by the
  // rotation's formula, pixel by pixel.
  Image logical_image();

 private:
  OutputMode mode_;
  Image output_;                  // what a panel holds: the turned image, 0xA5 bytes until the frame reaches them
  std::optional<Image> logical_;  // full mode, turned: the render target
  RotatedOutput rotated_;
  soft::SoftBackend backend_;  // last: its flush writes to rotated_
};

}  // namespace facet::test
