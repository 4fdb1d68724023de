#include "backends/soft/span_rasterizer.h"

#include <algorithm>
#include <climits>
#include <utility>

#include "backends/soft/edge_stepper.h"
#include "backends/soft/fragment.h"
#include "backends/soft/int_div.h"
#include "backends/soft/pixel_lighting.h"
#include "backends/soft/span_interpolation.h"
#include "backends/soft/span_shaders.h"
#include "backends/soft/texture_lod.h"
#include "runtime/backend/pixel_codec.h"

namespace facet::soft {
namespace {

// The rows a triangle covers and each row's span, exactly as the edge functions
// decide it. With X = 16 px + 8 and Y = 16 py + 8, pixel (px, py) is inside an
// edge when E(X, Y) - bias >= 0 (bias 1 off a top-left edge), that is when
// 16 a px + k >= 0 with k = 8 a + b Y + c - bias. For a > 0 (a left edge) that is
// px >= -floor(k / 16a); for a < 0 (a right edge), px <= floor(k / -16a); k grows
// by 16 b a row, so each bound is a FloorStepper. A horizontal edge (a == 0)
// bounds the rows instead, the same way in y.
//
// A triangle has one or two left edges and one or two right ones. Of two on one
// side, the upper one binds on every row down to their shared vertex and the
// lower one below it (the triangle is convex, and each bound is monotonic in its
// edge's x at the row, so the bound of the binding edge is the larger, or
// smaller, of the two bounds): a row steps only one edge per side, and the lower
// edge takes over on the first row whose centre is below the shared vertex.
class RowWalker {
 public:
  RowWalker(const TriangleSetup& t, const Rect& bounds) {
    y0_ = std::max(t.min_y, bounds.y);
    y1_ = std::min(t.max_y, bounds.y + bounds.height - 1);
    x0_ = std::max(t.min_x, bounds.x);
    x1_ = std::min(t.max_x, bounds.x + bounds.width - 1);
    for (const EdgeFunction& e : t.edge) {
      if (e.a == 0) limit_rows(e.b, subpixel_one / 2 * e.b + e.c - bias_of(e));
    }
    int left[2] = {}, right[2] = {}, lefts = 0, rights = 0;
    for (int i = 0; i < 3; ++i) {
      if (t.edge[i].a > 0) left[lefts++] = i;
      if (t.edge[i].a < 0) right[rights++] = i;
    }
    if (lefts == 2) {
      order_by_height(t, left);
      second_ = left[1], second_left_ = true;
    }
    if (rights == 2) {
      order_by_height(t, right);
      second_ = right[1], second_left_ = false;
    }
    left_ = stepper(t.edge[left[0]], y0_);
    right_ = stepper(t.edge[right[0]], y0_);
    if (second_ >= 0) {
      // The first row with 16 py + 8 > y of the shared vertex (the upper edge's lower end).
      const std::int64_t shared_y = lower_end_y(t, second_left_ ? left[0] : right[0]);
      switch_row_ = std::int32_t(
          std::clamp<std::int64_t>(((shared_y - subpixel_one / 2) >> subpixel_bits) + 1, y0_, std::int64_t(y1_) + 1));
    }
  }

  std::int32_t first_row() const { return y0_; }
  std::int32_t last_row() const { return y1_; }

  // Row py's span [x0, x1] (empty when x0 > x1), for py = first_row(), first_row() + 1, ...
  void next_span(const TriangleSetup& t, std::int32_t py, std::int32_t& x0, std::int32_t& x1) {
    if (py == switch_row_) (second_left_ ? left_ : right_) = stepper(t.edge[second_], py);
    const std::int64_t lo = std::max<std::int64_t>(x0_, -left_.value());
    const std::int64_t hi = std::min<std::int64_t>(x1_, right_.value());
    left_.step();
    right_.step();
    // Within [x0_, x1_] whenever lo <= hi, so the narrowing is exact.
    x0 = lo <= hi ? std::int32_t(lo) : 1;
    x1 = lo <= hi ? std::int32_t(hi) : 0;
  }

 private:
  static std::int64_t bias_of(const EdgeFunction& e) { return e.top_left ? 0 : 1; }

  // The bound of edge e from row py on.
  static FloorStepper stepper(const EdgeFunction& e, std::int32_t py) {
    const std::int64_t row_y = std::int64_t(py) * subpixel_one + subpixel_one / 2;
    const std::int64_t k = e.a * (subpixel_one / 2) + e.b * row_y + e.c - bias_of(e);
    return FloorStepper(k, e.b * subpixel_one, e.a > 0 ? e.a * subpixel_one : -e.a * subpixel_one);
  }

  // The larger y of edge i's ends (edge i joins v[i + 1] and v[i + 2], mod 3,
  // looked up rather than divided).
  static std::int64_t lower_end_y(const TriangleSetup& t, int i) {
    static constexpr int next[3] = {1, 2, 0}, after_next[3] = {2, 0, 1};
    return std::max(t.v[next[i]].screen.y, t.v[after_next[i]].screen.y);
  }

  // Two edges of one side, the upper first.
  static void order_by_height(const TriangleSetup& t, int edges[2]) {
    if (lower_end_y(t, edges[1]) < lower_end_y(t, edges[0])) std::swap(edges[0], edges[1]);
  }

  // Rows py with 16 b py + k >= 0 (b != 0).
  void limit_rows(std::int64_t b, std::int64_t k) {
    const std::int64_t f = floor_div(k, b > 0 ? b * subpixel_one : -b * subpixel_one);
    if (b > 0) y0_ = std::int32_t(std::clamp<std::int64_t>(-f, y0_, std::int64_t(y1_) + 1));
    if (b < 0) y1_ = std::int32_t(std::clamp<std::int64_t>(f, std::int64_t(y0_) - 1, y1_));
  }

  std::int32_t y0_, y1_, x0_, x1_;
  FloorStepper left_, right_;
  int second_ = -1;  // the lower edge of the side with two, if any
  bool second_left_ = false;
  std::int32_t switch_row_ = INT32_MIN;  // the row it takes over on (never, without one)
};

// The varying groups a draw's fragments read (fragment.h's fragment_color, and
// pixel_lighting.h's light_pixel for a draw lit per pixel).
std::uint32_t varying_groups(const RasterState& state) {
  return (state.flat ? 0u : std::uint32_t(varyings_color | varyings_alpha)) |
         (state.texture ? std::uint32_t(varyings_texcoord) : 0u) |
         (state.lighting ? std::uint32_t(varyings_lighting) : 0u);
}

// How a span tests depth: the default material's `less` with depth writes,
// specialised because it is nearly every draw; scanline mode's shading pass,
// which tests the polygon id instead (VisibilityPass::shade); anything else, or
// no depth test.
enum class DepthMode { less_write, id_equal, general };

// The depth test and write of an opaque fragment; true when it is to be
// coloured. With id_equal, `depth` points into the id buffer.
template <DepthMode Mode, bool Clamp, class Depth>
[[gnu::always_inline]] inline bool depth_passes(const RasterState& state, Depth* depth, const SpanCursor& at,
                                                std::uint32_t id) {
  if constexpr (Mode == DepthMode::id_equal) return *depth == id;
  if constexpr (Mode == DepthMode::less_write) {
    const Depth z = stored_depth<Depth>(at.depth<Clamp>());
    if (!(z < *depth)) return false;
    *depth = z;
    return true;
  }
  return !depth || depth_pass(state, depth, at.depth<Clamp>());
}

// One span, compiled per pixel format (Codec), depth format (Depth), depth test
// (Mode), whether the draw blends or tests alpha (fragment.h's blends()) and
// how its fragments are coloured (span_shaders.h): the innermost loop of the
// renderer, with no per-pixel switch on any of them. An opaque draw tests depth
// before any colour work, so a hidden pixel costs a depth step and compare;
// only a visible one computes its weights and varyings.
template <class Codec, class Depth, DepthMode Mode, bool Blended, class Shader>
[[gnu::always_inline]] inline std::uint64_t rasterize_span(const TriangleSetup& t, const TriangleInterpolants& ip,
                                                           const RasterState& state, const RasterTarget& target,
                                                           std::int32_t py, std::int32_t x0, std::int32_t x1,
                                                           const Shader& shader) {
  constexpr bool clamp = Shader::clamps_depth;
  const std::int64_t x = std::int64_t(x0) * subpixel_one + subpixel_one / 2;
  const std::int64_t y = std::int64_t(py) * subpixel_one + subpixel_one / 2;
  std::int64_t e1 = t.edge[1].at(x, y), e2 = t.edge[2].at(x, y);
  std::int64_t z = SpanCursor::start_depth(t, ip, e1, e2);
  const std::int32_t sy = py - target.origin_y;
  // less_write always has a depth buffer and id_equal an id buffer
  // (choose_loop), so their pointer is set and steps unconditionally.
  constexpr bool has_depth = Mode != DepthMode::general;
  std::uint8_t* const plane = Mode == DepthMode::id_equal ? target.ids : target.depth;
  const std::int32_t plane_stride = Mode == DepthMode::id_equal ? target.ids_stride : target.depth_stride;
  Depth* depth = has_depth || (target.depth && state.depth_test)
                     ? reinterpret_cast<Depth*>(plane + std::int64_t(sy) * plane_stride) + (x0 - target.origin_x)
                     : nullptr;
  std::int32_t px = x0;
  if constexpr (Mode == DepthMode::less_write && !Blended) {
    // The hidden pixels before the first visible one cost a depth step and
    // compare each and nothing else: a span drawn behind what is already there
    // (a closed mesh's far side, drawn after its near side) ends here. The
    // cursor then starts at the first visible pixel, where the edge functions
    // are a whole number of steps on and the depth is the stepped one.
    while (!(stored_depth<Depth>(SpanCursor::depth_of<clamp>(z)) < *depth)) {
      if (px == x1) return 0;
      ++px, ++depth, z += ip.z_step;
    }
    const std::int64_t dx = std::int64_t(px - x0) * subpixel_one;
    e1 += t.edge[1].a * dx;
    e2 += t.edge[2].a * dx;
  }
  SpanCursor at(t, ip, e1, e2, z);
  std::uint8_t* color =
      target.color + std::int64_t(sy) * target.color_stride + std::int64_t(px - target.origin_x) * Codec::bytes;
  std::uint64_t written = 0;
  for (; px <= x1; ++px, at.step(ip), color += Codec::bytes, depth += has_depth || depth ? 1 : 0) {
    if constexpr (Blended) {
      const std::uint32_t z = depth ? at.depth<clamp>() : 0;
      written += write_blended_fragment<Codec>(state, target, px, py, color, depth, z, [&] { return shader(ip, at); });
    } else {
      if (!depth_passes<Mode, clamp>(state, depth, at, t.id)) continue;
      Rgba8 c = shader(ip, at);
      if constexpr (Codec::bytes == 2) {
        if (target.dither) c = pixel_codec::dither_565(c, px, py);  // only 565 targets dither
      }
      Codec::encode(c, color);
      ++written;
    }
  }
  return written;
}

template <class Codec, class Depth, DepthMode Mode, bool Blended, class Shader>
[[gnu::flatten]] std::uint64_t rasterize_rows(const TriangleSetup& t, const TriangleInterpolants& ip,
                                              const RasterState& state, const RasterTarget& target,
                                              const Shader& shader) {
  RowWalker rows(t, target.bounds);
  std::uint64_t written = 0;
  for (std::int32_t py = rows.first_row(); py <= rows.last_row(); ++py) {
    std::int32_t x0 = 0, x1 = 0;
    rows.next_span(t, py, x0, x1);
    if (x0 <= x1) written += rasterize_span<Codec, Depth, Mode, Blended>(t, ip, state, target, py, x0, x1, shader);
  }
  return written;
}

// The general shader, for any draw: its fragments' varyings start from the
// triangle's constant values.
template <class Codec, class Depth, DepthMode Mode, bool Blended>
std::uint64_t rasterize_general(const TriangleSetup& t, const TriangleInterpolants& ip, const RasterState& state,
                                const RasterTarget& target, const RepeatPow2Nearest* fast_texels) {
  std::int64_t varyings[max_varyings];
  start_varyings(ip, varyings);
  const GeneralShader<Mode != DepthMode::less_write> shader{state, varyings, fast_texels};
  return rasterize_rows<Codec, Depth, Mode, Blended>(t, ip, state, target, shader);
}

// The default material's opaque `less` draws take a shader written out for
// their kind where the triangle's values need no clamp (span_shaders.h).
template <class Codec, class Depth, DepthMode mode>
std::uint64_t rasterize_opaque(const TriangleSetup& t, const TriangleInterpolants& ip, const RasterState& state,
                               const RasterTarget& target, const RepeatPow2Nearest* fast_texels) {
  constexpr std::uint32_t gouraud = varyings_color | varyings_alpha, textured = gouraud | varyings_texcoord;
  const bool constant_alpha = !(ip.varying_groups & varyings_alpha);
  if (!ip.groups && in_range<false>(t))
    return rasterize_rows<Codec, Depth, mode, false>(t, ip, state, target, FlatShader{state.flat_color});
  if (ip.groups == gouraud && constant_alpha && in_range<true>(t)) {
    if (!ip.varying_groups) {
      const Rgba8 c =
          encode_srgb(linear_color(ip.base[varying_r], ip.base[varying_g], ip.base[varying_b], ip.base[varying_a]));
      return rasterize_rows<Codec, Depth, mode, false>(t, ip, state, target, FlatShader{c});
    }
    return rasterize_rows<Codec, Depth, mode, false>(t, ip, state, target, GouraudShader(ip));
  }
  if (ip.groups == textured && fast_texels && constant_alpha && in_range<true>(t))
    return rasterize_rows<Codec, Depth, mode, false>(t, ip, state, target,
                                                     TexturedShader(ip, *fast_texels, *state.texture));
  return rasterize_general<Codec, Depth, mode, false>(t, ip, state, target, fast_texels);
}

// Scanline mode's visibility pass (book 4.2.4, listing 4.3): each covered
// pixel's depth tested and written exactly as a drawing pass would, and the
// triangle's id written with it; no colour. Less or, with LessEqual, lequal.
template <class Depth, bool LessEqual>
std::uint64_t resolve_visibility(const TriangleSetup& t, const TriangleInterpolants& ip, const RasterState&,
                                 const RasterTarget& target, const RepeatPow2Nearest*) {
  RowWalker rows(t, target.bounds);
  for (std::int32_t py = rows.first_row(); py <= rows.last_row(); ++py) {
    std::int32_t x0 = 0, x1 = 0;
    rows.next_span(t, py, x0, x1);
    if (x0 > x1) continue;
    const std::int64_t x = std::int64_t(x0) * subpixel_one + subpixel_one / 2;
    const std::int64_t y = std::int64_t(py) * subpixel_one + subpixel_one / 2;
    std::int64_t z = SpanCursor::start_depth(t, ip, t.edge[1].at(x, y), t.edge[2].at(x, y));
    const std::int32_t sy = py - target.origin_y, sx = x0 - target.origin_x;
    Depth* depth = reinterpret_cast<Depth*>(target.depth + std::int64_t(sy) * target.depth_stride) + sx;
    std::uint32_t* id = reinterpret_cast<std::uint32_t*>(target.ids + std::int64_t(sy) * target.ids_stride) + sx;
    for (std::int32_t px = x0; px <= x1; ++px, ++depth, ++id, z += ip.z_step) {
      const Depth incoming = stored_depth<Depth>(SpanCursor::depth_of<true>(z));
      if (LessEqual ? incoming <= *depth : incoming < *depth) *depth = incoming, *id = t.id;
    }
  }
  return 0;
}

// The span loops a draw takes, for its target's pixel and depth formats.
template <class Codec, class Depth>
TriangleRasterizer::Loop choose_loop(const RasterState& state, const RasterTarget& target) {
  if (state.pass == VisibilityPass::resolve)
    return state.depth_compare == CompareFunc::lequal ? resolve_visibility<Depth, true>
                                                      : resolve_visibility<Depth, false>;
  // Scanline mode's shading takes the general shader only: its cost is in the
  // geometry its bands replay, and written-out shaders would add six loops.
  if (state.pass == VisibilityPass::shade) return rasterize_general<Codec, std::uint32_t, DepthMode::id_equal, false>;
  if (blends(state)) return rasterize_general<Codec, Depth, DepthMode::general, true>;
  const bool less_write = target.depth && state.depth_test && state.depth_write &&
                          state.depth_compare == CompareFunc::less && !state.lighting;
  return less_write ? rasterize_opaque<Codec, Depth, DepthMode::less_write>
                    : rasterize_general<Codec, Depth, DepthMode::general, false>;
}

}  // namespace

TriangleRasterizer::TriangleRasterizer(const RasterState& state, const RasterTarget& target)
    : loop_(pixel_codec::with_pixel_codec(target.format,
                                          [&](auto codec) {
                                            using Codec = decltype(codec);
                                            return target.depth_format == DepthFormat::d16
                                                       ? choose_loop<Codec, std::uint16_t>(state, target)
                                                       : choose_loop<Codec, std::uint32_t>(state, target);
                                          })),
      groups_(state.pass == VisibilityPass::resolve ? 0u : varying_groups(state)),
      fast_(state.texture && RepeatPow2Nearest::applies(*state.texture)),
      fast_texels_(fast_ ? RepeatPow2Nearest(*state.texture) : RepeatPow2Nearest()),
      per_triangle_state_((state.texture && !state.texture->nearest_only) || state.lighting) {}

// A filtered or mipmapped texture is sampled at the triangle's level of detail
// (texture_lod.h: chosen per triangle, not per pixel).
std::uint64_t TriangleRasterizer::operator()(const TriangleSetup& t, const RasterState& state,
                                             const RasterTarget& target) const {
  const TriangleInterpolants ip = setup_interpolants(t, groups_);
  const RepeatPow2Nearest* fast = fast_ ? &fast_texels_ : nullptr;
  if (!per_triangle_state_) return loop_(t, ip, state, target, fast);
  RasterState s = state;
  if (s.texture && !s.texture->nearest_only) s.texture_lod = triangle_lod(*s.texture, t);
  if (s.lighting) s.lighting_back = shows_back(*s.lighting, t.front_facing);
  return loop_(t, ip, s, target, fast);
}

std::uint64_t rasterize_triangle(const TriangleSetup& t, const RasterState& state, const RasterTarget& target) {
  return TriangleRasterizer(state, target)(t, state, target);
}

}  // namespace facet::soft
