// The presets of presets.h: data only, each built field by field from the
// desc's defaults (runtime/scene/particle_desc.h).
#include "runtime/particles/presets.h"

#include <array>
#include <initializer_list>
#include <iterator>
#include <vector>

namespace facet {
namespace {

constexpr float two_pi = 6.28318531f;
constexpr glm::vec4 white = {1, 1, 1, 1};

ColorOverLifeAffector color_over_life(std::initializer_list<ColorStop> stops) {
  return {std::vector<ColorStop>(stops)};
}
SizeOverLifeAffector size_over_life(std::initializer_list<SizeStop> stops) { return {std::vector<SizeStop>(stops)}; }

ParticleSystemDesc fireworks() {
  ParticleSystemDesc d;
  d.label = "fireworks";
  d.capacity = 32;
  d.seed = 0x66697265776f726bu;
  d.emitter.shape = SphereShape{0.05f, true};
  d.emitter.bursts = {Burst{0.0f, 28, 0, 3.5f}};  // forever, all dead before the next
  d.emitter.speed = {6.0f, 9.0f};
  d.emitter.life = {2.0f, 3.0f};
  d.emitter.size = {0.1f, 0.15f};
  d.emitter.color = {{1.0f, 0.9f, 0.5f, 1.0f}, {1.0f, 0.55f, 0.25f, 1.0f}};
  // Light sparks: strong drag, so the shell spreads to about speed / 2 = 3-4.5 m
  // and then sinks at no more than 9.81 / 2 = 4.9 m/s.
  d.affectors = {
      GravityAffector{}, DragAffector{2.0f},
      color_over_life({{0.0f, white}, {0.5f, {1.0f, 0.8f, 0.6f, 1.0f}}, {1.0f, {0.35f, 0.12f, 0.05f, 0.0f}}})};
  d.render.blend = ParticleBlend::additive;
  return d;
}

ParticleSystemDesc flame() {
  ParticleSystemDesc d;
  d.label = "flame";
  d.capacity = 256;
  d.seed = 0x666c616d65u;
  d.emitter.shape = ConeShape{0.2f, 0.12f};
  d.emitter.rate = 100.0f;
  d.emitter.speed = {0.3f, 0.6f};
  d.emitter.life = {1.0f, 2.0f};
  d.emitter.size = {0.08f, 0.14f};
  d.emitter.rotation = {0.0f, two_pi};
  d.emitter.spin = {-1.0f, 1.0f};
  d.affectors = {TurbulenceAffector{0.5f, 2.0f, 1.0f, 2}, size_over_life({{0.0f, 1.0f}, {1.0f, 0.25f}}),
                 color_over_life({{0.0f, {1.0f, 0.95f, 0.75f, 1.0f}},
                                  {0.35f, {1.0f, 0.55f, 0.12f, 0.85f}},
                                  {1.0f, {0.75f, 0.08f, 0.02f, 0.0f}}})};
  d.render.blend = ParticleBlend::additive;
  return d;
}

ParticleSystemDesc fountain() {
  ParticleSystemDesc d;
  d.label = "fountain";
  d.capacity = 1024;
  d.seed = 0x666f756e7461696eu;
  d.emitter.shape = ConeShape{0.12f, 0.03f};
  d.emitter.rate = 350.0f;
  d.emitter.speed = {5.5f, 6.5f};
  d.emitter.life = {2.0f, 2.5f};
  d.emitter.size = {0.02f, 0.035f};
  d.emitter.color = {{0.55f, 0.75f, 1.0f, 0.6f}, {0.75f, 0.9f, 1.0f, 0.85f}};
  PlaneCollisionAffector ground;
  ground.restitution = 0.4f;
  ground.friction = 0.2f;
  d.affectors = {GravityAffector{}, ground,
                 color_over_life({{0.0f, white}, {0.8f, white}, {1.0f, {1.0f, 1.0f, 1.0f, 0.0f}}})};
  return d;
}

ParticleSystemDesc smoke() {
  ParticleSystemDesc d;
  d.label = "smoke";
  d.capacity = 256;
  d.seed = 0x736d6f6b65u;
  d.emitter.shape = ConeShape{0.3f, 0.2f};
  d.emitter.rate = 30.0f;
  d.emitter.speed = {0.2f, 0.4f};
  d.emitter.life = {4.0f, 6.0f};
  d.emitter.size = {0.12f, 0.2f};
  d.emitter.rotation = {0.0f, two_pi};
  d.emitter.spin = {-0.4f, 0.4f};
  d.emitter.color = {{0.42f, 0.42f, 0.42f, 0.55f}, {0.6f, 0.6f, 0.6f, 0.55f}};
  // Buoyancy up against the wind's pull towards still vertical air: it settles
  // at 0.25 / 0.4 = 0.625 m/s upward while the wind carries it sideways.
  d.affectors = {GravityAffector{{0.0f, 0.25f, 0.0f}}, WindAffector{{0.6f, 0.0f, 0.15f}, 0.4f},
                 TurbulenceAffector{0.3f, 0.8f, 0.3f, 2}, size_over_life({{0.0f, 1.0f}, {1.0f, 4.0f}}),
                 color_over_life({{0.0f, {1.0f, 1.0f, 1.0f, 0.0f}}, {0.1f, white}, {1.0f, {1.0f, 1.0f, 1.0f, 0.0f}}})};
  return d;
}

ParticleSystemDesc snow() {
  ParticleSystemDesc d;
  d.label = "snow";
  d.capacity = 1024;
  d.seed = 0x736e6f77u;
  d.emitter.shape = BoxShape{{4.0f, 0.1f, 4.0f}};
  d.emitter.rate = 120.0f;
  d.emitter.speed = {0.0f, 0.0f};
  d.emitter.life = {6.0f, 8.0f};
  d.emitter.size = {0.015f, 0.03f};
  d.emitter.rotation = {0.0f, two_pi};
  d.emitter.color = {{1.0f, 1.0f, 1.0f, 0.9f}, white};
  // Gravity against a strong drag: a terminal speed of 9.81 / 9 = 1.09 m/s.
  PlaneCollisionAffector ground;
  ground.kill = true;
  d.affectors = {GravityAffector{}, DragAffector{9.0f}, TurbulenceAffector{1.5f, 0.5f, 0.2f, 2}, ground};
  return d;
}

ParticleSystemDesc sparks() {
  ParticleSystemDesc d;
  d.label = "sparks";
  d.capacity = 256;
  d.seed = 0x737061726b73u;
  d.emitter.shape = ConeShape{0.7f, 0.0f};
  d.emitter.rate = 30.0f;
  d.emitter.bursts = {Burst{0.0f, 40, 0, 1.5f}};
  d.emitter.speed = {3.0f, 7.0f};
  d.emitter.life = {0.6f, 1.2f};
  d.emitter.size = {0.01f, 0.02f};
  d.emitter.color = {{1.0f, 0.55f, 0.12f, 1.0f}, {1.0f, 0.8f, 0.35f, 1.0f}};
  d.emitter.inherit_velocity = 0.5f;
  PlaneCollisionAffector ground;
  ground.restitution = 0.3f;
  ground.friction = 0.4f;
  d.affectors = {
      GravityAffector{}, DragAffector{0.3f}, ground,
      color_over_life({{0.0f, white}, {0.7f, {1.0f, 0.7f, 0.4f, 1.0f}}, {1.0f, {0.8f, 0.25f, 0.05f, 0.0f}}})};
  d.render.mode = ParticleRenderMode::stretched;
  d.render.blend = ParticleBlend::additive;
  d.render.stretch = 0.04f;
  return d;
}

constexpr std::array<std::string_view, 6> names = {"fireworks", "flame", "fountain", "smoke", "snow", "sparks"};
ParticleSystemDesc (*const makers[])() = {fireworks, flame, fountain, smoke, snow, sparks};
static_assert(std::size(makers) == names.size());

}  // namespace

std::optional<ParticleSystemDesc> particle_preset(std::string_view name) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return makers[i]();
  return std::nullopt;
}

std::span<const std::string_view> particle_preset_names() { return names; }

}  // namespace facet
