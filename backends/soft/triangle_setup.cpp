#include "backends/soft/triangle_setup.h"

#include <algorithm>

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

// Smallest pixel index p with 16 p + 8 >= lo (sub-pixel lo), and largest with <= hi.
std::int32_t first_pixel_at_or_after(std::int64_t lo) {
  const std::int64_t n = lo - subpixel_one / 2;
  return std::int32_t(n >= 0 ? (n + subpixel_one - 1) / subpixel_one : -((-n) / subpixel_one));
}
std::int32_t last_pixel_at_or_before(std::int64_t hi) {
  const std::int64_t n = hi - subpixel_one / 2;
  return std::int32_t(n >= 0 ? n / subpixel_one : -((-n + subpixel_one - 1) / subpixel_one));
}

}  // namespace

bool setup_triangle(const SnappedVertex& v0, const SnappedVertex& v1, const SnappedVertex& v2, CullMode cull,
                    TriangleSetup& out) {
  const ScreenVertex& s0 = v0.screen;
  const ScreenVertex& s1 = v1.screen;
  const ScreenVertex& s2 = v2.screen;
  const std::int64_t area2 =
      (std::int64_t(s1.x) - s0.x) * (std::int64_t(s2.y) - s0.y) - (std::int64_t(s2.x) - s0.x) * (std::int64_t(s1.y) - s0.y);
  if (area2 == 0) return false;
  // Counter-clockwise in NDC (y up) is a negative area in image coordinates (y down).
  const bool front = area2 < 0;
  if ((cull == CullMode::back && !front) || (cull == CullMode::front && front)) return false;

  // From here on every triangle has a positive area: edge functions are positive inside.
  const bool swap = area2 < 0;
  out.v[0] = v0;
  out.v[1] = swap ? v2 : v1;
  out.v[2] = swap ? v1 : v2;
  out.area2 = swap ? -area2 : area2;
  for (int i = 0; i < 3; ++i) out.edge[i] = make_edge(out.v[(i + 1) % 3].screen, out.v[(i + 2) % 3].screen);
  out.inv_area = (std::uint64_t(1) << (barycentric_bits + 32)) / std::uint64_t(out.area2);
  out.perspective = !(v0.q == v1.q && v1.q == v2.q);

  const std::int32_t xs[3] = {s0.x, s1.x, s2.x};
  const std::int32_t ys[3] = {s0.y, s1.y, s2.y};
  out.min_x = first_pixel_at_or_after(*std::min_element(xs, xs + 3));
  out.max_x = last_pixel_at_or_before(*std::max_element(xs, xs + 3));
  out.min_y = first_pixel_at_or_after(*std::min_element(ys, ys + 3));
  out.max_y = last_pixel_at_or_before(*std::max_element(ys, ys + 3));
  return out.min_x <= out.max_x && out.min_y <= out.max_y;
}

}  // namespace facet::soft
