// The particle systems' part of a frame, for the render front end (front_end.h):
// per system a dynamic mesh of its capacity (backend.h's MeshDesc::dynamic), a
// material and the geometry buffers (runtime/particles/particle_geometry.h),
// all made at upload. Each frame, before begin_frame, every visible system's
// quads are built for the camera and written with update_mesh; the front end
// then draws them among its blended draws, back to front by their bounds.
//
// Materials follow book 7.5: unlit, texel x particle colour, alpha or additive
// blending, depth tested but not written, both faces drawn.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "runtime/backend/backend.h"
#include "runtime/core/error.h"
#include "runtime/particles/particle_geometry.h"
#include "runtime/particles/scene_particles.h"
#include "runtime/scene/bounds.h"

namespace facet {

class ParticleDraws {
 public:
  // Makes each system's mesh and material; `textures` are the scene's
  // uploaded textures (a desc's render.texture indexes them). The systems
  // must outlive the upload and keep their number. The backend's error, or
  // invalid_argument for a texture index out of range; nothing stays then.
  Status upload(Backend& backend, const SceneParticles& particles, std::span<const TextureHandle> textures);
  void release(Backend& backend);

  // Builds and writes every system that has particles and is inside the
  // frustum (outside a frame). visible() then lists them.
  Status prepare(Backend& backend, const glm::mat4& view, const Frustum& frustum);

  struct Visible {
    std::uint32_t system = 0;
    float depth = 0;  // view depth of its bounds' centre
  };
  std::span<const Visible> visible() const { return {visible_.data(), visible_count_}; }
  DrawDesc draw(std::uint32_t system) const;
  std::uint32_t count() const { return static_cast<std::uint32_t>(systems_.size()); }
  std::uint32_t culled() const { return culled_; }
  std::size_t bytes() const;  // the geometry buffers

 private:
  struct System {
    const ParticleSystem* system = nullptr;
    ParticleGeometry geometry;
    MeshHandle mesh;
    MaterialHandle material;
    std::uint32_t index_count = 0;  // the last prepare's
  };
  Status upload_system(Backend& backend, System& s, std::span<const TextureHandle> textures);

  std::vector<System> systems_;
  std::vector<Visible> visible_;
  std::uint32_t visible_count_ = 0;
  std::uint32_t culled_ = 0;
  TextureHandle sprite_;  // the soft dot, made when a system uses it
};

}  // namespace facet
