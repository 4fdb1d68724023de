// facet::soft: the software scanline renderer behind the backend contract.
// Integer per pixel from the snapped vertex on (book 4.2), facet::real per vertex.
// Draws triangle lists, 1-pixel lines (line_rasterizer.h) and 1-pixel points
// (point_rasterizer.h) through the same vertex stage, clipping and depth test.
// Resources live in fixed-capacity pools sized here; rendering a frame allocates
// nothing once the first frame has sized the internal depth buffer and scratch.
//
// Stats: `draws` counts every draw; `triangles_submitted` and
// `triangles_rasterized` count triangles only (a line or point draw adds
// nothing to them); `pixels_written` counts the pixels of every topology.
#pragma once

#include <cstdint>
#include <memory>

#include "runtime/render/backend.h"

namespace facet::soft {

struct SoftBackendDesc {
  std::uint32_t max_meshes = 256;     // 0: 256
  std::uint32_t max_textures = 256;   // 0: 256
  std::uint32_t max_materials = 256;  // 0: 256
};

class SoftBackend final : public Backend {
 public:
  explicit SoftBackend(const SoftBackendDesc& desc = {});
  ~SoftBackend() override;
  SoftBackend(const SoftBackend&) = delete;
  SoftBackend& operator=(const SoftBackend&) = delete;

  const char* name() const override { return "soft"; }

  Result<MeshHandle> create_mesh(const MeshDesc& desc) override;
  void destroy_mesh(MeshHandle mesh) override;
  Result<TextureHandle> create_texture(const TextureDesc& desc) override;
  void destroy_texture(TextureHandle texture) override;
  Result<MaterialHandle> create_material(const MaterialDesc& desc) override;
  void destroy_material(MaterialHandle material) override;

  Status begin_frame(const RenderTarget& target, const FrameDesc& frame) override;
  void draw(const DrawDesc& draw) override;
  Status end_frame() override;

  BackendStats stats() const override;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace facet::soft
