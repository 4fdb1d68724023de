// Applying sampled clips to a scene's nodes: the pose at a time. A channel
// writes its node's translation, rotation, scale or morph weights and nothing
// else; nodes no channel targets keep what they have. The scene's world
// transforms are marked dirty (update_world_transforms, hierarchy.h).
#pragma once

#include <cstdint>

#include "runtime/core/error.h"
#include "runtime/scene/animation_clip.h"
#include "runtime/scene/scene.h"

namespace facet {

// Checks a clip against a scene: channel nodes exist, each sampler's times
// strictly increase, its value count matches its keys, components and
// interpolation (x3 for cubic_spline), rotations have 4 components, weights as
// many as the node's mesh has morph targets. bad_format naming the clip,
// channel and what is wrong.
Status validate_clip(const AnimationClip& clip, const Scene& scene);

// Samples every channel of `clip` at time t into the scene's nodes (a node's
// weights are resized to its mesh's target count first, if they are not
// already: the only allocation, once per node). Rotations are normalized.
void apply_clip(const AnimationClip& clip, Ticks t, Scene& scene);

// Every clip of the scene at time t, in order (later clips win where two
// target the same property): facet-render --time.
void apply_all_clips(Scene& scene, Ticks t);

}  // namespace facet
