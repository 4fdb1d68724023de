#include "backends/soft/soft_backend.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <mutex>
#include <string>
#include <vector>

#include "backends/soft/band_workers.h"
#include "backends/soft/deform_arena.h"
#include "backends/soft/raster_context.h"
#include "backends/soft/sample_resolve.h"
#include "runtime/backend/validate.h"
#include "runtime/core/check.h"

namespace facet::soft {
namespace {

std::uint32_t or_default(std::uint32_t v, std::uint32_t fallback) { return v ? v : fallback; }

// Half-extent of the guard band in NDC units: as wide as keeps every snapped
// coordinate within +-max_screen_pixels (raster_types.h), and at most 16
// viewports, so that guard * w stays representable in Q16.16.
real guard_band(const SnapViewport& vp) {
  const std::int32_t largest = std::max(vp.width, vp.height);
  const std::int32_t guard = std::clamp(max_screen_pixels / largest - 1, 1, 16);
  return real(guard);
}

constexpr std::uint32_t max_threads = 16;

// The logical rows a recorded draw may reach, from its mesh's bounds: a band
// outside them skips the draw. Conservative: the projection of the box is the
// hull of its projected corners while every corner is in front of the eye,
// and a margin of rows covers snapping and the fixed build's rounding; a box
// reaching behind the eye may reach every row.
struct DrawRows {
  std::int32_t first = INT32_MIN, last = INT32_MAX;
};

// An object-space box: a mesh's, or a deformed draw's (deform.h bounds_of).
struct Box {
  glm::vec3 min{0.0f}, max{0.0f};
};

DrawRows rows_of(const Box& box, const DrawDesc& draw, const CameraDesc& camera, const Rect& viewport) {
  const glm::mat4 mvp = camera.projection * camera.view * draw.model;
  float lo = 0, hi = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec4 p = mvp * glm::vec4(corner & 1 ? box.max.x : box.min.x, corner & 2 ? box.max.y : box.min.y,
                                        corner & 4 ? box.max.z : box.min.z, 1.0f);
    if (!(p.w > 1e-6f)) return {};
    const float y = p.y / p.w;
    lo = corner ? std::min(lo, y) : y;
    hi = corner ? std::max(hi, y) : y;
  }
  const float top = float(viewport.y) + (1.0f - hi) * 0.5f * float(viewport.height);
  const float bottom = float(viewport.y) + (1.0f - lo) * 0.5f * float(viewport.height);
  constexpr float far_rows = 1e7f;
  if (!(top > -far_rows && bottom < far_rows)) return {};
  constexpr std::int32_t margin = 4;
  return {std::int32_t(std::floor(top)) - margin, std::int32_t(std::ceil(bottom)) + margin};
}

}  // namespace

struct SoftBackend::State {
  SoftResources res;
  FrameSettings frame;
  Visibility visibility;
  std::uint32_t band_lines;
  std::uint32_t max_draws;  // 0: the draw list grows
  BandFlush flush;
  void* flush_user;
  std::vector<std::unique_ptr<RasterContext>> contexts;  // full: one; band: one per thread
  BandWorkers workers;
  std::uint32_t max_vertices = 0;  // of the meshes created so far
  bool back_sides = false;         // a two-sided material exists: scratch holds back colours

  BackendStats stats;     // recorded frames: summed over the bands at end_frame
  int samples = 1;        // the frame's anti-aliasing: samples a pixel, per axis
  bool recorded = false;  // the frame's draws are recorded and drawn at end_frame, band by band
  // A recorded frame: the logical target, and the draws recorded for it.
  RenderTarget target;
  Rect viewport;
  Rect scissored;                            // the target's pixels inside its scissor: what bands flush
  std::vector<DrawDesc> draws;               // reserved at construction, or grown by the largest frame
  std::vector<DrawRows> draw_rows;           // each recorded draw's
  std::vector<std::uint32_t> draw_deformed;  // each recorded draw's run of the arena, or DeformArena::none
  DeformArena deform;  // deformed draws' vertices: the scratch of the draw at hand, the arena of a recorded frame
  bool draws_overflowed = false;
  std::mutex band_mutex;  // guards next_band
  std::uint32_t next_band = 0;
  std::mutex flush_mutex;            // one flush at a time
  std::uint32_t resolved_draws = 0;  // scanline: the leading draws resolved by polygon id
  // keep_polygon_ids: the last scanline frame's ids over the whole image, and
  // the first id of each resolved draw (one more: the end of the last).
  bool keep_polygon_ids = false;
  std::vector<std::uint32_t> frame_ids;
  std::int32_t frame_ids_width = 0, frame_ids_height = 0;
  std::vector<std::uint32_t> id_bases;
  std::vector<std::uint32_t> id_first_triangles;  // each resolved draw's first triangle (its first index / 3)

  explicit State(const SoftBackendDesc& d)
      : res{HandlePool<SoftMesh>(or_default(d.max_meshes, 256)),
            HandlePool<SoftTexture>(or_default(d.max_textures, 256)),
            HandlePool<MaterialDesc>(or_default(d.max_materials, 256))},
        visibility(d.visibility),
        band_lines(or_default(d.band_lines, 16)),
        max_draws(d.max_draws),
        flush(d.flush),
        flush_user(d.flush_user),
        workers(d.visibility != Visibility::full ? std::min(or_default(d.threads, 1), max_threads) : 1),
        deform(d.max_deformed_vertices, d.visibility != Visibility::full) {
    keep_polygon_ids = d.keep_polygon_ids && d.visibility == Visibility::scanline;
    for (std::uint32_t i = 0; i < workers.threads(); ++i)
      contexts.push_back(std::make_unique<RasterContext>(res, frame, d.visibility != Visibility::full));
    if (visibility != Visibility::full)
      draws.reserve(max_draws), draw_rows.reserve(max_draws), draw_deformed.reserve(max_draws);
  }

  // Rows a band: full mode records only anti-aliased frames, as one band.
  std::int32_t lines_per_band() const {
    return visibility == Visibility::full ? target.color.height : std::int32_t(band_lines);
  }
  // Rows of a band buffer: a band, or the whole image where that is less.
  std::int32_t buffer_lines() const { return std::min(lines_per_band(), target.color.height); }
  std::int32_t band_count() const { return (target.color.height + lines_per_band() - 1) / lines_per_band(); }
  void draw_band(RasterContext& context, const RenderTarget& rows, const Rect& viewport, const Rect& band_rows);
  // A band's pixels: the first of its rows, and the bytes from a row to the next.
  struct PixelRows {
    std::uint8_t* first;
    std::int32_t stride;
  };
  // The pixel of `to` (a band's rows) where the `flushed` part of them starts.
  static std::uint8_t* first_pixel(const PixelRows& to, const Rect& rows, const Rect& flushed, int bpp) {
    return to.first + std::int64_t(flushed.y - rows.y) * to.stride + std::int64_t(flushed.x - rows.x) * bpp;
  }
  void render_band(RasterContext& context, std::int32_t band);
  PixelRows destination(RasterContext& context, const Rect& rows) const;
  void draw_pixels(RasterContext& context, const Rect& rows, const PixelRows& to);
  void draw_samples(RasterContext& context, const Rect& rows, const Rect& flushed, const PixelRows& to);
  void finish_band(RasterContext& context, const Rect& rows, const Rect& flushed, const PixelRows& to);
  std::uint32_t draw_triangles(const DrawDesc& d) const;
  DeformedVertices deform_now(const SoftMesh& mesh, const DrawDeformation& deformation);
  void record(const SoftMesh& mesh, const DrawDesc& draw, const DrawDeformation& deformation);
  DeformedVertices deformed_of(std::size_t i) const;
  std::uint32_t order_free_prefix() const;
  void prepare_frame_ids();
  void keep_band_ids(const RasterContext& context, const Rect& band_rows);
  static void render_bands(std::uint32_t thread, void* user);
};

SoftBackend::SoftBackend(const SoftBackendDesc& desc) : state_(std::make_unique<State>(desc)) {}
SoftBackend::~SoftBackend() = default;

const MeshFacts* SoftBackend::find_mesh(MeshHandle mesh) const {
  const SoftMesh* found = state_->res.meshes.get(mesh.id);
  return found ? &found->facts : nullptr;
}

bool SoftBackend::has_texture(TextureHandle texture) const { return state_->res.textures.get(texture.id) != nullptr; }

const TextureFacts* SoftBackend::find_texture_facts(TextureHandle texture) const {
  const SoftTexture* found = state_->res.textures.get(texture.id);
  return found ? &found->facts : nullptr;
}

const MaterialDesc* SoftBackend::find_material(MaterialHandle material) const {
  return state_->res.materials.get(material.id);
}

Result<MeshHandle> SoftBackend::do_create_mesh(const MeshDesc& desc) {
  Result<SoftMesh> mesh = make_soft_mesh(desc);
  if (!mesh) return mesh.error();
  const std::uint32_t vertices = mesh->vertex_count();
  const std::uint32_t triangles = mesh->topology == PrimitiveTopology::triangles ? mesh->index_count / 3 : 0;
  Result<std::uint32_t> id = state_->res.meshes.insert(std::move(*mesh));
  if (!id) return id.error();
  State& st = *state_;
  st.deform.reserve_mesh(*st.res.meshes.get(*id));
  st.max_vertices = std::max(st.max_vertices, vertices);
  for (const std::unique_ptr<RasterContext>& context : st.contexts)
    context->reserve_mesh(vertices, triangles, st.back_sides);
  return MeshHandle{*id};
}

// Band mode draws at end_frame what draw() recorded, so nothing a frame
// draws may go before then.
void SoftBackend::do_destroy_mesh(MeshHandle mesh) {
  FACET_CHECK(!(in_frame() && state_->visibility != Visibility::full), "destroy_mesh: inside a band-mode frame");
  state_->res.meshes.erase(mesh.id);
}

// Outside frames only (Backend::update_mesh), in every mode, so that a program
// tried in full mode works in the band modes, whose frames read the meshes at
// end_frame.
Status SoftBackend::do_update_mesh(MeshHandle handle, const MeshUpdateDesc& update) {
  return update_soft_mesh(*state_->res.meshes.get(handle.id), update);
}

Result<TextureHandle> SoftBackend::do_create_texture(const TextureDesc& desc) {
  Result<std::uint32_t> id = state_->res.textures.insert(make_soft_texture(desc));
  if (!id) return id.error();
  return TextureHandle{*id};
}

void SoftBackend::do_destroy_texture(TextureHandle texture) {
  FACET_CHECK(!(in_frame() && state_->visibility != Visibility::full), "destroy_texture: inside a band-mode frame");
  state_->res.textures.erase(texture.id);
}

Status SoftBackend::do_update_texture(TextureHandle texture, const TextureUpdateDesc& update) {
  update_soft_texture(*state_->res.textures.get(texture.id), update);
  return {};
}

Result<MaterialHandle> SoftBackend::do_create_material(const MaterialDesc& desc) {
  Result<std::uint32_t> id = state_->res.materials.insert(desc);
  if (!id) return id.error();
  State& st = *state_;
  if (desc.two_sided_lighting && !st.back_sides) {  // from now on every mesh may need back colours
    st.back_sides = true;
    for (const std::unique_ptr<RasterContext>& context : st.contexts) context->reserve_mesh(st.max_vertices, 0, true);
  }
  return MaterialHandle{*id};
}

void SoftBackend::do_destroy_material(MaterialHandle material) {
  FACET_CHECK(!(in_frame() && state_->visibility != Visibility::full), "destroy_material: inside a band-mode frame");
  state_->res.materials.erase(material.id);
}

namespace {

// Band mode's checks of a target, beyond validate_render_target's (which it
// runs with the colour pixels, unused, taken as present).
Status validate_band_target(const RenderTarget& target, BandFlush flush) {
  if (!flush) return make_error(ErrorCode::invalid_argument, "soft backend: band mode needs a flush callback");
  if (target.depth.pixels)
    return make_error(ErrorCode::invalid_argument,
                      "render target: band mode keeps its own band depth buffers; give no depth surface");
  RenderTarget probe = target;
  static std::uint8_t unused;
  probe.color.pixels = &unused;
  return validate_render_target(probe);
}

}  // namespace

namespace {

int samples_per_axis(AntiAliasing aa) {
  switch (aa) {
    case AntiAliasing::none: return 1;
    case AntiAliasing::grid2x2: return 2;
    case AntiAliasing::grid4x4: return 4;
  }
  return 0;
}

Rect scaled(const Rect& r, int k) { return {r.x * k, r.y * k, r.width * k, r.height * k}; }

}  // namespace

Status SoftBackend::check_target(const RenderTarget& target) const {
  const State& st = *state_;
  return st.visibility != Visibility::full ? validate_band_target(target, st.flush) : validate_render_target(target);
}

Status SoftBackend::do_begin_frame(const RenderTarget& target, const FrameDesc& frame) {
  State& st = *state_;
  const bool band = st.visibility != Visibility::full;
  const int k = samples_per_axis(frame.anti_aliasing);  // known: validate_frame_desc
  const Rect surface{target.origin_x, target.origin_y, target.color.width, target.color.height};
  const Rect viewport = target.viewport.empty() ? surface : target.viewport;
  if (std::max(viewport.width, viewport.height) * k > max_viewport_size)
    return make_error(ErrorCode::out_of_range, "frame: anti-aliasing " + std::to_string(k) + "x" + std::to_string(k) +
                                                   " makes the viewport larger than " +
                                                   std::to_string(max_viewport_size) + " samples");
  const Rect sampled = scaled(viewport, k);  // what vertices are snapped to
  st.frame.viewport = {sampled.x, sampled.y, sampled.width, sampled.height};
  st.frame.guard = guard_band(st.frame.viewport);
  st.frame.camera = frame.camera;
  st.frame.lights = prepare_lights(frame.lights, frame.camera.view);
  st.frame.shading_override = frame.shading_override;
  st.frame.clear = frame.clear;
  st.stats = {};
  st.samples = k;
  st.recorded = band || k > 1;
  if (!st.recorded) {
    st.contexts[0]->begin(target, viewport);
    return {};
  }
  // A band, or an image of samples, has no earlier picture to draw over.
  st.frame.clear.color = st.frame.clear.depth = true;
  st.target = target;
  st.viewport = viewport;
  st.scissored = target.scissor.empty() ? surface : intersect(surface, target.scissor);
  st.draws.clear();
  st.draw_rows.clear();
  st.draw_deformed.clear();
  st.deform.begin_frame();
  st.draws_overflowed = false;
  return {};
}

void SoftBackend::do_draw(const DrawDesc& draw) {
  State& st = *state_;
  const SoftMesh* mesh = st.res.meshes.get(draw.mesh.id);
  const DrawDeformation deformation =
      mesh->deformable() ? prepare_deformation(*mesh, draw, st.deform.joints()) : DrawDeformation{};
  if (!st.recorded) {
    st.contexts[0]->draw(draw, VisibilityPass::draw, 0,
                         deformation.deforms() ? st.deform_now(*mesh, deformation) : DeformedVertices{});
    return;
  }
  if (st.max_draws && st.draws.size() == st.max_draws) {
    st.draws_overflowed = true;
    return;
  }
  st.record(*mesh, draw, deformation);
}

// Full mode draws at once: the scratch holds one draw's vertices.
DeformedVertices SoftBackend::State::deform_now(const SoftMesh& mesh, const DrawDeformation& deformation) {
  deform_vertices(mesh, deformation, deform.scratch_positions(), deform.scratch_normals());
  return deform.scratch(!mesh.normals.empty());
}

// A recorded draw: a deformed one in its own run of the arena, which lives
// until end_frame (none left: the frame fails there), its rows from the
// deformed positions. The record keeps no pointer of the caller's.
void SoftBackend::State::record(const SoftMesh& mesh, const DrawDesc& draw, const DrawDeformation& deformation) {
  std::uint32_t run = DeformArena::none;
  Box box{mesh.box_min, mesh.box_max};
  if (deformation.deforms()) {
    run = deform.take(mesh.vertex_count());
    if (run == DeformArena::none) return;
    deform_vertices(mesh, deformation, deform.positions_at(run), deform.normals_at(run));
    bounds_of(deform.positions_at(run), mesh.vertex_count(), box.min, box.max);
  }
  DrawDesc recorded = draw;
  recorded.joint_matrices = nullptr;
  recorded.morph_weights = nullptr;
  recorded.morph_weight_count = 0;
  draws.push_back(recorded);
  draw_rows.push_back(mesh.positions.empty() ? DrawRows{} : rows_of(box, draw, frame.camera, viewport));
  draw_deformed.push_back(run);
  ++stats.draws;
  if (mesh.topology == PrimitiveTopology::triangles)
    stats.triangles_submitted += resolved_index_count(draw, mesh.index_count) / 3;
}

// Recorded draw i's deformed vertices (none: its mesh's own).
DeformedVertices SoftBackend::State::deformed_of(std::size_t i) const {
  if (draw_deformed[i] == DeformArena::none) return {};
  return deform.at(draw_deformed[i], !res.meshes.get(draws[i].mesh.id)->normals.empty());
}

// The recorded draws into one band's target: scanline mode's resolve and
// shading of the draws it resolves by polygon id (book 4.2.4: which triangle
// is nearest, then its colour), then every other draw in order.
void SoftBackend::State::draw_band(RasterContext& context, const RenderTarget& rows, const Rect& band_viewport,
                                   const Rect& band_rows) {
  context.begin(rows, band_viewport, resolved_draws > 0, samples);
  const auto reaches = [&](std::size_t i) {
    return draw_rows[i].last >= band_rows.y && draw_rows[i].first < band_rows.y + band_rows.height;
  };
  for (const VisibilityPass pass : {VisibilityPass::resolve, VisibilityPass::shade}) {
    std::uint32_t id = 1;
    for (std::uint32_t i = 0; i < resolved_draws; ++i) {
      if (reaches(i)) context.draw(draws[i], pass, id, deformed_of(i));
      id += draw_triangles(draws[i]) * ids_per_triangle;
    }
  }
  for (std::size_t i = resolved_draws; i < draws.size(); ++i)
    if (reaches(i)) context.draw(draws[i], VisibilityPass::draw, 0, deformed_of(i));
  if (frame_ids_width > 0) keep_band_ids(context, band_rows);
}

// keep_polygon_ids: the frame's id image, cleared (grown only for a larger
// image), and where each resolved draw's ids start, as draw_band counts them.
void SoftBackend::State::prepare_frame_ids() {
  frame_ids_width = frame_ids_height = 0;
  id_bases.clear();
  id_first_triangles.clear();
  if (samples != 1) return;  // the ids are a sample's, not a pixel's
  const std::size_t pixels = std::size_t(target.color.width) * std::size_t(target.color.height);
  if (frame_ids.size() < pixels) frame_ids.resize(pixels);
  std::fill(frame_ids.begin(), frame_ids.begin() + std::ptrdiff_t(pixels), 0u);
  frame_ids_width = target.color.width;
  frame_ids_height = target.color.height;
  std::uint32_t id = 1;
  for (std::uint32_t i = 0; i < resolved_draws; ++i) {
    id_bases.push_back(id);
    id_first_triangles.push_back(draws[i].first_index / 3);
    id += draw_triangles(draws[i]) * ids_per_triangle;
  }
  id_bases.push_back(id);
}

// A band's rows of ids into the frame's: bands on other threads write other rows.
void SoftBackend::State::keep_band_ids(const RasterContext& context, const Rect& band_rows) {
  const std::uint32_t* ids = context.polygon_ids();
  if (ids == nullptr) return;
  const std::size_t first = std::size_t(band_rows.y - target.origin_y) * std::size_t(frame_ids_width);
  const std::size_t count = std::size_t(band_rows.height) * std::size_t(frame_ids_width);
  std::copy(ids, ids + count, frame_ids.begin() + std::ptrdiff_t(first));
}

// Band b: its rows of the logical image, cleared, the recorded draws, and its
// pixels inside the scissor (the only ones a frame writes; a band without any
// is skipped) flushed, or, for an anti-aliased full-mode frame, resolved into
// the target. Geometry, dither and the draws' results are keyed to logical
// pixels (the band's origin), so a band holds exactly those pixels of the image
// a full-mode frame would give.
void SoftBackend::State::render_band(RasterContext& context, std::int32_t band) {
  const std::int32_t first = lines_per_band() * band;
  const std::int32_t lines = std::min(lines_per_band(), target.color.height - first);
  const Rect rows{target.origin_x, target.origin_y + first, target.color.width, lines};
  const Rect flushed = intersect(rows, scissored);
  if (flushed.empty()) return;
  const PixelRows to = destination(context, rows);
  if (samples == 1) {
    draw_pixels(context, rows, to);
  } else {
    draw_samples(context, rows, flushed, to);
  }
  finish_band(context, rows, flushed, to);
}

// Where a band's pixels go: the band buffer (band modes), or the target's rows
// (an anti-aliased full-mode frame).
SoftBackend::State::PixelRows SoftBackend::State::destination(RasterContext& context, const Rect& rows) const {
  const ColorSurface& c = target.color;
  const std::int32_t row_bytes = c.width * bytes_per_pixel(c.format);
  if (visibility != Visibility::full) return {context.band_buffer(c.width, buffer_lines(), c.format), row_bytes};
  const std::int32_t stride = c.stride_bytes ? c.stride_bytes : row_bytes;
  return {static_cast<std::uint8_t*>(c.pixels) + std::int64_t(rows.y - target.origin_y) * stride, stride};
}

// A band drawn straight into its pixels.
void SoftBackend::State::draw_pixels(RasterContext& context, const Rect& rows, const PixelRows& to) {
  RenderTarget band = target;
  band.color.pixels = to.first;
  band.color.stride_bytes = to.stride;
  band.color.height = rows.height;
  band.origin_y = rows.y;
  draw_band(context, band, viewport, rows);
}

// An anti-aliased band: drawn at k x k samples a pixel, in logical samples
// (each logical pixel's coordinates times k), then resolved into its pixels
// inside the scissor (sample_resolve.h).
void SoftBackend::State::draw_samples(RasterContext& context, const Rect& rows, const Rect& flushed,
                                      const PixelRows& to) {
  const int k = samples;
  const PixelFormat format = sample_format(target.color.format);
  const int bpp = bytes_per_pixel(format);
  RenderTarget band = target;
  band.color = {context.sample_buffer(k * rows.width, k * buffer_lines(), format), 0, k * rows.width, k * rows.height,
                format};
  band.origin_x = k * target.origin_x;
  band.origin_y = k * rows.y;
  band.scissor = target.scissor.empty() ? Rect{} : scaled(target.scissor, k);
  band.dither = false;  // the resolve dithers, at logical pixels
  draw_band(context, band, scaled(viewport, k), rows);
  const std::int32_t sample_stride = band.color.width * bpp;
  const std::uint8_t* from = static_cast<const std::uint8_t*>(band.color.pixels) +
                             std::int64_t(k) * (flushed.y - rows.y) * sample_stride +
                             std::int64_t(k) * (flushed.x - rows.x) * bpp;
  const int out_bpp = bytes_per_pixel(target.color.format);
  resolve_samples(from, sample_stride, format, k, first_pixel(to, rows, flushed, out_bpp), to.stride,
                  target.color.format, flushed, target.dither && out_bpp == 2);
}

// The flush of a band's pixels inside the scissor (band modes), and its counts
// added to the frame's.
void SoftBackend::State::finish_band(RasterContext& context, const Rect& rows, const Rect& flushed,
                                     const PixelRows& to) {
  std::lock_guard<std::mutex> lock(flush_mutex);
  if (visibility != Visibility::full) {
    Band out;
    out.pixels = first_pixel(to, rows, flushed, bytes_per_pixel(target.color.format));
    out.stride_bytes = to.stride;
    out.x = flushed.x;
    out.y = flushed.y;
    out.width = flushed.width;
    out.lines = flushed.height;
    out.format = target.color.format;
    flush(out, flush_user);
  }
  const BackendStats& s = context.stats();
  stats.triangles_rasterized += s.triangles_rasterized;
  stats.triangles_hidden += s.triangles_hidden;
  stats.pixels_written += s.pixels_written;
}

// The triangles a draw gives (0 for lines and points).
std::uint32_t SoftBackend::State::draw_triangles(const DrawDesc& d) const {
  const SoftMesh& mesh = *res.meshes.get(d.mesh.id);
  if (mesh.topology != PrimitiveTopology::triangles) return 0;
  return resolved_index_count(d, mesh.index_count) / 3;
}

// How many of the recorded draws, from the first, scanline mode resolves by
// polygon id: triangles whose picture does not depend on their order (opaque,
// no alpha test, depth tested less or lequal and written), as long as their ids
// fit 32 bits.
std::uint32_t SoftBackend::State::order_free_prefix() const {
  std::uint64_t ids = 1;
  std::uint32_t n = 0;
  for (const DrawDesc& d : draws) {
    const MaterialDesc& m = *res.materials.get(d.material.id);
    const bool order_free = m.blend == BlendMode::opaque && m.alpha_cutoff == 0.0f && m.depth_test && m.depth_write &&
                            (m.depth_compare == CompareFunc::less || m.depth_compare == CompareFunc::lequal);
    ids += std::uint64_t(draw_triangles(d)) * ids_per_triangle;
    if (!order_free || draw_triangles(d) == 0 || ids > UINT32_MAX) break;
    ++n;
  }
  return n;
}

// One thread's share of a frame: bands taken one by one until none is left,
// so a thread that draws cheap bands takes more of them.
void SoftBackend::State::render_bands(std::uint32_t thread, void* user) {
  State& st = *static_cast<State*>(user);
  RasterContext& context = *st.contexts[thread];
  for (;;) {
    std::int32_t band = 0;
    {
      std::lock_guard<std::mutex> lock(st.band_mutex);
      band = std::int32_t(st.next_band++);
    }
    if (band >= st.band_count()) return;
    st.render_band(context, band);
  }
}

Status SoftBackend::do_end_frame() {
  State& st = *state_;
  if (!st.recorded) {
    st.stats = st.contexts[0]->stats();
    return {};
  }
  if (st.draws_overflowed)
    return make_error(ErrorCode::out_of_memory, "soft backend: the frame has more than " +
                                                    std::to_string(st.max_draws) +
                                                    " draws (SoftBackendDesc::max_draws); nothing was drawn");
  if (st.deform.overflowed())
    return make_error(ErrorCode::out_of_memory,
                      "soft backend: the frame's skinned and morphed draws deform more than " +
                          std::to_string(st.deform.capacity()) +
                          " vertices (SoftBackendDesc::max_deformed_vertices); nothing was drawn");
  const bool scanline = st.visibility == Visibility::scanline;
  RasterContext::BandSize size;
  size.width = st.target.color.width;
  size.lines = st.buffer_lines();
  size.format = st.target.color.format;
  size.depth = st.target.depth.format;
  size.samples = st.samples;
  size.band_output = st.visibility != Visibility::full;
  size.polygon_ids = scanline;
  for (const std::unique_ptr<RasterContext>& context : st.contexts) context->reserve_band(size);
  st.resolved_draws = scanline ? st.order_free_prefix() : 0;
  if (st.keep_polygon_ids) st.prepare_frame_ids();
  st.next_band = 0;
  st.workers.run(&State::render_bands, &st);
  return {};
}

BackendStats SoftBackend::stats() const {
  const State& st = *state_;
  return !st.recorded && in_frame() ? st.contexts[0]->stats() : st.stats;
}

SoftMemory SoftBackend::memory() const {
  const State& st = *state_;
  SoftMemory m;
  for (const std::unique_ptr<RasterContext>& context : st.contexts) {
    const ContextMemory c = context->memory();
    m.color += c.band;
    m.samples += c.samples;
    m.depth += c.depth;
    m.vertices += c.vertices;
    m.triangles += c.triangles;
    m.tiles += c.tiles;
    m.ids += c.ids;
    m.pipeline += c.pipeline;
  }
  m.draws = st.draws.capacity() * sizeof(DrawDesc) + st.draw_rows.capacity() * sizeof(DrawRows) +
            st.draw_deformed.capacity() * sizeof(std::uint32_t);
  m.deform = st.deform.bytes();
  // keep_polygon_ids: the whole image's ids and the resolved draws' id ranges.
  m.ids +=
      (st.frame_ids.capacity() + st.id_bases.capacity() + st.id_first_triangles.capacity()) * sizeof(std::uint32_t);
  m.pipeline += sizeof(FrameSettings);
  return m;
}

void flush_to_output(const Band& band, void* user) {
  copy_rotated(*static_cast<const RotatedOutput*>(user), band.pixels, band.stride_bytes,
               {band.x, band.y, band.width, band.lines});
}

Visibility SoftBackend::visibility() const { return state_->visibility; }

std::uint32_t SoftBackend::polygon_id_at(std::int32_t x, std::int32_t y) const {
  const State& st = *state_;
  if (x < 0 || y < 0 || x >= st.frame_ids_width || y >= st.frame_ids_height) return 0;
  return st.frame_ids[std::size_t(y) * std::size_t(st.frame_ids_width) + std::size_t(x)];
}

// The draw whose ids hold `id`: the last base at or below it (id_bases ascend).
SoftBackend::PolygonTriangle SoftBackend::polygon_triangle(std::uint32_t id) const {
  const State& st = *state_;
  if (id == 0 || st.id_bases.size() < 2 || id >= st.id_bases.back()) return {};
  const auto after = std::upper_bound(st.id_bases.begin(), st.id_bases.end(), id);
  const std::uint32_t draw = static_cast<std::uint32_t>(after - st.id_bases.begin() - 1);
  return {true, draw, st.id_first_triangles[draw] + (id - st.id_bases[draw]) / ids_per_triangle};
}
std::uint32_t SoftBackend::polygon_id_draws() const {
  const State& st = *state_;
  return st.id_bases.empty() ? 0 : static_cast<std::uint32_t>(st.id_bases.size() - 1);
}

std::uint32_t SoftBackend::threads() const { return state_->workers.threads(); }

}  // namespace facet::soft
