#include "runtime/particles/particle_pool.h"

#include "runtime/core/check.h"

namespace facet {

void ParticlePool::allocate(std::uint32_t n) {
  capacity = n;
  count = 0;
  position.assign(n, rvec3(real(0)));
  velocity.assign(n, rvec3(real(0)));
  acceleration.assign(n, rvec3(real(0)));
  age.assign(n, 0);
  life.assign(n, 1);
  size.assign(n, real(0));
  base_size.assign(n, real(0));
  rotation.assign(n, real(0));
  spin.assign(n, real(0));
  color.assign(n, rvec4(real(1)));
  base_color.assign(n, rvec4(real(1)));
  frame.assign(n, 0);
  dead.assign(n, 0);
}

void ParticlePool::move(std::uint32_t from, std::uint32_t to) {
  position[to] = position[from];
  velocity[to] = velocity[from];
  age[to] = age[from];
  life[to] = life[from];
  size[to] = size[from];
  base_size[to] = base_size[from];
  rotation[to] = rotation[from];
  spin[to] = spin[from];
  color[to] = color[from];
  base_color[to] = base_color[from];
  frame[to] = frame[from];
  dead[to] = dead[from];
}

void ParticlePool::drop_front(std::uint32_t n) {
  FACET_CHECK(n <= count, "drop_front: more particles than living");
  for (std::uint32_t i = n; i < count; ++i) move(i, i - n);
  count -= n;
}

void ParticlePool::remove_dead() {
  std::uint32_t kept = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    if (dead[i]) continue;
    if (kept != i) move(i, kept);
    ++kept;
  }
  count = kept;
}

std::size_t ParticlePool::bytes() const {
  const std::size_t vec3s = position.size() + velocity.size() + acceleration.size();
  const std::size_t reals = size.size() + base_size.size() + rotation.size() + spin.size();
  return vec3s * sizeof(rvec3) + reals * sizeof(real) + (color.size() + base_color.size()) * sizeof(rvec4) +
         (age.size() + life.size()) * sizeof(std::int32_t) + frame.size() * sizeof(std::uint16_t) + dead.size();
}

}  // namespace facet
