// What a particle system looks like in one frame: its living particles as
// camera-facing quads (book 7.5: "always perpendicular to the viewing
// direction"), quads stretched along their on-screen velocity, or points, in
// world space, ready for a dynamic mesh (backend.h's MeshDesc::dynamic and
// update_mesh). Alpha-blended systems are ordered back to front by view depth
// (book 4.2.1's painter's algorithm, a stable radix sort, equal depths in
// birth order); additive ones need no order and stay in birth order.
//
// The buffers are sized once, by allocate(); build() allocates nothing.
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <vector>

#include "runtime/particles/particle_system.h"

namespace facet {

std::uint32_t vertices_per_particle(ParticleRenderMode mode);  // 4 (quads) or 1 (points)
std::uint32_t indices_per_particle(ParticleRenderMode mode);   // 6 (two triangles) or 1

class ParticleGeometry {
 public:
  // Room for `capacity` particles drawn as `mode`; the indices (fixed: quad q
  // is vertices 4q..4q+3 as triangles 0 1 2, 0 2 3) are built here.
  void allocate(std::uint32_t capacity, ParticleRenderMode mode);

  // The system's particles seen through `view` (world -> view, rigid): fills
  // the vertex arrays and returns how many vertices were written.
  std::uint32_t build(const ParticleSystem& system, const glm::mat4& view);

  std::uint32_t vertex_capacity() const { return static_cast<std::uint32_t>(colors_.size() / 4); }
  std::uint32_t index_count(std::uint32_t vertices) const;  // indices that draw `vertices`
  const float* positions() const { return positions_.data(); }
  const float* colors() const { return colors_.data(); }
  const float* texcoords() const { return texcoords_.data(); }
  const std::vector<std::uint16_t>& indices16() const { return indices16_; }  // when vertices fit 16 bits
  const std::vector<std::uint32_t>& indices32() const { return indices32_; }  // otherwise
  // The particle order of the last build (indices into the pool), for tests.
  const std::vector<std::uint32_t>& order() const { return order_; }
  std::size_t bytes() const;

 private:
  void sort_back_to_front(const ParticleSystem& system, const glm::mat4& view);
  void write_quad(std::uint32_t slot, const glm::vec3 corner[4], const glm::vec4& uv_box, const glm::vec4& color);

  ParticleRenderMode mode_ = ParticleRenderMode::billboard;
  std::vector<float> positions_, colors_, texcoords_;
  std::vector<std::uint16_t> indices16_;
  std::vector<std::uint32_t> indices32_;
  std::vector<std::uint32_t> order_, order_scratch_;
  std::vector<std::uint32_t> keys_, keys_scratch_;
};

}  // namespace facet
