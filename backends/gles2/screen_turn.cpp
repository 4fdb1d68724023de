#include "backends/gles2/screen_turn.h"

namespace facet::gles2 {
namespace {

bool swaps_axes(Rotation rotation) { return rotation == Rotation::cw90 || rotation == Rotation::cw270; }

// The screen's normalized device coordinates (y up) of logical ones, as
// (x, y) -> (a x + b y, c x + d y): from rotation.h's pixel map, with both
// sides' NDC centred on their images.
struct Turn2 {
  float a, b, c, d;
};

Turn2 ndc_turn(Rotation rotation) {
  switch (rotation) {
    case Rotation::none: return {1, 0, 0, 1};
    case Rotation::cw90: return {0, 1, -1, 0};
    case Rotation::cw180: return {-1, 0, 0, -1};
    case Rotation::cw270: return {0, -1, 1, 0};
  }
  return {1, 0, 0, 1};
}

}  // namespace

glm::mat4 clip_turn(bool on_screen, Rotation rotation) {
  glm::mat4 m(1.0f);
  if (!on_screen) return m;
  // The shader negates y after this matrix: negate the turn's y row first.
  const Turn2 t = ndc_turn(rotation);
  m[0][0] = t.a;
  m[1][0] = t.b;
  m[0][1] = -t.c;
  m[1][1] = -t.d;
  return m;
}

std::int32_t screen_width(Rotation rotation, std::int32_t width, std::int32_t height) {
  return swaps_axes(rotation) ? height : width;
}

std::int32_t screen_height(Rotation rotation, std::int32_t width, std::int32_t height) {
  return swaps_axes(rotation) ? width : height;
}

Rect turned_rect(Rotation rotation, std::int32_t width, std::int32_t height, const Rect& r) {
  switch (rotation) {
    case Rotation::none: return r;
    case Rotation::cw90: return {height - r.y - r.height, r.x, r.height, r.width};
    case Rotation::cw180: return {width - r.x - r.width, height - r.y - r.height, r.width, r.height};
    case Rotation::cw270: return {r.y, width - r.x - r.width, r.height, r.width};
  }
  return r;
}

Rect window_rect(Rotation rotation, std::int32_t width, std::int32_t height, const Rect& r) {
  const Rect t = turned_rect(rotation, width, height, r);
  return {t.x, screen_height(rotation, width, height) - t.y - t.height, t.width, t.height};
}

}  // namespace facet::gles2
