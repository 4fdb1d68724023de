#include "runtime/particles/particle_geometry.h"

#include <algorithm>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "runtime/math/trig.h"

namespace facet {
namespace {

// A float's bits reordered so that unsigned order is numeric order.
std::uint32_t sortable_bits(float value) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return (bits & 0x80000000u) ? ~bits : bits | 0x80000000u;
}

glm::vec4 clamped_color(const rvec4& c) { return glm::clamp(to_float(c), glm::vec4(0.0f), glm::vec4(1.0f)); }

// The texcoord box (u0, v0, u1, v1) of atlas frame `frame`, left to right then
// top to bottom (texcoord v 0 is the image's top row).
glm::vec4 atlas_box(const ParticleRenderDesc& render, std::uint32_t frame) {
  const std::uint32_t columns = std::max(1u, render.atlas_columns), rows = std::max(1u, render.atlas_rows);
  const std::uint32_t f = frame % (columns * rows);
  const float u0 = static_cast<float>(f % columns) / static_cast<float>(columns);
  const float v0 = static_cast<float>(f / columns) / static_cast<float>(rows);
  return {u0, v0, u0 + 1.0f / static_cast<float>(columns), v0 + 1.0f / static_cast<float>(rows)};
}

// A stretched quad's axes: y along the velocity seen on screen, x across it,
// the tail stretch x speed behind. False when the particle moves (nearly)
// along the viewing direction: it is then drawn as a billboard.
bool stretched_axes(const glm::vec3& velocity, const glm::vec3& back, float stretch, glm::vec3& axis_x,
                    glm::vec3& axis_y, glm::vec3& tail) {
  const glm::vec3 on_screen = velocity - back * glm::dot(velocity, back);
  const float speed = glm::length(on_screen);
  if (speed <= 1e-6f) return false;
  axis_y = on_screen / speed;
  axis_x = glm::cross(axis_y, back);
  tail = -axis_y * (stretch * glm::length(velocity));
  return true;
}

}  // namespace

std::uint32_t vertices_per_particle(ParticleRenderMode mode) { return mode == ParticleRenderMode::points ? 1 : 4; }
std::uint32_t indices_per_particle(ParticleRenderMode mode) { return mode == ParticleRenderMode::points ? 1 : 6; }

void ParticleGeometry::allocate(std::uint32_t capacity, ParticleRenderMode mode) {
  mode_ = mode;
  const std::uint32_t vertices = capacity * vertices_per_particle(mode);
  positions_.assign(std::size_t{vertices} * 3, 0.0f);
  colors_.assign(std::size_t{vertices} * 4, 0.0f);
  texcoords_.assign(std::size_t{vertices} * 2, 0.0f);
  order_.assign(capacity, 0);
  order_scratch_.assign(capacity, 0);
  keys_.assign(capacity, 0);
  keys_scratch_.assign(capacity, 0);
  std::vector<std::uint32_t> indices;
  indices.reserve(std::size_t{capacity} * indices_per_particle(mode));
  for (std::uint32_t q = 0; q < capacity; ++q) {
    if (mode == ParticleRenderMode::points) {
      indices.push_back(q);
      continue;
    }
    const std::uint32_t v = q * 4;
    for (std::uint32_t corner : {0u, 1u, 2u, 0u, 2u, 3u}) indices.push_back(v + corner);
  }
  indices16_.clear();
  indices32_.clear();
  if (vertices <= 0x10000u) {
    indices16_.assign(indices.begin(), indices.end());
  } else {
    indices32_ = std::move(indices);
  }
}

std::uint32_t ParticleGeometry::index_count(std::uint32_t vertices) const {
  return vertices / vertices_per_particle(mode_) * indices_per_particle(mode_);
}

// Four 8-bit passes of a stable LSD radix sort on the view depth: farthest
// (most negative view z) first, equal depths in birth order.
void ParticleGeometry::sort_back_to_front(const ParticleSystem& system, const glm::mat4& view) {
  const ParticlePool& pool = system.pool();
  const bool local = system.desc().space == ParticleSpace::local;
  const glm::mat4 to_view = local ? view * system.emitter_world() : view;
  const glm::vec4 row(to_view[0][2], to_view[1][2], to_view[2][2], to_view[3][2]);
  const std::uint32_t n = pool.count;
  for (std::uint32_t i = 0; i < n; ++i) {
    const glm::vec3 p = to_float(pool.position[i]);
    const float depth = row.x * p.x + row.y * p.y + row.z * p.z + row.w;
    keys_[i] = sortable_bits(depth);
    order_[i] = i;
  }
  std::uint32_t counts[256];
  for (int shift = 0; shift < 32; shift += 8) {
    std::fill(std::begin(counts), std::end(counts), 0u);
    for (std::uint32_t i = 0; i < n; ++i) ++counts[(keys_[i] >> shift) & 0xFFu];
    std::uint32_t sum = 0;
    for (std::uint32_t& c : counts) {
      const std::uint32_t here = c;
      c = sum;
      sum += here;
    }
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t slot = counts[(keys_[i] >> shift) & 0xFFu]++;
      keys_scratch_[slot] = keys_[i];
      order_scratch_[slot] = order_[i];
    }
    std::swap(keys_, keys_scratch_);
    std::swap(order_, order_scratch_);
  }
}

void ParticleGeometry::write_quad(std::uint32_t slot, const glm::vec3 corner[4], const glm::vec4& uv_box,
                                  const glm::vec4& color) {
  const glm::vec2 uv[4] = {{uv_box.x, uv_box.w}, {uv_box.z, uv_box.w}, {uv_box.z, uv_box.y}, {uv_box.x, uv_box.y}};
  for (std::uint32_t k = 0; k < 4; ++k) {
    const std::size_t v = std::size_t{slot} * 4 + k;
    std::memcpy(&positions_[v * 3], &corner[k], sizeof(float) * 3);
    std::memcpy(&colors_[v * 4], &color, sizeof(float) * 4);
    std::memcpy(&texcoords_[v * 2], &uv[k], sizeof(float) * 2);
  }
}

std::uint32_t ParticleGeometry::build(const ParticleSystem& system, const glm::mat4& view) {
  const ParticlePool& pool = system.pool();
  const ParticleRenderDesc& render = system.desc().render;
  const std::uint32_t n = std::min<std::uint32_t>(pool.count, static_cast<std::uint32_t>(order_.size()));
  if (render.blend == ParticleBlend::alpha) {
    sort_back_to_front(system, view);
  } else {
    for (std::uint32_t i = 0; i < n; ++i) order_[i] = i;
  }
  const bool local = system.desc().space == ParticleSpace::local;
  const glm::mat4 world = local ? system.emitter_world() : glm::mat4(1.0f);
  const glm::mat3 basis(world);
  // The camera's axes in world space: the rows of the view's rotation.
  const glm::vec3 right(view[0][0], view[1][0], view[2][0]);
  const glm::vec3 up(view[0][1], view[1][1], view[2][1]);
  const glm::vec3 back(view[0][2], view[1][2], view[2][2]);
  for (std::uint32_t slot = 0; slot < n; ++slot) {
    const std::uint32_t i = order_[slot];
    const glm::vec3 centre = glm::vec3(world * glm::vec4(to_float(pool.position[i]), 1.0f));
    const glm::vec4 color = clamped_color(pool.color[i]);
    if (mode_ == ParticleRenderMode::points) {
      std::memcpy(&positions_[std::size_t{slot} * 3], &centre, sizeof(float) * 3);
      std::memcpy(&colors_[std::size_t{slot} * 4], &color, sizeof(float) * 4);
      continue;
    }
    const float s = to_float(pool.size[i]);
    glm::vec3 axis_x, axis_y;
    glm::vec3 tail(0.0f);
    const bool stretched =
        mode_ == ParticleRenderMode::stretched &&
        stretched_axes(basis * to_float(pool.velocity[i]), back, render.stretch, axis_x, axis_y, tail);
    if (!stretched) {  // a billboard turned by the particle's rotation
      const float angle = to_float(pool.rotation[i]);
      const float c = math::cos(angle), sn = math::sin(angle);
      axis_x = right * c + up * sn;
      axis_y = up * c - right * sn;
    }
    const glm::vec3 x = axis_x * s, y = axis_y * s;
    const glm::vec3 corner[4] = {centre - x - y + tail, centre + x - y + tail, centre + x + y, centre - x + y};
    write_quad(slot, corner, atlas_box(render, pool.frame[i]), color);
  }
  return n * vertices_per_particle(mode_);
}

std::size_t ParticleGeometry::bytes() const {
  return (positions_.size() + colors_.size() + texcoords_.size()) * sizeof(float) +
         indices16_.size() * sizeof(std::uint16_t) +
         (indices32_.size() + order_.size() + order_scratch_.size() + keys_.size() + keys_scratch_.size()) *
             sizeof(std::uint32_t);
}

}  // namespace facet
