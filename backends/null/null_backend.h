// facet::null: a backend that records what it is given and draws nothing. The
// front end's tests run on it, and it shows the backend contract at a glance:
// resource pools, frame brackets, and the flat draw records a renderer receives.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/backend/backend.h"
#include "runtime/core/handle_pool.h"

namespace facet {

struct NullBackendDesc {
  std::uint32_t max_meshes = 256;
  std::uint32_t max_textures = 256;
  std::uint32_t max_materials = 256;
  std::uint32_t max_recorded_draws = 4096;  // draws beyond this are counted, not recorded
};

class NullBackend final : public Backend {
 public:
  struct MeshInfo {
    std::uint32_t vertex_count = 0;
    std::uint32_t index_count = 0;
    PrimitiveTopology topology = PrimitiveTopology::triangles;
    std::uint32_t joint_count = 0;  // skinned: its joints
    std::uint32_t morph_targets = 0;
    bool dynamic = false;
    std::string label;  // MeshDesc::label, kept for update_mesh's errors; empty: none
    std::uint32_t updates = 0;                   // update_mesh calls that succeeded
    std::uint32_t last_update_vertex_count = 0;  // the last such call's vertex_count
  };

  explicit NullBackend(const NullBackendDesc& desc = {});
  const char* name() const override { return "null"; }

  Result<MeshHandle> create_mesh(const MeshDesc& desc) override;
  void destroy_mesh(MeshHandle mesh) override;
  // Checks and counts the update; there are no vertices to rewrite.
  Status update_mesh(MeshHandle mesh, const MeshUpdateDesc& update) override;
  Result<TextureHandle> create_texture(const TextureDesc& desc) override;
  void destroy_texture(TextureHandle texture) override;
  Result<MaterialHandle> create_material(const MaterialDesc& desc) override;
  void destroy_material(MaterialHandle material) override;

  Status begin_frame(const RenderTarget& target, const FrameDesc& frame) override;
  void draw(const DrawDesc& draw) override;
  Status end_frame() override;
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
  // The descriptor a live material was created with, or nullptr (its label
  // pointer is the caller's and may be gone).
  const MaterialDesc* material_desc(MaterialHandle material) const { return materials_.get(material.id); }

 private:
  HandlePool<MeshInfo> meshes_;
  HandlePool<TextureDesc> textures_;
  HandlePool<MaterialDesc> materials_;
  std::vector<DrawDesc> draws_;
  std::uint32_t max_recorded_draws_;
  FrameDesc frame_;
  RenderTarget target_;
  BackendStats stats_;
  bool in_frame_ = false;
  std::uint32_t frames_ended_ = 0;
};

}  // namespace facet
