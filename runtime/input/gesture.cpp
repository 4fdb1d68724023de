#include "runtime/input/gesture.h"

#include <string>

namespace facet::input {
namespace {

// Bounds on what a description may hold, so that the products below fit in 64 bits.
constexpr std::int32_t max_um = 10'000'000;  // 10 m (a speed's 10 m/s)
constexpr std::int32_t max_px = 1'000'000;
constexpr std::int32_t max_mm = 100'000;
constexpr std::int64_t max_ns = 60'000'000'000;

Error bad_field(const char* field, const std::string& what) {
  return Error{ErrorCode::invalid_argument, std::string("gesture ") + field + ": " + what};
}

bool mm_sides_swap(Rotation rotation) { return rotation == Rotation::cw90 || rotation == Rotation::cw270; }

// Micrometres to Q24.8 logical pixels, the mean of the two axes' pixels a
// millimetre: um x 256 x (w / w_mm + h / h_mm) / 2 / 1000.
std::int64_t um_to_subpixels(std::int64_t um, const GesturePanel& panel) {
  const std::int64_t w_mm = mm_sides_swap(panel.rotation) ? panel.height_mm : panel.width_mm;
  const std::int64_t h_mm = mm_sides_swap(panel.rotation) ? panel.width_mm : panel.height_mm;
  const std::int64_t numerator = um * touch_subpixels * (panel.logical_width * h_mm + panel.logical_height * w_mm);
  return numerator / (2 * 1000 * w_mm * h_mm);
}

Result<std::int64_t> resolved_distance(const char* field, GestureDistance d, const GestureDesc& desc,
                                       bool millimetres) {
  if (d.um < 0 || d.um > max_um) return bad_field(field, "micrometres outside 0.." + std::to_string(max_um));
  if (d.px < 0 || d.px > max_px) return bad_field(field, "pixels outside 0.." + std::to_string(max_px));
  return millimetres ? um_to_subpixels(d.um, desc.panel) : std::int64_t(d.px) * touch_subpixels;
}

Status check_time(const char* field, std::int64_t ns) {
  if (ns < 0 || ns > max_ns) return bad_field(field, "nanoseconds outside 0..60 s");
  return {};
}

Result<bool> panel_in_millimetres(const GesturePanel& panel) {
  if (panel.width_mm < 0 || panel.height_mm < 0 || panel.width_mm > max_mm || panel.height_mm > max_mm)
    return bad_field("panel", "millimetres outside 0.." + std::to_string(max_mm));
  if (panel.width_mm == 0 || panel.height_mm == 0) return false;
  if (panel.logical_width <= 0 || panel.logical_height <= 0 || panel.logical_width > max_px ||
      panel.logical_height > max_px)
    return bad_field("panel", "a size in millimetres needs the logical size in pixels");
  return true;
}

}  // namespace

const char* gesture_kind_name(GestureKind kind) {
  switch (kind) {
    case GestureKind::tap: return "tap";
    case GestureKind::double_tap: return "double_tap";
    case GestureKind::long_press: return "long_press";
    case GestureKind::drag: return "drag";
    case GestureKind::swipe: return "swipe";
    case GestureKind::pinch: return "pinch";
    case GestureKind::rotate: return "rotate";
  }
  return "unknown";
}

const char* gesture_phase_name(GesturePhase phase) {
  switch (phase) {
    case GesturePhase::began: return "began";
    case GesturePhase::changed: return "changed";
    case GesturePhase::ended: return "ended";
    case GesturePhase::cancelled: return "cancelled";
  }
  return "unknown";
}

const char* swipe_direction_name(SwipeDirection direction) {
  switch (direction) {
    case SwipeDirection::none: return "none";
    case SwipeDirection::left: return "left";
    case SwipeDirection::right: return "right";
    case SwipeDirection::up: return "up";
    case SwipeDirection::down: return "down";
  }
  return "unknown";
}

Result<GestureThresholds> resolve_gesture_thresholds(const GestureDesc& desc) {
  const Result<bool> mm = panel_in_millimetres(desc.panel);
  if (!mm) return mm.error();
  GestureThresholds t;
  t.millimetres = *mm;
  struct Field {
    const char* name;
    GestureDistance given;
    std::int64_t* into;
  };
  const Field fields[] = {{"tap_slop", desc.tap_slop, &t.tap_slop},
                          {"double_tap_slop", desc.double_tap_slop, &t.double_tap_slop},
                          {"drag_slop", desc.drag_slop, &t.drag_slop},
                          {"swipe_min_distance", desc.swipe_min_distance, &t.swipe_min_distance},
                          {"swipe_min_speed", desc.swipe_min_speed, &t.swipe_min_speed},
                          {"pinch_slop", desc.pinch_slop, &t.pinch_slop}};
  for (const Field& field : fields) {
    const Result<std::int64_t> d = resolved_distance(field.name, field.given, desc, t.millimetres);
    if (!d) return d.error();
    *field.into = *d;
  }
  if (desc.rotate_slop_millidegrees < 0 || desc.rotate_slop_millidegrees > millidegrees_per_turn / 2)
    return bad_field("rotate_slop_millidegrees", "outside 0..180000");
  t.rotate_slop_millidegrees = desc.rotate_slop_millidegrees;
  for (auto [name, ns] : {std::pair{"long_press_ns", desc.long_press_ns},
                          std::pair{"double_tap_ns", desc.double_tap_ns}, std::pair{"swipe_max_ns", desc.swipe_max_ns}})
    if (Status s = check_time(name, ns); !s) return s.error();
  t.long_press_ns = desc.long_press_ns;
  t.double_tap_ns = desc.double_tap_ns;
  t.swipe_max_ns = desc.swipe_max_ns;
  return t;
}

}  // namespace facet::input
