// TouchTransform: a touch device's raw coordinates to the display's logical
// pixels, in the order libinput applies them, so that a calibration written
// for libinput means the same here:
//   1. normalise by the device's absolute range: u = (raw - min) / (max - min + 1),
//      as libinput's evdev_device_transform does, so u is in [0, 1);
//   2. the calibration matrix (libinput's LIBINPUT_CALIBRATION_MATRIX: the
//      first two rows of a 3x3 matrix, on normalised coordinates);
//   3. onto the panel: u x the scan-out width, v x its height (the panel is
//      what the touch foil is glued to, so the turn comes after calibration);
//   4. the display's rotation: the point on the turned scan-out image to the
//      logical image (runtime/backend/rotation.h's logical_point), unless the
//      touch does not follow the rotation (a kernel or firmware already turns it).
// The result is clamped to the logical image, so absurd raw values give an edge
// pixel, never a point outside. Q24.8 logical pixels (input_event.h).
#pragma once

#include <array>
#include <cstdint>

#include "runtime/backend/rotation.h"
#include "runtime/core/error.h"

namespace facet::input {

// One axis as EVIOCGABS reports it (struct input_absinfo's minimum and maximum).
struct AbsRange {
  std::int32_t minimum = 0, maximum = 0;
};

struct TouchTransformDesc {
  AbsRange x, y;                                           // the device's ABS_(MT_)POSITION_X/Y ranges
  std::array<double, 6> calibration = {1, 0, 0, 0, 1, 0};  // a b c d e f: x' = a x + b y + c, y' = d x + e y + f
  Rotation rotation = Rotation::none;                      // the display's
  bool follows_rotation = true;                            // false: raw already in logical orientation
  std::int32_t logical_width = 0, logical_height = 0;      // the display's logical image
};

struct TouchPoint {
  std::int32_t x = 0, y = 0;  // logical pixels x touch_subpixels
  friend bool operator==(const TouchPoint&, const TouchPoint&) = default;
};

class TouchTransform {
 public:
  // invalid_argument when a range is empty (maximum <= minimum), the logical
  // size is not positive, or a calibration number is not finite.
  static Result<TouchTransform> make(const TouchTransformDesc& desc);

  TouchPoint map(std::int32_t raw_x, std::int32_t raw_y) const;
  const TouchTransformDesc& desc() const { return desc_; }

 private:
  explicit TouchTransform(const TouchTransformDesc& desc) : desc_(desc) {}
  TouchTransformDesc desc_;
};

}  // namespace facet::input
