// facet::null: a backend that records what it is given and draws nothing. The
// front end's tests run on it, and it shows the backend contract at a glance:
// resource pools, frame brackets, and the flat draw records a renderer receives.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/backend/backend.h"
#include "runtime/backend/validate.h"
#include "runtime/core/handle_pool.h"

namespace facet::null {

struct NullBackendDesc {
  std::uint32_t max_meshes = 256;
  std::uint32_t max_textures = 256;
  std::uint32_t max_materials = 256;
  std::uint32_t max_recorded_draws = 4096;  // draws beyond this are counted, not recorded
};

class NullBackend final : public Backend {
 public:
  // What a mesh was created with (the contract's facts of it), and its updates.
  struct MeshInfo : MeshFacts {
    std::uint32_t updates = 0;                   // update_mesh calls that succeeded
    std::uint32_t last_update_vertex_count = 0;  // the last such call's vertex_count
  };
  // What a texture was created with (the contract's facts of it), and its updates.
  struct TextureInfo : TextureFacts {
    std::uint32_t updates = 0;  // update_texture calls that succeeded
  };

  explicit NullBackend(const NullBackendDesc& desc = {});
  const char* name() const override { return "null"; }

  // As the soft backend counts: triangles_* count triangles only.
  BackendStats stats() const override { return stats_; }

  // What the last frame received, for tests.
  const std::vector<DrawDesc>& recorded_draws() const { return draws_; }
  const FrameDesc& recorded_frame() const { return frame_; }
  const RenderTarget& recorded_target() const { return target_; }
  std::uint32_t frames_ended() const { return frames_ended_; }
  std::uint32_t live_meshes() const { return meshes_.size(); }
  std::uint32_t live_textures() const { return textures_.size(); }
  std::uint32_t live_materials() const { return materials_.size(); }
  // What a live mesh was created with and its updates, or nullptr.
  const MeshInfo* mesh_info(MeshHandle mesh) const { return meshes_.get(mesh.id); }
  // What a live texture was created with and its updates, or nullptr.
  const TextureInfo* texture_info(TextureHandle texture) const { return textures_.get(texture.id); }
  // The descriptor a live material was created with, or nullptr (its label
  // pointer is the caller's and may be gone).
  const MaterialDesc* material_desc(MaterialHandle material) const { return materials_.get(material.id); }

 private:
  const MeshFacts* find_mesh(MeshHandle mesh) const override { return meshes_.get(mesh.id); }
  bool has_texture(TextureHandle texture) const override { return textures_.get(texture.id) != nullptr; }
  const TextureFacts* find_texture_facts(TextureHandle texture) const override { return textures_.get(texture.id); }
  const MaterialDesc* find_material(MaterialHandle material) const override { return materials_.get(material.id); }

  Result<MeshHandle> do_create_mesh(const MeshDesc& desc) override;
  void do_destroy_mesh(MeshHandle mesh) override { meshes_.erase(mesh.id); }
  // Counts the update; there are no vertices to rewrite.
  Status do_update_mesh(MeshHandle mesh, const MeshUpdateDesc& update) override;
  Result<TextureHandle> do_create_texture(const TextureDesc& desc) override;
  void do_destroy_texture(TextureHandle texture) override { textures_.erase(texture.id); }
  // Counts the update; there are no texels to rewrite.
  Status do_update_texture(TextureHandle texture, const TextureUpdateDesc& update) override;
  Result<MaterialHandle> do_create_material(const MaterialDesc& desc) override;
  void do_destroy_material(MaterialHandle material) override { materials_.erase(material.id); }
  Status do_begin_frame(const RenderTarget& target, const FrameDesc& frame) override;
  void do_draw(const DrawDesc& draw) override;
  Status do_end_frame() override;

  HandlePool<MeshInfo> meshes_;
  HandlePool<TextureInfo> textures_;
  HandlePool<MaterialDesc> materials_;
  std::vector<DrawDesc> draws_;
  std::uint32_t max_recorded_draws_;
  FrameDesc frame_;
  RenderTarget target_;
  BackendStats stats_;
  std::uint32_t frames_ended_ = 0;
};

}  // namespace facet::null
