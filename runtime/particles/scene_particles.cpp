#include "runtime/particles/scene_particles.h"

#include <string>

namespace facet {
namespace {

// The emitter nodes under `root`, depth first, children in order. A stack of
// its own rather than recursion: a hierarchy built in code may be as deep as
// its nodes are many (a glTF file's is bounded at load, gltf_import.h).
void collect(const Scene& scene, std::uint32_t root, std::vector<std::uint32_t>& out) {
  std::vector<std::uint32_t> pending{root};
  while (!pending.empty()) {
    const std::uint32_t node = pending.back();
    pending.pop_back();
    if (scene.nodes[node].particle_emitter != scene_no_index) out.push_back(node);
    const std::vector<std::uint32_t>& children = scene.nodes[node].children;
    pending.insert(pending.end(), children.rbegin(), children.rend());
  }
}

}  // namespace

Result<SceneParticles> SceneParticles::create(const Scene& scene, std::uint32_t scene_index) {
  if (scene_index >= scene.scenes.size())
    return make_error(ErrorCode::invalid_argument,
                      "particles: scene " + std::to_string(scene_index) + " is not a scene");
  std::vector<std::uint32_t> nodes;
  for (std::uint32_t root : scene.scenes[scene_index].nodes) collect(scene, root, nodes);
  SceneParticles particles;
  particles.systems_.reserve(nodes.size());
  for (std::uint32_t node : nodes) {
    const std::uint32_t emitter = scene.nodes[node].particle_emitter;
    if (emitter >= scene.particle_emitters.size())
      return make_error(ErrorCode::invalid_argument, "particles: node " + std::to_string(node) + " names emitter " +
                                                         std::to_string(emitter) + " of " +
                                                         std::to_string(scene.particle_emitters.size()));
    ParticleSystemDesc desc = scene.particle_emitters[emitter];
    if (desc.label == nullptr) desc.label = scene.nodes[node].name.c_str();
    Result<ParticleSystem> system = ParticleSystem::create(desc);
    if (!system) return system.error();
    particles.systems_.push_back({node, std::move(*system)});
  }
  return particles;
}

void SceneParticles::advance_to(Scene& scene, Ticks t, PoseAt pose, void* user) {
  for (;;) {
    Ticks next = Ticks(1) << 62;
    for (const Entry& e : systems_) next = std::min(next, e.system.time() + e.system.step_ticks());
    if (systems_.empty() || next > t) break;
    if (pose) pose(scene, next, user);
    for (Entry& e : systems_) {
      if (e.system.time() + e.system.step_ticks() == next) e.system.step(scene.nodes[e.node].world);
    }
    time_ = next;
  }
  if (t > time_) time_ = t;
}

void SceneParticles::reset() {
  for (Entry& e : systems_) e.system.reset();
  time_ = 0;
}

std::uint32_t SceneParticles::living() const {
  std::uint32_t n = 0;
  for (const Entry& e : systems_) n += e.system.pool().count;
  return n;
}

std::size_t SceneParticles::bytes() const {
  std::size_t n = 0;
  for (const Entry& e : systems_) n += e.system.bytes();
  return n;
}

}  // namespace facet
