#include "backends/soft/clipper.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace facet::soft {
namespace {

// Signed distance-like value of p to a plane: inside where >= 0.
real plane_distance(const rvec4& p, std::uint8_t plane, real guard) {
  switch (plane) {
    case clip_near: return p.z + p.w;
    case clip_far: return p.w - p.z;
    case clip_left: return p.x + guard * p.w;
    case clip_right: return guard * p.w - p.x;
    case clip_bottom: return p.y + guard * p.w;
    default: return guard * p.w - p.y;  // clip_top
  }
}

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, real t) {
  ClipVertex r;
  r.position = a.position + (b.position - a.position) * t;
  for (int i = 0; i < max_varyings; ++i) r.varyings[i] = a.varyings[i] + (b.varyings[i] - a.varyings[i]) * t;
  return r;
}

// The crossing point of edge (a, b), always computed from the inside vertex
// towards the outside one, so the two triangles sharing an edge get the same
// point and stay watertight.
ClipVertex intersect(const ClipVertex& inside, real d_inside, const ClipVertex& outside, real d_outside) {
  const real t = d_inside / (d_inside - d_outside);
  return lerp(inside, outside, t);
}

// One Sutherland-Hodgman pass against one plane.
int clip_against(std::uint8_t plane, real guard, const ClipVertex* in, int count, ClipVertex* out) {
  int n = 0;
  for (int i = 0; i < count; ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % count];
    const real da = plane_distance(a.position, plane, guard);
    const real db = plane_distance(b.position, plane, guard);
    const bool a_in = da >= real(0);
    const bool b_in = db >= real(0);
    if (a_in) out[n++] = a;
    if (a_in != b_in) out[n++] = a_in ? intersect(a, da, b, db) : intersect(b, db, a, da);
  }
  return n;
}

}  // namespace

// Once per vertex: plane_distance's six expressions, straight, with guard * w
// formed once (the same value each time) instead of a switch per plane.
std::uint8_t clip_outcode(const rvec4& p, real guard) {
#if !FACET_FIXED_POINT
  const auto bounded = [](float v) { return std::fabs(v) <= max_clip_coordinate; };  // false for NaN
  if (!(bounded(p.x) && bounded(p.y) && bounded(p.z) && bounded(p.w))) return 0x7F;  // clip_invalid and every plane bit
#endif
  const real gw = guard * p.w;
  const auto outside = [](real distance, ClipPlaneBit plane) { return distance < real(0) ? int(plane) : 0; };
  return std::uint8_t(outside(p.z + p.w, clip_near) | outside(p.w - p.z, clip_far) | outside(p.x + gw, clip_left) |
                      outside(gw - p.x, clip_right) | outside(p.y + gw, clip_bottom) | outside(gw - p.y, clip_top));
}

int clip_triangle(const ClipVertex* const in[3], const std::uint8_t outcodes[3], real guard,
                  ClipVertex out[max_clip_vertices]) {
  if ((outcodes[0] | outcodes[1] | outcodes[2]) & clip_invalid) return 0;
  ClipVertex scratch[max_clip_vertices];
  ClipVertex* src = out;
  ClipVertex* dst = scratch;
  for (int i = 0; i < 3; ++i) src[i] = *in[i];
  int count = 3;
  const std::uint8_t crossed = outcodes[0] | outcodes[1] | outcodes[2];
  for (std::uint8_t plane = clip_near; plane <= clip_top && count >= 3; plane = std::uint8_t(plane << 1)) {
    if (!(crossed & plane)) continue;
    count = clip_against(plane, guard, src, count, dst);
    std::swap(src, dst);
  }
  if (count < 3) return 0;
  if (src != out)
    for (int i = 0; i < count; ++i) out[i] = src[i];
  return count;
}

bool clip_segment(const ClipVertex& a, const ClipVertex& b, const std::uint8_t outcodes[2], real guard,
                  ClipVertex out[2]) {
  // The part of a + t (b - a) inside every plane is t in [t_in, t_out].
  const std::uint8_t crossed = outcodes[0] | outcodes[1];
  if (crossed & clip_invalid) return false;
  real t_in = real(0), t_out = real(1);
  for (std::uint8_t plane = clip_near; plane <= clip_top; plane = std::uint8_t(plane << 1)) {
    if (!(crossed & plane)) continue;
    const real da = plane_distance(a.position, plane, guard);
    const real db = plane_distance(b.position, plane, guard);
    if (da < real(0) && db < real(0)) return false;
    if (da < real(0)) t_in = std::max(t_in, da / (da - db));
    if (db < real(0)) t_out = std::min(t_out, da / (da - db));
  }
  if (!(t_in < t_out)) return false;
  out[0] = outcodes[0] ? lerp(a, b, t_in) : a;
  out[1] = outcodes[1] ? lerp(a, b, t_out) : b;
  return true;
}

}  // namespace facet::soft
