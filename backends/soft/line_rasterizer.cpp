#include "backends/soft/line_rasterizer.h"

#include <algorithm>
#include <optional>

#include "backends/soft/fragment.h"
#include "backends/soft/int_div.h"
#include "runtime/backend/pixel_codec.h"

namespace facet::soft {
namespace {

constexpr std::int64_t half_pixel = subpixel_one / 2;
constexpr int t_bits = 28;  // t along the segment is unsigned 0.28, as the triangles' barycentrics
constexpr std::int64_t t_one = std::int64_t(1) << t_bits;

// A pixel as (major, minor) indices: (column, row) for x-major, (row, column) for y-major.
struct PixelIndex {
  std::int64_t major, minor;
  friend bool operator==(const PixelIndex&, const PixelIndex&) = default;
};

// The pixel whose open diamond holds the sub-pixel point (a, b), if any. The
// diamond lies inside the pixel's square, so only the pixel containing the point
// can hold it.
std::optional<PixelIndex> diamond_of(std::int64_t a, std::int64_t b) {
  const PixelIndex p{floor_div(a, subpixel_one), floor_div(b, subpixel_one)};
  const std::int64_t da = a - (p.major * subpixel_one + half_pixel);
  const std::int64_t db = b - (p.minor * subpixel_one + half_pixel);
  if ((da < 0 ? -da : da) + (db < 0 ? -db : db) < half_pixel) return p;
  return std::nullopt;
}

// The segment in (major, minor) sub-pixel coordinates, and the range of major
// pixel indices the walk visits, first to last inclusive, in steps of `step`.
struct LineWalk {
  bool steep = false;  // major axis is y
  std::int64_t s_major = 0, s_minor = 0, d_major = 0, d_minor = 0;
  std::int64_t step = 1, first = 0, last = 0;
  std::optional<PixelIndex> end_diamond;
};

LineWalk make_walk(const ScreenVertex& s, const ScreenVertex& e) {
  LineWalk w;
  const std::int64_t dx = std::int64_t(e.x) - s.x, dy = std::int64_t(e.y) - s.y;
  w.steep = (dy < 0 ? -dy : dy) > (dx < 0 ? -dx : dx);
  w.s_major = w.steep ? s.y : s.x;
  w.s_minor = w.steep ? s.x : s.y;
  w.d_major = w.steep ? dy : dx;
  w.d_minor = w.steep ? dx : dy;
  const std::int64_t e_major = w.s_major + w.d_major, e_minor = w.s_minor + w.d_minor;
  w.step = w.d_major > 0 ? 1 : -1;
  // Centre lines 16c + 8 in [S, E) going forwards, in (E, S] going backwards.
  if (w.step > 0) {
    w.first = ceil_div(w.s_major - half_pixel, subpixel_one);
    w.last = ceil_div(e_major - half_pixel, subpixel_one) - 1;
  } else {
    w.first = floor_div(w.s_major - half_pixel, subpixel_one);
    w.last = floor_div(e_major - half_pixel, subpixel_one) + 1;
  }
  const std::optional<PixelIndex> start = diamond_of(w.s_major, w.s_minor);
  if (start && start->major == w.first - w.step) w.first -= w.step;
  w.end_diamond = diamond_of(e_major, e_minor);
  return w;
}

// Narrows the walk to the major indices inside [lo, hi]; false when none is left.
bool clip_walk(LineWalk& w, std::int64_t lo, std::int64_t hi) {
  if (w.step > 0) {
    w.first = std::max(w.first, lo);
    w.last = std::min(w.last, hi);
    return w.first <= w.last;
  }
  w.first = std::min(w.first, hi);
  w.last = std::max(w.last, lo);
  return w.first >= w.last;
}

// t of the pixel at major index c: its centre line's position from S, 0.28.
std::int64_t line_parameter(const LineWalk& w, std::int64_t c) {
  const std::int64_t along = (c * subpixel_one + half_pixel - w.s_major) * w.step;
  const std::int64_t length = w.d_major * w.step;
  return std::clamp<std::int64_t>((along << t_bits) / length, 0, t_one);
}

// Perspective correction of t: t' = t q1 / ((1 - t) q0 + t q1), as the triangle
// rasterizer does for barycentrics.
std::int64_t perspective_parameter(const SnappedVertex& a, const SnappedVertex& b, std::int64_t t) {
  if (a.q == b.q) return t;
  const std::int64_t l0 = (t_one - t) * a.q;
  const std::int64_t l1 = t * b.q;
  const std::int64_t sum = (l0 + l1) >> 12;
  return sum == 0 ? t : (l1 << 16) / sum;
}

std::int64_t lerp(std::int64_t a, std::int64_t b, std::int64_t t) { return a + (((b - a) * t) >> t_bits); }

template <class Codec, class Depth>
std::uint64_t walk_line(const SnappedVertex& from, const SnappedVertex& to, LineWalk w, const RasterState& state,
                        const RasterTarget& target) {
  const Rect& b = target.bounds;
  const std::int64_t minor_lo = w.steep ? b.x : b.y;
  const std::int64_t minor_hi = minor_lo + (w.steep ? b.width : b.height) - 1;
  // The minor coordinate at the first centre line, floor(num / den), kept as a
  // quotient and an error term 0 <= err < den; each step adds 16 dy / dx exactly.
  const std::int64_t den = subpixel_one * w.d_major * w.step;
  const std::int64_t num =
      w.s_minor * w.d_major * w.step + (w.first * subpixel_one + half_pixel - w.s_major) * w.step * w.d_minor;
  std::int64_t minor = floor_div(num, den);
  std::int64_t err = num - minor * den;
  const std::int64_t inc = subpixel_one * w.d_minor;  // |inc| <= den: the slope is at most 1
  std::uint64_t written = 0;
  for (std::int64_t c = w.first;; c += w.step) {
    const PixelIndex pixel{c, minor};
    if (minor >= minor_lo && minor <= minor_hi && pixel != w.end_diamond) {
      const std::int64_t t = line_parameter(w, c);
      const auto z = std::uint32_t(lerp(from.screen.z, to.screen.z, t));
      const auto shade = [&] {
        const std::int64_t tp = perspective_parameter(from, to, t);
        std::int64_t varyings[max_varyings];
        for (int i = 0; i < vertex_lit_varyings; ++i)
          varyings[i] = lerp(from.screen.varyings[i], to.screen.varyings[i], tp);
        return fragment_color(state, varyings);
      };
      const std::int32_t px = std::int32_t(w.steep ? minor : c), py = std::int32_t(w.steep ? c : minor);
      written += write_fragment<Codec, Depth>(state, target, px, py, z, shade);
    }
    if (c == w.last) break;
    err += inc;
    if (err >= den) {
      err -= den;
      ++minor;
    } else if (err < 0) {
      err += den;
      --minor;
    }
  }
  return written;
}

}  // namespace

std::uint64_t rasterize_line(const SnappedVertex& from, const SnappedVertex& to, const RasterState& state,
                             const RasterTarget& target) {
  LineWalk w = make_walk(from.screen, to.screen);
  if (w.d_major == 0) return 0;  // both ends on one sub-pixel: no diamond is left
  const Rect& b = target.bounds;
  const std::int64_t lo = w.steep ? b.y : b.x;
  const std::int64_t hi = lo + (w.steep ? b.height : b.width) - 1;
  if (!clip_walk(w, lo, hi)) return 0;
  return pixel_codec::with_pixel_codec(target.format, [&](auto codec) {
    using Codec = decltype(codec);
    return target.depth_format == DepthFormat::d16 ? walk_line<Codec, std::uint16_t>(from, to, w, state, target)
                                                   : walk_line<Codec, std::uint32_t>(from, to, w, state, target);
  });
}

}  // namespace facet::soft
