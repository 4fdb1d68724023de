// Small hand-built scenes the animation tests play.
#pragma once

#include "runtime/animation/clip_builder.h"
#include "runtime/scene/hierarchy.h"
#include "runtime/scene/scene.h"

namespace facet::test {

// Node 0 "mover" (rest translation (3, 0, 0)) and node 1 "still" (not animated).
// Clip 0 "ramp": x from 0 at 0 s to 10 at 1 s, linear. Clip 1 "hold": x at 100
// from 0 s to 1 s. Clip 2 "turn": rotation about z from 0 to 90 degrees over 1 s.
inline Scene two_clip_scene() {
  Scene scene;
  scene.nodes.resize(2);
  scene.nodes[0].name = "mover";
  scene.nodes[0].translation = {3, 0, 0};
  scene.nodes[1].name = "still";
  scene.nodes[1].translation = {0, 7, 0};
  scene.scenes.push_back({"main", {0, 1}});
  const Vec3Key ramp[] = {{0.0, {0, 0, 0}}, {1.0, {10, 0, 0}}};
  const Vec3Key hold[] = {{0.0, {100, 0, 0}}, {1.0, {100, 0, 0}}};
  const RotationKey turn[] = {{0.0, glm::quat(1, 0, 0, 0)}, {1.0, glm::angleAxis(1.5707963f, glm::vec3(0, 0, 1))}};
  scene.animations.push_back(*ClipBuilder("ramp").translation(0, ramp).build());
  scene.animations.push_back(*ClipBuilder("hold").translation(0, hold).build());
  scene.animations.push_back(*ClipBuilder("turn").rotation(0, turn).build());
  (void)link_node_hierarchy(scene);
  return scene;
}

}  // namespace facet::test
