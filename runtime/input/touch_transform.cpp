#include "runtime/input/touch_transform.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "runtime/input/input_event.h"

namespace facet::input {
namespace {

bool turned(Rotation rotation) { return rotation == Rotation::cw90 || rotation == Rotation::cw270; }

double normalised(std::int32_t raw, AbsRange range) {
  return (double(raw) - double(range.minimum)) / (double(range.maximum) - double(range.minimum) + 1.0);
}

std::int32_t to_subpixels(double pixels, std::int32_t size) {
  const double limit = double(size) * touch_subpixels - 1.0;
  return std::int32_t(std::clamp(std::floor(pixels * touch_subpixels), 0.0, limit));
}

}  // namespace

Result<TouchTransform> TouchTransform::make(const TouchTransformDesc& desc) {
  if (desc.x.maximum <= desc.x.minimum || desc.y.maximum <= desc.y.minimum)
    return Error{ErrorCode::invalid_argument,
                 "touch range is empty: x " + std::to_string(desc.x.minimum) + ".." + std::to_string(desc.x.maximum) +
                     ", y " + std::to_string(desc.y.minimum) + ".." + std::to_string(desc.y.maximum)};
  if (desc.logical_width <= 0 || desc.logical_height <= 0)
    return Error{ErrorCode::invalid_argument, "touch transform needs the display's logical size"};
  for (double c : desc.calibration)
    if (!std::isfinite(c))
      return Error{ErrorCode::invalid_argument, "touch calibration has a number that is not finite"};
  return TouchTransform(desc);
}

TouchPoint TouchTransform::map(std::int32_t raw_x, std::int32_t raw_y) const {
  const double u = normalised(raw_x, desc_.x), v = normalised(raw_y, desc_.y);
  const auto& m = desc_.calibration;
  const double cu = m[0] * u + m[1] * v + m[2];
  const double cv = m[3] * u + m[4] * v + m[5];
  const Rotation rotation = desc_.follows_rotation ? desc_.rotation : Rotation::none;
  const std::int32_t w = desc_.logical_width, h = desc_.logical_height;
  // The scan-out image is the logical one turned: its sides swap for 90 and 270.
  const double panel_w = turned(rotation) ? h : w, panel_h = turned(rotation) ? w : h;
  const PixelPoint panel{float(std::clamp(cu, 0.0, 1.0) * panel_w), float(std::clamp(cv, 0.0, 1.0) * panel_h)};
  const PixelPoint logical = logical_point(rotation, w, h, panel);
  return {to_subpixels(logical.x, w), to_subpixels(logical.y, h)};
}

}  // namespace facet::input
