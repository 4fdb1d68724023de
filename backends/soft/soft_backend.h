// facet::soft: the software scanline renderer behind the backend contract.
// Integer per pixel from the snapped vertex on (book 4.2), facet::real per vertex.
// Draws triangle lists, 1-pixel lines (line_rasterizer.h) and 1-pixel points
// (point_rasterizer.h) through the same vertex stage, clipping and depth test.
// Resources live in fixed-capacity pools sized here; rendering a frame allocates
// nothing once the first frame has sized the internal depth buffer and scratch.
//
// Visibility (book 4.2.4), chosen at construction; every mode gives the same
// bytes for the same frame:
// - full: draws are rasterized as they come, into the target and a depth buffer
//   of the target's size (the target's own, or one the backend keeps);
// - band: draws are recorded, and end_frame renders the image in bands of
//   band_lines rows, each into a band-sized colour and depth buffer handed to
//   `flush` (an SPI panel's driver, a PNG writer), on `threads` threads at once
//   (book 5.4). The target then gives the image's size, format, viewport,
//   scissor and dither; its colour pixels are not used and may be null, and it
//   may not give a depth surface. Resources a frame draws must live until its
//   end_frame.
// - scanline: the book's scanline Z-buffer (4.2.4, listing 4.3), as band mode
//   (band_lines 1 is the book's one line) with a buffer of polygon ids beside
//   the depth. Of the frame's leading draws that give the same picture in any
//   order (opaque, not alpha-tested, testing less or lequal and writing depth:
//   the opaque part of a front end's draw list), each band first resolves which
//   triangle is nearest at each pixel, depth and id only, then shades exactly
//   those pixels, each once. The draws after them (blended, alpha-tested, ...)
//   are then drawn over as in the other modes.
// Anti-aliasing (FrameDesc::anti_aliasing, book 4.3) renders k x k samples a
// pixel, band by band in the band modes and as one band of the whole image in
// full mode, whose draws are then recorded too; the samples' buffer holds a
// band (or the image) k x k times over, in 8 bits a channel, and the resolve
// writes the band or the target. Lines and points are k samples (a pixel)
// wide; stats count samples written. Band modes and anti-aliased frames draw
// nothing over an earlier picture: they always start from the clear colour
// and depth (ClearDesc's color and depth false are taken as true).
// Skinned and morphed meshes are deformed on the CPU at draw() (deform.h), so
// a draw's joint matrices and morph weights need only live for the call.
// memory() reports the bytes each mode holds (docs/MEMORY.md).
//
// Stats: `draws` counts every draw; `triangles_submitted` and
// `triangles_rasterized` count triangles only (a line or point draw adds
// nothing to them); `pixels_written` counts the pixels of every topology.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "runtime/backend/backend.h"
#include "runtime/backend/rotation.h"

namespace facet::soft {

enum class Visibility : std::uint8_t { full = 0, band, scanline };

// A finished band: rows [y, y + lines) of the logical image, `width` pixels
// from column x, in the target's format: a band's pixels inside the target's
// scissor (all of its rows without one). A band with none is not flushed.
// Valid only during the call.
struct Band {
  const std::uint8_t* pixels = nullptr;
  std::int32_t stride_bytes = 0;
  std::int32_t x = 0, y = 0;  // logical pixels
  std::int32_t width = 0, lines = 0;
  PixelFormat format = PixelFormat::xrgb8888;
};

// Called once per band, never for two bands at once, but from whichever thread
// rendered it: with threads > 1, bands come in any order.
using BandFlush = void (*)(const Band& band, void* user);

// A BandFlush that copies each band to its place in a RotatedOutput (user: a
// RotatedOutput*, whose logical image the target is, origin 0): an image or a
// panel's framebuffer, turned as it says (runtime/backend/rotation.h).
void flush_to_output(const Band& band, void* user);

struct SoftBackendDesc {
  std::uint32_t max_meshes = 256;     // 0: 256
  std::uint32_t max_textures = 256;   // 0: 256
  std::uint32_t max_materials = 256;  // 0: 256
  Visibility visibility = Visibility::full;
  std::uint32_t band_lines = 16;  // band, scanline: rows per band; 0: 16
  std::uint32_t threads = 1;      // band, scanline: bands rendered at once, 1 to 16; 0: 1
  // band: the draws one frame may record, reserved at construction (more: an
  // error at end_frame); 0: as many as come, the list growing on a frame with
  // more than any before.
  std::uint32_t max_draws = 0;
  // Skinned and morphed draws (deform.h) are deformed at draw(); a recorded
  // frame (band modes, anti-aliasing) keeps each one's vertices until
  // end_frame. The vertices one such frame may deform, all its deformed draws'
  // meshes' vertex counts summed, reserved at construction in the band modes
  // (more: an error at end_frame); 0: the room grows on a frame needing more
  // than any before. Frames drawn as they go (full mode) need none of it.
  std::uint32_t max_deformed_vertices = 0;
  BandFlush flush = nullptr;  // band: required
  void* flush_user = nullptr;
  // scanline: keep each frame's polygon ids, a uint32 a pixel of the whole
  // image (polygon_id_at), for picking by id; not kept for anti-aliased frames.
  // The buffer grows on the first frame of a larger size, never per frame.
  bool keep_polygon_ids = false;
};

// The bytes the backend holds for rendering, beyond the resources themselves:
// the terms of the formula in docs/MEMORY.md, read from the buffers.
struct SoftMemory {
  std::size_t color = 0;      // band, scanline: the band colour buffers (full: the caller's target)
  std::size_t depth = 0;      // the depth buffers the backend keeps
  std::size_t vertices = 0;   // per-vertex scratch, sized by the largest mesh (more with a two-sided material)
  std::size_t triangles = 0;  // per-triangle scratch (faces drawn last), the largest mesh
  std::size_t tiles = 0;      // coarse depth tiles
  std::size_t ids = 0;        // scanline: the bands' polygon ids (and the image's, keep_polygon_ids)
  std::size_t samples = 0;    // anti-aliasing: the samples of a band (full mode: of the image)
  std::size_t draws = 0;      // band, scanline: the recorded draw list
  std::size_t pipeline = 0;   // the frame's settings and each thread's state (set-up triangle, lighting)
  std::size_t deform = 0;     // skinned and morphed draws' vertices and joint matrices (deform_arena.h)
  std::size_t total() const {
    return color + depth + vertices + triangles + tiles + ids + samples + draws + pipeline + deform;
  }
};

class SoftBackend final : public Backend {
 public:
  explicit SoftBackend(const SoftBackendDesc& desc = {});
  ~SoftBackend() override;
  SoftBackend(const SoftBackend&) = delete;
  SoftBackend& operator=(const SoftBackend&) = delete;

  const char* name() const override { return "soft"; }
  BackendStats stats() const override;

  // What the backend holds now (grown by create_mesh and the first frame of a size).
  SoftMemory memory() const;
  Visibility visibility() const;
  // Threads that render bands: the desc's, fewer where the system refused one.
  std::uint32_t threads() const;

  // Picking by polygon id (scanline mode with keep_polygon_ids, docs/PICKING.md):
  // the id of the triangle the last frame's resolve found nearest at pixel
  // (x, y) of its target, (0, 0) the top-left pixel; 0 where none is (the
  // background, a pixel only draws after the resolved ones cover, or outside
  // the target), and always 0 without keep_polygon_ids or after an
  // anti-aliased frame. The top-left fill rule decides a pixel centre on a
  // shared edge, as for the colours.
  std::uint32_t polygon_id_at(std::int32_t x, std::int32_t y) const;
  struct PolygonTriangle {
    bool found = false;
    std::uint32_t draw = 0;      // the frame's draw calls, counted from 0 in the order they came
    std::uint32_t triangle = 0;  // triangle k of the draw's mesh: indices 3k, 3k + 1, 3k + 2
  };
  // The draw and triangle a polygon id of the last frame belongs to (a clipped
  // triangle's pieces all name it); found false for 0 or an id it did not give.
  PolygonTriangle polygon_triangle(std::uint32_t id) const;
  // How many of the last frame's draws, from the first, have polygon ids: the
  // leading order-free ones (docs/PICKING.md). The draws after them (blended,
  // alpha-tested, lines and points, and every draw behind one of those) drew
  // over the resolved pixels without ids. 0 without keep_polygon_ids.
  std::uint32_t polygon_id_draws() const;

 private:
  const MeshFacts* find_mesh(MeshHandle mesh) const override;
  bool has_texture(TextureHandle texture) const override;
  const TextureFacts* find_texture_facts(TextureHandle texture) const override;
  const MaterialDesc* find_material(MaterialHandle material) const override;
  // Band modes: validate_render_target's checks, the colour pixels taken as
  // present (unused), with a flush and no depth surface.
  Status check_target(const RenderTarget& target) const override;

  Result<MeshHandle> do_create_mesh(const MeshDesc& desc) override;
  // Band modes draw at end_frame what draw() recorded: destroying a resource
  // inside such a frame is a caller's bug (FACET_CHECK).
  void do_destroy_mesh(MeshHandle mesh) override;
  // Rewrites a dynamic mesh's vertices in place, in every visibility mode; it
  // allocates nothing.
  Status do_update_mesh(MeshHandle mesh, const MeshUpdateDesc& update) override;
  Result<TextureHandle> do_create_texture(const TextureDesc& desc) override;
  void do_destroy_texture(TextureHandle texture) override;
  // Copies the texels into the texture's level 0 in place, in every visibility
  // mode (outside frames, as update_mesh); it allocates nothing.
  Status do_update_texture(TextureHandle texture, const TextureUpdateDesc& update) override;
  Result<MaterialHandle> do_create_material(const MaterialDesc& desc) override;
  void do_destroy_material(MaterialHandle material) override;
  Status do_begin_frame(const RenderTarget& target, const FrameDesc& frame) override;
  void do_draw(const DrawDesc& draw) override;
  Status do_end_frame() override;

  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace facet::soft
