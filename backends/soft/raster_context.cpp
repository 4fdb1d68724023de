#include "backends/soft/raster_context.h"

#include <algorithm>
#include <bit>
#include <climits>
#include <cstring>

#include "backends/soft/clipper.h"
#include "backends/soft/fragment.h"
#include "backends/soft/line_rasterizer.h"
#include "backends/soft/point_rasterizer.h"
#include "backends/soft/sample_resolve.h"
#include "runtime/backend/validate.h"
#include "runtime/core/check.h"

namespace facet::soft {

static_assert(max_clip_vertices - 2 <= int(ids_per_triangle), "a clipped triangle's fan needs more ids");

namespace {

// A mirroring model matrix turns counter-clockwise fronts clockwise on screen, so
// the side to cull swaps (glTF 2.0, "Transformations").
CullMode culled_faces(CullMode cull, bool mirrored) {
  if (!mirrored || cull == CullMode::none) return cull;
  return cull == CullMode::back ? CullMode::front : CullMode::back;
}

// The alpha test's 8-bit threshold: the least a8 whose float a8 / 255 is not
// below the cutoff, so a fragment is kept exactly when a GPU comparing the
// same 8-bit alpha as a float would keep it (a cutoff of 0.5 keeps 128 and up,
// 0.2f keeps 51, the float it rounds to). Float division is correctly rounded
// on every CPU, so the threshold is too; 0 for a cutoff of 0, 256 above 1.
std::uint16_t alpha_threshold(float cutoff) {
  std::uint16_t a = 0;
  while (a <= 255 && float(a) / 255.0f < cutoff) ++a;
  return a;
}

// Fills count pixels of `bytes` bytes each at row with copies of `pixel`, by
// copying the filled part onto the rest, in pieces of at most 1 KiB: memcpy's
// wide moves, not a store per pixel.
void fill_repeated(std::uint8_t* row, std::int32_t count, const std::uint8_t* pixel, int bytes) {
  constexpr std::size_t piece = 1024;  // a whole number of pixels of every size (2 or 4 bytes)
  const std::size_t total = std::size_t(count) * std::size_t(bytes);
  std::memcpy(row, pixel, std::size_t(bytes));
  for (std::size_t done = std::size_t(bytes); done < total;) {
    const std::size_t n = std::min({done, total - done, piece});
    std::memcpy(row + done, row, n);
    done += n;
  }
}

// Fills `rows` rows of count pixels (at least one of each), the first at
// first_row and each `stride` bytes after the last, with copies of `pixel`: a
// clear of one plane (colour or depth). Only the first row is filled piece by
// piece; the others are copies of it, one memcpy per row (rows never overlap: a
// stride is at least a row).
void fill_rect(std::uint8_t* first_row, std::int64_t stride, std::int32_t rows, std::int32_t count,
               const std::uint8_t* pixel, int bytes) {
  fill_repeated(first_row, count, pixel, bytes);
  const std::size_t row_bytes = std::size_t(count) * std::size_t(bytes);
  for (std::int32_t y = 1; y < rows; ++y) std::memcpy(first_row + y * stride, first_row, row_bytes);
}

// The frame's override over the material's shading; flat stays flat.
Shading effective_shading(Shading material, ShadingOverride frame) {
  if (material == Shading::flat || frame == ShadingOverride::none) return material;
  return frame == ShadingOverride::phong ? Shading::phong : Shading::gouraud;
}

// Whether a triangle is counter-clockwise in NDC (front-facing unless mirrored),
// from its clip-space vertices before clipping: the sign of det(x, y, w), which
// is w0 w1 w2 times the NDC area and keeps its meaning when a vertex is behind
// the eye. Each row may be scaled by any positive number, so in Q16.16 each is
// shifted to 20 bits and the determinant stays within 64 bits.
#if FACET_FIXED_POINT
bool counter_clockwise(const rvec4& a, const rvec4& b, const rvec4& c) {
  std::int64_t m[3][3];
  const rvec4* rows[3] = {&a, &b, &c};
  for (int i = 0; i < 3; ++i) {
    const std::int64_t x = rows[i]->x.raw(), y = rows[i]->y.raw(), w = rows[i]->w.raw();
    const std::int64_t largest = std::max({x < 0 ? -x : x, y < 0 ? -y : y, w < 0 ? -w : w});
    const int shift = std::max(0, int(std::bit_width(std::uint64_t(largest))) - 20);
    m[i][0] = x >> shift, m[i][1] = y >> shift, m[i][2] = w >> shift;
  }
  const std::int64_t det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  return det > 0;
}
#else
bool counter_clockwise(const rvec4& a, const rvec4& b, const rvec4& c) {
  const double det = double(a.x) * (double(b.y) * c.w - double(b.w) * c.y) -
                     double(a.y) * (double(b.x) * c.w - double(b.w) * c.x) +
                     double(a.w) * (double(b.x) * c.y - double(b.y) * c.x);
  return det > 0;
}
#endif

// v with colour c in place of its own.
ClipVertex with_color(const ClipVertex& v, const rvec4& c) {
  ClipVertex out = v;
  out.varyings[varying_r] = c.x, out.varyings[varying_g] = c.y, out.varyings[varying_b] = c.z;
  out.varyings[varying_a] = c.w;
  return out;
}

// Whether a triangle with vertices at sub-pixel rows a, b, c covers no row of
// bounds: a band of the image holds none of it.
[[gnu::always_inline]] inline bool outside_rows(std::int32_t a, std::int32_t b, std::int32_t c, const Rect& bounds) {
  const std::int32_t top = first_pixel_at_or_after(std::min({a, b, c}));
  const std::int32_t bottom = last_pixel_at_or_before(std::max({a, b, c}));
  return bottom < bounds.y || top >= bounds.y + bounds.height;
}

}  // namespace

// A draw's two-sided lighting (MaterialDesc::two_sided_lighting).
struct RasterContext::Sides {
  bool two_sided = false;    // back faces are lit with the normal reversed
  bool mirrored = false;     // front faces wind clockwise (DrawDesc::mirrored)
  bool back_colors = false;  // Gouraud: back_colors_ holds each vertex's back colour
};

void RasterContext::reserve_mesh(std::uint32_t vertices, std::uint32_t triangles, bool back_sides) {
  if (clip_vertices_.size() < vertices) {
    clip_vertices_.resize(vertices);
    outcodes_.resize(vertices);
    screen_vertices_.resize(vertices);
    if (bands_) needed_.resize(vertices);
  }
  if (back_sides && back_colors_.size() < vertices) {
    back_colors_.resize(vertices);
    back_screen_vertices_.resize(vertices);
  }
  if (later_triangles_.size() < triangles) later_triangles_.resize(triangles);
}

std::uint8_t* RasterContext::band_buffer(std::int32_t width, std::int32_t lines, PixelFormat format) {
  const std::size_t needed = std::size_t(width) * std::size_t(lines) * std::size_t(bytes_per_pixel(format));
  if (band_.size() < needed) band_.resize(needed);
  return band_.data();
}

std::uint8_t* RasterContext::sample_buffer(std::int32_t width, std::int32_t lines, PixelFormat format) {
  const std::size_t needed = std::size_t(width) * std::size_t(lines) * std::size_t(bytes_per_pixel(format));
  if (samples_buffer_.size() < needed) samples_buffer_.resize(needed);
  return samples_buffer_.data();
}

void RasterContext::reserve_band(const BandSize& size) {
  std::int32_t width = size.width, lines = size.lines;
  if (size.band_output) band_buffer(width, lines, size.format);
  if (size.samples > 1) {
    width *= size.samples, lines *= size.samples;
    sample_buffer(width, lines, sample_format(size.format));
  }
  const std::size_t pixels = std::size_t(width) * std::size_t(lines);
  if (size.polygon_ids && ids_.size() < pixels) ids_.resize(pixels);
  const DepthFormat depth = size.depth;
  const std::size_t depth_bytes = std::size_t(width) * std::size_t(lines) * (depth == DepthFormat::d16 ? 2 : 4);
  if (own_depth_.size() < depth_bytes) own_depth_.resize(depth_bytes);
  depth_tiles_.reserve({0, 0, width, lines});
}

void RasterContext::begin(const RenderTarget& target, const Rect& viewport, bool polygon_ids, int samples) {
  samples_ = samples;
  const ColorSurface& c = target.color;
  const int bpp = bytes_per_pixel(c.format);
  const Rect surface{target.origin_x, target.origin_y, c.width, c.height};
  const Rect scissored = target.scissor.empty() ? surface : intersect(surface, target.scissor);

  RasterTarget& rt = target_;
  rt.color = static_cast<std::uint8_t*>(c.pixels);
  rt.color_stride = c.stride_bytes ? c.stride_bytes : c.width * bpp;
  rt.format = c.format;
  rt.depth_format = target.depth.format;
  const int depth_bytes = target.depth.format == DepthFormat::d16 ? 2 : 4;
  if (target.depth.pixels) {
    rt.depth = static_cast<std::uint8_t*>(target.depth.pixels);
    rt.depth_stride = target.depth.stride_bytes ? target.depth.stride_bytes : c.width * depth_bytes;
  } else {
    const std::size_t needed = std::size_t(c.width) * c.height * depth_bytes;
    if (own_depth_.size() < needed) own_depth_.resize(needed);
    rt.depth = own_depth_.data();
    rt.depth_stride = c.width * depth_bytes;
  }
  rt.origin_x = target.origin_x;
  rt.origin_y = target.origin_y;
  rt.bounds = intersect(scissored, viewport);
  rt.dither = target.dither && (c.format == PixelFormat::rgb565 || c.format == PixelFormat::bgr565 ||
                                c.format == PixelFormat::rgb565_be);
  rt.ids = nullptr;
  rt.ids_stride = 0;
  positions_of_ = nullptr;
  if (polygon_ids) {  // none yet: id 0 is no triangle's
    const std::size_t needed = std::size_t(c.width) * std::size_t(c.height);
    if (ids_.size() < needed) ids_.resize(needed);
    std::fill(ids_.begin(), ids_.begin() + std::ptrdiff_t(needed), 0u);
    rt.ids = reinterpret_cast<std::uint8_t*>(ids_.data());
    rt.ids_stride = c.width * std::int32_t(sizeof(std::uint32_t));
  }
  stats_ = {};
  depth_tiles_.reserve(rt.bounds);

  // Clears cover the scissor, not the viewport, as in GL: the far depth (all
  // ones) and the clear colour, encoded once.
  const ClearDesc& clear = frame_.clear;
  if (scissored.empty()) return;  // an empty scissor clears nothing
  const std::int32_t sy = scissored.y - target.origin_y;
  const std::int32_t sx = scissored.x - target.origin_x;
  if (clear.color) {
    std::uint8_t clear_pixel[4] = {};
    encode_row(c.format, &clear.color_value, 1, clear_pixel);
    std::uint8_t* row = rt.color + std::int64_t(sy) * rt.color_stride + std::int64_t(sx) * bpp;
    fill_rect(row, rt.color_stride, scissored.height, scissored.width, clear_pixel, bpp);
  }
  if (clear.depth) {
    const std::uint8_t far_depth[4] = {0xFF, 0xFF, 0xFF, 0xFF};
    std::uint8_t* row = rt.depth + std::int64_t(sy) * rt.depth_stride + std::int64_t(sx) * depth_bytes;
    fill_rect(row, rt.depth_stride, scissored.height, scissored.width, far_depth, depth_bytes);
  }
}

ContextMemory RasterContext::memory() const {
  ContextMemory m;
  m.vertices = clip_vertices_.capacity() * sizeof(ClipVertex) + outcodes_.capacity() + needed_.capacity() +
               screen_vertices_.capacity() * sizeof(ScreenVertex) + back_colors_.capacity() * sizeof(rvec4) +
               back_screen_vertices_.capacity() * sizeof(ScreenVertex);
  m.triangles = later_triangles_.capacity() * sizeof(std::uint32_t);
  m.pipeline = sizeof(RasterContext);
  m.tiles = depth_tiles_.bytes();
  m.depth = own_depth_.capacity();
  m.band = band_.capacity();
  m.samples = samples_buffer_.capacity();
  m.ids = ids_.capacity() * sizeof(std::uint32_t);
  return m;
}

// The fan's triangles take the ids after the first triangle's id.
void RasterContext::raster_polygon(const SnappedVertex* snapped, int count, const TriangleRasterizer& rasterize,
                                   const RasterState& raster, CullMode cull, std::uint32_t id) {
  for (int k = 1; k + 1 < count; ++k) {
    TriangleSetup tri;
    if (!setup_triangle(snapped[0], snapped[k], snapped[k + 1], cull, tri)) continue;
    tri.id = id + std::uint32_t(k - 1);
    ++stats_.triangles_rasterized;
    stats_.pixels_written += rasterize(tri, raster, target_);
  }
}

// Vertices inside every plane were snapped once for the draw; only the
// perspective weights depend on the primitive they belong to. Count (2 or 3)
// is fixed at compile time, for loops the compiler writes out.
template <int Count>
void RasterContext::snap_unclipped(const std::uint32_t* idx, const std::vector<ScreenVertex>& from,
                                   SnappedVertex* out) const {
  real w[Count];
  for (int i = 0; i < Count; ++i) {
    out[i].screen = from[idx[i]];
    w[i] = clip_vertices_[idx[i]].position.w;
  }
  perspective_weights(w, Count, out);
}

// Whether the viewer sees the back of a two-sided draw's triangle (the side its
// normals point away from): counter-clockwise is the front unless mirrored.
inline bool RasterContext::shows_back(const std::uint32_t idx[3], const Sides& sides) const {
  const bool ccw = counter_clockwise(clip_vertices_[idx[0]].position, clip_vertices_[idx[1]].position,
                                     clip_vertices_[idx[2]].position);
  return ccw == sides.mirrored;
}

// back: the triangle takes its vertices' back colours (two-sided Gouraud), so
// it is snapped from copies that carry them. id: its polygon id (scanline mode).
void RasterContext::draw_triangle(const std::uint32_t idx[3], const TriangleRasterizer& rasterize,
                                  const RasterState& raster, CullMode cull, bool back, std::uint32_t id) {
  const std::uint8_t codes[3] = {outcodes_[idx[0]], outcodes_[idx[1]], outcodes_[idx[2]]};
  if (codes[0] & codes[1] & codes[2]) return;  // entirely outside one plane
  if (!(codes[0] | codes[1] | codes[2])) {     // unclipped: snapped once per draw, back colours too
    // Straight into the setup's vertices, set up in place: no copy of a vertex,
    // and into the state's setup, which every field of is set here, rather
    // than a new one each triangle would clear first.
    const std::vector<ScreenVertex>& s = screen_vertices_;
    if (bands_ && outside_rows(s[idx[0]].y, s[idx[1]].y, s[idx[2]].y, target_.bounds)) return;
    TriangleSetup& tri = triangle_;
    snap_unclipped<3>(idx, back ? back_screen_vertices_ : screen_vertices_, tri.v);
    if (!setup_triangle(cull, tri)) return;
    tri.id = id;
    ++stats_.triangles_rasterized;
    stats_.pixels_written += rasterize(tri, raster, target_);
    return;
  }
  const ClipVertex* v[3] = {&clip_vertices_[idx[0]], &clip_vertices_[idx[1]], &clip_vertices_[idx[2]]};
  ClipVertex back_sides[3];
  for (int i = 0; back && i < 3; ++i) {
    back_sides[i] = with_color(clip_vertices_[idx[i]], back_colors_[idx[i]]);
    v[i] = &back_sides[i];
  }
  ClipVertex clipped[max_clip_vertices];
  const int count = clip_triangle(v, codes, frame_.guard, clipped);
  if (count < 3) return;
  SnappedVertex snapped[max_clip_vertices];
  snap_polygon(clipped, count, frame_.viewport, snapped);
  raster_polygon(snapped, count, rasterize, raster, cull, id);
}

namespace {

// Whether a draw's triangles give the same picture in any order: opaque ones
// that test and write depth keep, at each pixel, the nearest fragment, and the
// order decides only between fragments at exactly the same depth.
bool order_free(const RasterState& raster, const RasterTarget& target) {
  return target.depth && raster.depth_test && raster.depth_write && !blends(raster) &&
         (raster.depth_compare == CompareFunc::less || raster.depth_compare == CompareFunc::lequal);
}

}  // namespace

// The mesh's triangle from index i on, its vertices idx; back: lit as its back
// face. Its polygon id follows from i, so that every pass of scanline mode
// gives a triangle the same id, in whatever order it draws the triangles.
inline void RasterContext::draw_mesh_triangle(const MeshView& mesh, std::uint32_t i, const std::uint32_t idx[3],
                                              const DrawTransform& t, const TriangleRasterizer& rasterize,
                                              RasterState& raster, CullMode cull, bool back) {
  const rvec4 white(real(1), real(1), real(1), real(1));
  if (raster.flat && raster.pass != VisibilityPass::resolve) {
    const rvec4& base = !mesh.colors ? white : mesh.colors[idx[0]];
    // A deformed draw's faces turn with it: their normals come from its positions.
    const rvec3 n = mesh.face_normals
                        ? mesh.face_normals[i / 3]
                        : face_normal(mesh.positions[idx[0]], mesh.positions[idx[1]], mesh.positions[idx[2]]);
    // A flat face is lit once, at its first vertex (as GL's provoking vertex).
    set_flat_color(raster, snap_color(light_color(t, frame_.lights, mesh.positions[idx[0]], back ? -n : n, base)));
  }
  const std::uint32_t id =
      raster.pass == VisibilityPass::draw ? 0 : id_base_ + (i - first_index_) / 3 * ids_per_triangle;
  draw_triangle(idx, rasterize, raster, cull, back && !raster.flat, id);
}

namespace {

// The sub-pixel bounding box of snapped vertices, grown vertex by vertex.
struct ScreenBox {
  std::int32_t x0 = INT32_MAX, y0 = INT32_MAX, x1 = INT32_MIN, y1 = INT32_MIN;

  void add(const ScreenVertex& v) {
    x0 = std::min(x0, v.x), y0 = std::min(y0, v.y);
    x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
  }
  // The pixels whose centres it holds, and those around them (a region to build tiles over).
  Rect pixels() const {
    if (x0 > x1) return {};
    const std::int32_t px0 = x0 >> subpixel_bits, py0 = y0 >> subpixel_bits;
    return {px0, py0, (x1 >> subpixel_bits) - px0 + 1, (y1 >> subpixel_bits) - py0 + 1};
  }
};

// Drawing the triangles drawn last against a coarse depth buffer pays when
// there are enough of them for the area it reads: each hidden triangle saves
// its setup and its rows, the buffer costs about a step per pixel of its region.
bool depth_tiles_pay(std::uint32_t triangles, const Rect& region) {
  return triangles >= 16 && std::int64_t(region.width) * region.height <= std::int64_t(triangles) * 256;
}

}  // namespace

// A double-sided draw whose order is free (order_free) draws the triangles
// facing the viewer first and those facing away after them: of a closed mesh,
// the far side then fails the depth test instead of being shaded and drawn
// over, and most of it is dropped whole by a coarse depth test (depth_tiles.h)
// built over it once the near side is drawn. Each group keeps the submission
// order. Only fragments at exactly the same depth, one of a front and one of a
// back face, can come out otherwise than in submission order.
void RasterContext::draw_triangles(const MeshView& mesh, std::uint32_t first, std::uint32_t count,
                                   const DrawTransform& t, RasterState& raster, CullMode cull, const Sides& sides) {
  stats_.triangles_submitted += count / 3;
  // Facing is decided before clipping, where a flat or Gouraud colour is chosen;
  // Phong flips its normal per set-up triangle instead (pixel_lighting.h).
  const bool sided = sides.two_sided && (raster.flat || sides.back_colors);
  const bool back_later = cull == CullMode::none && order_free(raster, target_);
  const TriangleRasterizer rasterize(raster, target_);  // only the flat colour changes from here on
  std::uint32_t later = 0;
  ScreenBox later_box;  // of the unclipped triangles drawn later
  for (std::uint32_t i = first; i < first + count; i += 3) {
    const std::uint32_t idx[3] = {mesh.index(i), mesh.index(i + 1), mesh.index(i + 2)};
    if (positions_of_ && !needs_triangle(idx)) continue;
    const bool back = (sided || back_later) && shows_back(idx, sides);
    if (back && back_later) {
      later_triangles_[later++] = i;
      if (!(outcodes_[idx[0]] | outcodes_[idx[1]] | outcodes_[idx[2]]))
        for (std::uint32_t v : idx) later_box.add(screen_vertices_[v]);
      continue;
    }
    draw_mesh_triangle(mesh, i, idx, t, rasterize, raster, cull, back && sided);
  }
  const Rect region = later_box.pixels();
  // Shading visible pixels by id, the depth buffer already holds every draw's
  // final depth, and a triangle behind it still owns the pixels it won.
  const bool tiles = raster.pass != VisibilityPass::shade && depth_tiles_pay(later, region);
  if (tiles) depth_tiles_.build(target_, region);
  for (std::uint32_t k = 0; k < later; ++k) {
    const std::uint32_t i = later_triangles_[k];
    const std::uint32_t idx[3] = {mesh.index(i), mesh.index(i + 1), mesh.index(i + 2)};
    if (tiles && !(outcodes_[idx[0]] | outcodes_[idx[1]] | outcodes_[idx[2]]) &&
        depth_tiles_.hidden(screen_vertices_[idx[0]], screen_vertices_[idx[1]], screen_vertices_[idx[2]],
                            raster.depth_compare)) {
      ++stats_.triangles_hidden;
      continue;
    }
    draw_mesh_triangle(mesh, i, idx, t, rasterize, raster, cull, sided);
  }
}

void RasterContext::draw_line(const std::uint32_t idx[2], const RasterState& raster) {
  const std::uint8_t codes[2] = {outcodes_[idx[0]], outcodes_[idx[1]]};
  if (codes[0] & codes[1]) return;  // entirely outside one plane
  SnappedVertex ends[2];
  if (!(codes[0] | codes[1])) {
    snap_unclipped<2>(idx, screen_vertices_, ends);
  } else {
    ClipVertex clipped[2];
    if (!clip_segment(clip_vertices_[idx[0]], clip_vertices_[idx[1]], codes, frame_.guard, clipped)) return;
    snap_polygon(clipped, 2, frame_.viewport, ends);
  }
  if (samples_ == 1) {
    stats_.pixels_written += rasterize_line(ends[0], ends[1], raster, target_);
    return;
  }
  // Supersampled: k lines a sample apart across the major axis, a pixel wide.
  const std::int32_t dx = ends[1].screen.x - ends[0].screen.x, dy = ends[1].screen.y - ends[0].screen.y;
  const bool x_major = (dx < 0 ? -dx : dx) >= (dy < 0 ? -dy : dy);
  for (int i = 0; i < samples_; ++i) {
    SnappedVertex a = ends[0], b = ends[1];
    (x_major ? a.screen.y : a.screen.x) += sample_offset(i);
    (x_major ? b.screen.y : b.screen.x) += sample_offset(i);
    stats_.pixels_written += rasterize_line(a, b, raster, target_);
  }
}

// The i-th of k sample offsets around a point, in sub-pixels: the sample
// centres of a pixel-sized block, half a sample either side of the middle.
std::int32_t RasterContext::sample_offset(int i) const { return (2 * i - (samples_ - 1)) * (subpixel_one / 2); }

// Flat lines take the colour of their first vertex (the provoking vertex, first
// as for flat triangles), computed per vertex like every line colour.
void RasterContext::draw_lines(const MeshView& mesh, std::uint32_t first, std::uint32_t count, RasterState& raster) {
  for (std::uint32_t i = first; i < first + count; i += 2) {
    const std::uint32_t idx[2] = {mesh.index(i), mesh.index(i + 1)};
    if (raster.flat) {
      const real* c = clip_vertices_[idx[0]].varyings;
      set_flat_color(raster, snap_color(rvec4(c[varying_r], c[varying_g], c[varying_b], c[varying_a])));
    }
    draw_line(idx, raster);
  }
}

// A point outside any plane is dropped whole: outside near or far it is not
// drawn, and outside the guard band it is outside the viewport too.
void RasterContext::draw_points(const MeshView& mesh, std::uint32_t first, std::uint32_t count,
                                const RasterState& raster) {
  for (std::uint32_t i = first; i < first + count; ++i) {
    const std::uint32_t v = mesh.index(i);
    if (outcodes_[v] != 0) continue;
    if (samples_ == 1) {
      stats_.pixels_written += rasterize_point(screen_vertices_[v], raster, target_);
      continue;
    }
    for (int i = 0; i < samples_ * samples_; ++i) {  // supersampled: a pixel's k x k samples
      ScreenVertex p = screen_vertices_[v];
      p.x += sample_offset(i % samples_);
      p.y += sample_offset(i / samples_);
      stats_.pixels_written += rasterize_point(p, raster, target_);
    }
  }
}

// Band modes: whether triangle idx may reach the band's rows: all its
// vertices are needed by the band (prepare_band_vertices). One that does not
// draws nothing in it, and is left out before its facing is even decided; one
// that does but lies outside is left out by draw_triangle.
bool RasterContext::needs_triangle(const std::uint32_t idx[3]) const {
  return needed_[idx[0]] & needed_[idx[1]] & needed_[idx[2]];
}

bool RasterContext::covers_every_row() const {
  const SnapViewport& vp = frame_.viewport;
  const Rect& b = target_.bounds;
  return b.y <= vp.y && b.y + b.height >= vp.y + vp.height;
}

// A band's vertices: every position, to find the triangles that reach the
// band's rows, and the colours and varyings of only those triangles' vertices
// (and of every triangle that needs clipping). A band of the image so lights
// about its share of the vertices, not all of them.
// positions_kept: the scratch already holds this draw's positions, outcodes
// and needed vertices for this band (scanline mode's shading pass right after
// its resolve pass of the same draw).
void RasterContext::prepare_band_vertices(const MeshView& mesh, std::uint32_t first, std::uint32_t count,
                                          const DrawTransform& t, VertexLighting lighting, bool back_colors,
                                          int read_varyings, bool positions_kept) {
  if (!positions_kept) {
    transform_positions(mesh, t, clip_vertices_.data());
    for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
      outcodes_[v] = clip_outcode(clip_vertices_[v].position, frame_.guard);
      needed_[v] = 0;
      if (outcodes_[v] == 0) screen_vertices_[v].y = snap_row(clip_vertices_[v], frame_.viewport);
    }
    for (std::uint32_t i = first; i < first + count; i += 3) {
      const std::uint32_t idx[3] = {mesh.index(i), mesh.index(i + 1), mesh.index(i + 2)};
      const std::uint8_t all = outcodes_[idx[0]] & outcodes_[idx[1]] & outcodes_[idx[2]];
      const std::uint8_t any = outcodes_[idx[0]] | outcodes_[idx[1]] | outcodes_[idx[2]];
      if (all) continue;
      const std::vector<ScreenVertex>& s = screen_vertices_;
      if (!any && outside_rows(s[idx[0]].y, s[idx[1]].y, s[idx[2]].y, target_.bounds)) continue;
      needed_[idx[0]] = needed_[idx[1]] = needed_[idx[2]] = 1;
    }
  }
  shade_vertices(mesh, t, frame_.lights, lighting, needed_.data(), clip_vertices_.data(),
                 back_colors ? back_colors_.data() : nullptr);
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    if (!needed_[v] || outcodes_[v] != 0) continue;
    screen_vertices_[v] = snap_vertex(clip_vertices_[v], frame_.viewport, read_varyings);
    if (!back_colors) continue;
    back_screen_vertices_[v] = screen_vertices_[v];
    snap_colors(back_colors_[v], back_screen_vertices_[v]);
  }
}

// The draw was checked by SoftBackend::draw. The visibility pass of scanline
// mode computes only what decides depth: unlit vertices, no varyings, no
// light per face or per pixel.
void RasterContext::draw(const DrawDesc& draw, VisibilityPass pass, std::uint32_t id_base,
                         const DeformedVertices& deformed) {
  MeshView view = res_.meshes.get(draw.mesh.id)->view();
  if (deformed.positions) {
    view.positions = deformed.positions;
    view.normals = deformed.normals;
    view.face_normals = nullptr;
  }
  const MeshView* mesh = &view;
  const MaterialDesc* material = res_.materials.get(draw.material.id);
  const std::uint32_t count = resolved_index_count(draw, mesh->index_count);
  const bool resolve = pass == VisibilityPass::resolve;
  id_base_ = id_base;
  first_index_ = draw.first_index;

  const DrawTransform t = prepare_draw(frame_.camera, draw.model, *material);
  const bool triangles = mesh->topology == PrimitiveTopology::triangles;
  const Shading shading = effective_shading(material->shading, frame_.shading_override);
  // Triangles drawn flat, or lit without normals, are lit per face; lit Phong
  // triangles with normals per pixel. Lines and points have no face: their
  // colour is per vertex (Phong too), lit where the mesh has normals and unlit
  // (base colour x vertex colour) where it has none, as glTF asks of points and
  // lines without normals.
  const bool lit_per_face = triangles && (shading == Shading::flat || (t.lit && !mesh->normals));
  const bool lit_per_pixel = triangles && !lit_per_face && t.lit && shading == Shading::phong;
  const VertexLighting lighting = lit_per_face    ? VertexLighting::per_face
                                  : lit_per_pixel ? VertexLighting::per_pixel
                                                  : VertexLighting::per_vertex;
  Sides sides;
  sides.two_sided = material->two_sided_lighting && t.lit;
  sides.mirrored = draw.mirrored;
  sides.back_colors = !resolve && sides.two_sided && triangles && lighting == VertexLighting::per_vertex;
  // Unclipped vertices are snapped with only the varyings the draw's fragments
  // read (colour; texcoords with a texture; all lit per pixel), and their back
  // sides share the front's snap but for the colour.
  const int read_varyings = resolve                        ? 0
                            : lit_per_pixel                ? max_varyings
                            : material->base_color_texture ? varying_v + 1
                                                           : varying_a + 1;
  const VertexLighting vertex_lighting = resolve ? VertexLighting::per_face : lighting;
  if (triangles && bands_ && !covers_every_row()) {
    prepare_band_vertices(*mesh, draw.first_index, count, t, vertex_lighting, sides.back_colors, read_varyings,
                          positions_of_ == &draw);
    positions_of_ = &draw;
  } else {
    positions_of_ = nullptr;
    transform_vertices(*mesh, t, frame_.lights, vertex_lighting, clip_vertices_.data(),
                       sides.back_colors ? back_colors_.data() : nullptr);
    for (std::uint32_t v = 0; v < mesh->vertex_count(); ++v) {
      outcodes_[v] = clip_outcode(clip_vertices_[v].position, frame_.guard);
      if (outcodes_[v] != 0) continue;
      screen_vertices_[v] = snap_vertex(clip_vertices_[v], frame_.viewport, read_varyings);
      if (!sides.back_colors) continue;
      back_screen_vertices_[v] = screen_vertices_[v];
      snap_colors(back_colors_[v], back_screen_vertices_[v]);
    }
  }

  RasterState raster;
  raster.depth_test = material->depth_test;
  raster.depth_write = material->depth_write;
  raster.depth_compare = material->depth_compare;
  raster.blend = material->blend;
  raster.alpha_threshold = alpha_threshold(material->alpha_cutoff);
  const bool flat_lines = mesh->topology == PrimitiveTopology::lines && material->shading == Shading::flat;
  raster.flat = triangles ? lit_per_face : flat_lines;
  raster.texture = material->base_color_texture ? res_.textures.get(material->base_color_texture.id) : nullptr;
  FACET_CHECK(!material->base_color_texture || raster.texture, "draw: the material's texture was destroyed");
  raster.pass = pass;
  if (lit_per_pixel && !resolve) {
    pixel_lighting_ = prepare_pixel_lighting(frame_.lights, t, sides.two_sided, draw.mirrored);
    raster.lighting = &pixel_lighting_;
  }
  ++stats_.draws;
  switch (mesh->topology) {
    case PrimitiveTopology::triangles:
      draw_triangles(*mesh, draw.first_index, count, t, raster, culled_faces(material->cull, draw.mirrored), sides);
      break;
    case PrimitiveTopology::lines: draw_lines(*mesh, draw.first_index, count, raster); break;
    case PrimitiveTopology::points: draw_points(*mesh, draw.first_index, count, raster); break;
  }
}

}  // namespace facet::soft
