// One renderer of draws into one target: the software pipeline from a DrawDesc
// to pixels (vertex stage, clipping, snapping, set-up, spans), with the scratch
// it needs. The backend keeps one in full mode and one per thread in band mode
// (soft_backend.h). Contexts share only the resources and the frame's settings,
// which they read and never write while a frame renders: the render function is
// re-entrant (book 5.4), each thread with its own scratch.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "backends/soft/deform.h"
#include "backends/soft/depth_tiles.h"
#include "backends/soft/pixel_lighting.h"
#include "backends/soft/raster_target.h"
#include "backends/soft/raster_types.h"
#include "backends/soft/snap.h"
#include "backends/soft/soft_mesh.h"
#include "backends/soft/soft_texture.h"
#include "backends/soft/span_rasterizer.h"
#include "backends/soft/triangle_setup.h"
#include "backends/soft/vertex_stage.h"
#include "runtime/backend/backend.h"
#include "runtime/core/handle_pool.h"

namespace facet::soft {

// What every draw reads: the backend's resource pools.
struct SoftResources {
  HandlePool<SoftMesh> meshes;
  HandlePool<SoftTexture> textures;
  HandlePool<MaterialDesc> materials;
};

// The frame's settings, fixed by begin_frame for every context.
struct FrameSettings {
  CameraDesc camera;
  FrameLights lights;
  ShadingOverride shading_override = ShadingOverride::none;
  ClearDesc clear;
  SnapViewport viewport;  // logical pixels, the whole image's
  real guard = real(1);   // guard band half-extent in NDC units (clipper.h)
};

// The bytes a context holds, by what they are for.
struct ContextMemory {
  std::size_t vertices = 0;   // per-vertex scratch of the largest mesh
  std::size_t triangles = 0;  // the per-triangle list of faces drawn last
  std::size_t tiles = 0;      // depth_tiles.h
  std::size_t depth = 0;      // an own depth buffer (the target gave none)
  std::size_t band = 0;       // band mode: the band's colour buffer
  std::size_t ids = 0;        // scanline mode: the band's polygon ids
  std::size_t samples = 0;    // anti-aliasing: the band's (or image's) samples
  std::size_t pipeline = 0;   // the context itself: set-up triangle, lighting, target, counters
};

// Polygon ids a triangle takes: its own and those of the triangles clipping
// may cut it into (a fan of at most max_clip_vertices - 2).
constexpr std::uint32_t ids_per_triangle = 8;

class RasterContext {
 public:
  // bands: the context draws bands of the image (band and scanline modes, or
  // anti-aliasing), and lights only the vertices a band's triangles use.
  RasterContext(const SoftResources& resources, const FrameSettings& frame, bool bands)
      : res_(resources), frame_(frame), bands_(bands) {}

  // Scratch for drawing a mesh of this many vertices and triangles; back_sides:
  // with its vertices' back colours too (two-sided Gouraud lighting).
  void reserve_mesh(std::uint32_t vertices, std::uint32_t triangles, bool back_sides);

  // Resolves `target` (already validated) for the draws that follow and clears
  // it as the frame says; `viewport` is the logical viewport. Grows the own depth
  // buffer when the target has none, on the first frame of a larger size.
  // polygon_ids: with a cleared polygon id buffer of the target's size, for
  // the passes of scanline mode. samples: the target holds k x k samples a
  // pixel (anti-aliasing), so lines and points are drawn k samples wide.
  void begin(const RenderTarget& target, const Rect& viewport, bool polygon_ids = false, int samples = 1);

  // Band mode: a colour buffer for `lines` rows of `width` pixels of `format`,
  // kept and grown only when too small.
  std::uint8_t* band_buffer(std::int32_t width, std::int32_t lines, PixelFormat format);
  // Anti-aliasing: the buffer for `lines` rows of `width` samples, kept and
  // grown only when too small.
  std::uint8_t* sample_buffer(std::int32_t width, std::int32_t lines, PixelFormat format);

  // What a recorded frame's bands need (band modes, or any anti-aliased frame).
  struct BandSize {
    std::int32_t width = 0, lines = 0;  // pixels
    PixelFormat format = PixelFormat::xrgb8888;
    DepthFormat depth = DepthFormat::d32;
    int samples = 1;           // per axis
    bool band_output = false;  // a band buffer in the target's format (else the resolve writes the target)
    bool polygon_ids = false;
  };
  // Every buffer a band of this size needs, sized before the threads start,
  // so that a thread's first band allocates nothing either.
  void reserve_band(const BandSize& size);

  // pass: how its fragments are tested and coloured (VisibilityPass); its
  // triangles' polygon ids start at id_base, ids_per_triangle apart in index
  // order (resolve and shade). deformed: a deformed draw's positions and
  // normals, read in place of the mesh's (its face normals then come from
  // them); the draw's joint matrices and morph weights are not read.
  void draw(const DrawDesc& draw, VisibilityPass pass = VisibilityPass::draw, std::uint32_t id_base = 0,
            const DeformedVertices& deformed = {});

  const BackendStats& stats() const { return stats_; }
  ContextMemory memory() const;
  // Scanline mode: the current band's polygon ids, a row of the target's width
  // a line (null when begin gave none).
  const std::uint32_t* polygon_ids() const { return target_.ids ? ids_.data() : nullptr; }

 private:
  struct Sides;  // a draw's two-sided lighting

  template <int Count>
  void snap_unclipped(const std::uint32_t* idx, const std::vector<ScreenVertex>& from, SnappedVertex* out) const;
  [[gnu::always_inline]] bool shows_back(const std::uint32_t idx[3], const Sides& sides) const;
  void draw_triangle(const std::uint32_t idx[3], const TriangleRasterizer& rasterize, const RasterState& raster,
                     CullMode cull, bool back, std::uint32_t id);
  void raster_polygon(const SnappedVertex* poly, int count, const TriangleRasterizer& rasterize,
                      const RasterState& raster, CullMode cull, std::uint32_t id);
  void draw_triangles(const MeshView& mesh, std::uint32_t first, std::uint32_t count, const DrawTransform& t,
                      RasterState& raster, CullMode cull, const Sides& sides);
  [[gnu::always_inline]] void draw_mesh_triangle(const MeshView& mesh, std::uint32_t i, const std::uint32_t idx[3],
                                                 const DrawTransform& t, const TriangleRasterizer& rasterize,
                                                 RasterState& raster, CullMode cull, bool back);
  std::int32_t sample_offset(int i) const;
  bool covers_every_row() const;
  bool needs_triangle(const std::uint32_t idx[3]) const;
  void prepare_band_vertices(const MeshView& mesh, std::uint32_t first, std::uint32_t count, const DrawTransform& t,
                             VertexLighting lighting, bool back_colors, int read_varyings, bool positions_kept);
  void draw_line(const std::uint32_t idx[2], const RasterState& raster);
  void draw_lines(const MeshView& mesh, std::uint32_t first, std::uint32_t count, RasterState& raster);
  void draw_points(const MeshView& mesh, std::uint32_t first, std::uint32_t count, const RasterState& raster);

  const SoftResources& res_;
  const FrameSettings& frame_;
  const bool bands_;

  // Scratch sized when meshes are created, never per frame.
  std::vector<ClipVertex> clip_vertices_;
  std::vector<std::uint8_t> outcodes_;
  std::vector<std::uint8_t> needed_;                // bands: the vertices of the band's triangles
  std::vector<ScreenVertex> screen_vertices_;       // snapped once per draw, for vertices that need no clipping
  std::vector<rvec4> back_colors_;                  // Gouraud two-sided lighting: each vertex's colour on back faces
  std::vector<ScreenVertex> back_screen_vertices_;  // the same snapped once per draw, for unclipped vertices
  std::vector<std::uint32_t> later_triangles_;      // draw_triangles: the first index of each triangle drawn last
  DepthTiles depth_tiles_;               // draw_triangles: the depth over the triangles drawn last, reserved per frame
  std::vector<std::uint8_t> own_depth_;  // grows on the first frame of a larger target
  std::vector<std::uint8_t> band_;       // band mode's colour rows
  std::vector<std::uint32_t> ids_;       // scanline mode's polygon ids
  std::vector<std::uint8_t> samples_buffer_;  // anti-aliasing's samples
  int samples_ = 1;                           // per axis, in the current target
  std::uint32_t id_base_ = 0;                 // the current draw's first polygon id
  std::uint32_t first_index_ = 0;             // and its first index
  // Bands: the draw whose positions, outcodes and needed vertices the scratch
  // holds for this band (prepare_band_vertices); null when it holds all of a draw's.
  const DrawDesc* positions_of_ = nullptr;

  PixelLighting pixel_lighting_;  // the current draw's, when it is lit per pixel
  RasterTarget target_;
  BackendStats stats_;
  TriangleSetup triangle_;  // draw_triangle's, reused
};

}  // namespace facet::soft
