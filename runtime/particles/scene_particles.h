// The particle systems of a scene: one ParticleSystem for each node of the
// chosen scene that names an emitter (SceneNode::particle_emitter), in scene
// order (depth-first from the roots), each placed by its node's world
// transform. advance_to() steps them together, posing the scene before each
// step when asked, so that an emitter on an animated node follows the node
// exactly as it moves at that time, whatever the render frame rate.
#pragma once

#include <cstdint>
#include <vector>

#include "runtime/core/error.h"
#include "runtime/particles/particle_system.h"
#include "runtime/scene/scene.h"

namespace facet {

class SceneParticles {
 public:
  struct Entry {
    std::uint32_t node = scene_no_index;
    ParticleSystem system;
  };

  // Creates the systems of scene `scene_index`: invalid_argument for a scene
  // index that is not one, or the first desc create() refuses (naming it).
  // The scene's hierarchy must be linked (hierarchy.h). A desc without a label
  // is labelled with its node's name, which points into the scene: the scene
  // must outlive the systems.
  static Result<SceneParticles> create(const Scene& scene, std::uint32_t scene_index);

  // Called before each step with the step's end time: pose the scene there
  // and update its world transforms (nothing: the scene stays as it is).
  using PoseAt = void (*)(Scene& scene, Ticks t, void* user);

  // Steps every system until its next step would end after t; before each
  // step (steps of different systems ending together share one), `pose`, if
  // given, poses the scene at the step's end, and each system's emitter is its
  // node's world transform then. A t at or before time() does nothing.
  void advance_to(Scene& scene, Ticks t, PoseAt pose = nullptr, void* user = nullptr);
  // Every system back to time 0.
  void reset();

  std::vector<Entry>& systems() { return systems_; }
  const std::vector<Entry>& systems() const { return systems_; }
  Ticks time() const { return time_; }
  std::uint32_t living() const;  // particles alive, all systems
  std::size_t bytes() const;     // the systems' memory

 private:
  std::vector<Entry> systems_;
  Ticks time_ = 0;
};

}  // namespace facet
