#include "backends/soft/triangle_setup.h"

#include <algorithm>
#include <utility>

namespace facet::soft {
namespace {

EdgeFunction make_edge(const ScreenVertex& from, const ScreenVertex& to) {
  EdgeFunction e;
  e.a = std::int64_t(from.y) - to.y;
  e.b = std::int64_t(to.x) - from.x;
  e.c = -(e.a * from.x + e.b * from.y);
  // With a positive area (clockwise as seen with y pointing down), a top edge runs
  // right along the top (a == 0, b > 0) and a left edge runs upwards (a > 0).
  e.top_left = e.a > 0 || (e.a == 0 && e.b > 0);
  return e;
}

}  // namespace

bool setup_triangle(CullMode cull, TriangleSetup& t) {
  const ScreenVertex& s0 = t.v[0].screen;
  const ScreenVertex& s1 = t.v[1].screen;
  const ScreenVertex& s2 = t.v[2].screen;
  const std::int64_t area2 = (std::int64_t(s1.x) - s0.x) * (std::int64_t(s2.y) - s0.y) -
                             (std::int64_t(s2.x) - s0.x) * (std::int64_t(s1.y) - s0.y);
  if (area2 == 0) return false;
  // Counter-clockwise in NDC (y up) is a negative area in image coordinates (y down).
  const bool front = area2 < 0;
  if ((cull == CullMode::back && !front) || (cull == CullMode::front && front)) return false;

  // From here on every triangle has a positive area: edge functions are positive inside.
  if (area2 < 0) std::swap(t.v[1], t.v[2]);
  t.area2 = area2 < 0 ? -area2 : area2;
  // Edge i joins v[i + 1] and v[i + 2] (mod 3).
  t.edge[0] = make_edge(s1, s2);
  t.edge[1] = make_edge(s2, s0);
  t.edge[2] = make_edge(s0, s1);
  t.inv_area = (std::uint64_t(1) << (barycentric_bits + 32)) / std::uint64_t(t.area2);
  t.front_facing = front;

  const std::int32_t xs[3] = {s0.x, s1.x, s2.x};
  const std::int32_t ys[3] = {s0.y, s1.y, s2.y};
  t.min_x = first_pixel_at_or_after(*std::min_element(xs, xs + 3));
  t.max_x = last_pixel_at_or_before(*std::max_element(xs, xs + 3));
  t.min_y = first_pixel_at_or_after(*std::min_element(ys, ys + 3));
  t.max_y = last_pixel_at_or_before(*std::max_element(ys, ys + 3));
  return t.min_x <= t.max_x && t.min_y <= t.max_y;
}

bool setup_triangle(const SnappedVertex& v0, const SnappedVertex& v1, const SnappedVertex& v2, CullMode cull,
                    TriangleSetup& out) {
  out.v[0] = v0;
  out.v[1] = v1;
  out.v[2] = v2;
  return setup_triangle(cull, out);
}

}  // namespace facet::soft
