// A clip's pose at a time, written into the scene's nodes (see pose.h).
#include "runtime/animation/pose.h"

#include <string>

#include "runtime/animation/sampling.h"
#include "runtime/backend/backend_types.h"

namespace facet {
namespace {

std::uint32_t components_of(AnimationPath path, std::uint32_t targets) {
  switch (path) {
    case AnimationPath::rotation: return 4;
    case AnimationPath::weights: return targets;
    default: return 3;
  }
}

std::uint32_t morph_targets_of(const Scene& scene, const SceneNode& node) {
  if (node.mesh == scene_no_index || node.mesh >= scene.meshes.size()) return 0;
  const SceneMesh& mesh = scene.meshes[node.mesh];
  if (!mesh.weights.empty()) return std::uint32_t(mesh.weights.size());
  return mesh.primitives.empty() ? 0 : std::uint32_t(mesh.primitives[0].data.morph_targets.size());
}

Error clip_error(const AnimationClip& clip, const std::string& where, const std::string& why) {
  const std::string name = clip.name.empty() ? "animation" : "animation '" + clip.name + "'";
  return make_error(ErrorCode::bad_format, name + ": " + where + ": " + why);
}

Status validate_sampler(const AnimationClip& clip, std::size_t index, std::uint32_t components) {
  const AnimationSampler& s = clip.samplers[index];
  const std::string at = "sampler " + std::to_string(index);
  if (s.times.empty()) return clip_error(clip, at, "no keys");
  for (std::size_t k = 1; k < s.times.size(); ++k)
    if (s.times[k] <= s.times[k - 1])
      return clip_error(clip, at,
                        "key times must increase (key " + std::to_string(k) + " at " + std::to_string(s.times[k]) +
                            " ticks follows " + std::to_string(s.times[k - 1]) + ")");
  if (s.interpolation > Interpolation::cubic_spline) return clip_error(clip, at, "unknown interpolation");
  if (s.components != components)
    return clip_error(clip, at,
                      std::to_string(s.components) + " components, the channel needs " + std::to_string(components));
  const std::size_t per_key = std::size_t(components) * (s.interpolation == Interpolation::cubic_spline ? 3 : 1);
  if (s.values.size() != per_key * s.times.size())
    return clip_error(clip, at,
                      std::to_string(s.values.size()) + " values for " + std::to_string(s.times.size()) + " keys of " +
                          std::to_string(per_key));
  return {};
}

}  // namespace

Status validate_clip(const AnimationClip& clip, const Scene& scene) {
  for (std::size_t c = 0; c < clip.channels.size(); ++c) {
    const AnimationChannel& ch = clip.channels[c];
    const std::string at = "channel " + std::to_string(c);
    if (ch.node >= scene.nodes.size())
      return clip_error(clip, at, "node " + std::to_string(ch.node) + " does not exist");
    if (ch.path > AnimationPath::weights) return clip_error(clip, at, "unknown path");
    if (ch.sampler >= clip.samplers.size())
      return clip_error(clip, at, "sampler " + std::to_string(ch.sampler) + " does not exist");
    const SceneNode& node = scene.nodes[ch.node];
    if (node.use_matrix && ch.path != AnimationPath::weights)
      return clip_error(clip, at, "node " + std::to_string(ch.node) + " has a matrix; an animated node needs TRS");
    const std::uint32_t targets = morph_targets_of(scene, node);
    if (ch.path == AnimationPath::weights && targets == 0)
      return clip_error(clip, at, "morph weights for node " + std::to_string(ch.node) + ", whose mesh has no targets");
    if (Status s = validate_sampler(clip, ch.sampler, components_of(ch.path, targets)); !s) return s;
  }
  return {};
}

void apply_clip(const AnimationClip& clip, Ticks t, Scene& scene) {
  float v[max_morph_targets > 4 ? max_morph_targets : 4];
  for (const AnimationChannel& ch : clip.channels) {
    const AnimationSampler& s = clip.samplers[ch.sampler];
    SceneNode& node = scene.nodes[ch.node];
    sample(s, ch.path, t, v);
    switch (ch.path) {
      case AnimationPath::translation: node.translation = {v[0], v[1], v[2]}; break;
      case AnimationPath::rotation: node.rotation = glm::quat(v[3], v[0], v[1], v[2]); break;
      case AnimationPath::scale: node.scale = {v[0], v[1], v[2]}; break;
      case AnimationPath::weights:
        node.weights.resize(s.components);
        for (std::uint32_t i = 0; i < s.components; ++i) node.weights[i] = v[i];
        break;
    }
  }
  scene.world_transforms_dirty = true;
}

void apply_all_clips(Scene& scene, Ticks t) {
  for (const AnimationClip& clip : scene.animations) apply_clip(clip, t, scene);
}

}  // namespace facet
