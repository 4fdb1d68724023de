// Animations (glTF 2.0 "Animations", Appendix C) into AnimationClips: key times
// read as float seconds and rounded once to ticks (animation_clip.h), outputs as the
// spec's "Animation Sampler" table allows (normalized integers converted by
// read_floats), each channel's target checked against the scene already built
// (the node exists, has no matrix unless only its weights are animated, has
// morph targets for "weights"). Runs after the meshes and nodes. Rotations are
// kept as given; the sampler normalizes.
#include <algorithm>
#include <cstdio>
#include <optional>
#include <set>
#include <utility>

#include "runtime/assets/gltf/gltf_accessors.h"
#include "runtime/assets/gltf/gltf_import.h"
#include "runtime/scene/animation_clip.h"

namespace facet::gltf {
namespace {

std::string seconds(float s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g s", double(s));
  return text;
}

const char* path_name(AnimationPath path) {
  switch (path) {
    case AnimationPath::translation: return "translation";
    case AnimationPath::rotation: return "rotation";
    case AnimationPath::scale: return "scale";
    default: return "weights";
  }
}

// "pointer" (KHR_animation_pointer) and unknown paths: nullopt.
std::optional<AnimationPath> path_of(const std::string& name) {
  for (AnimationPath p :
       {AnimationPath::translation, AnimationPath::rotation, AnimationPath::scale, AnimationPath::weights})
    if (name == path_name(p)) return p;
  return std::nullopt;
}

// Key times: SCALAR floats from 0 on, strictly increasing, and still so once
// rounded to ticks (two keys less than half a tick apart would share one).
Result<std::vector<Ticks>> key_times(ImportContext& ctx, int accessor, const std::string& at) {
  Result<std::vector<float>> s = read_floats(ctx, accessor, at, 1, {FLOAT});
  if (!s) return s.error();
  if (Status st = ctx.charge(s->size() * sizeof(Ticks), at); !st) return st.error();
  std::vector<Ticks> ticks(s->size());
  auto key = [&](std::size_t k) { return "key " + std::to_string(k) + " at " + seconds((*s)[k]); };
  for (std::size_t k = 0; k < s->size(); ++k) {
    const float t = (*s)[k];
    if (k == 0 && t < 0.0f) return ctx.fail(at, "key times must not be negative (" + key(k) + ")");
    if (k > 0 && !(t > (*s)[k - 1]))
      return ctx.fail(at, "key times must increase (" + key(k) + " follows " + seconds((*s)[k - 1]) + ")");
    ticks[k] = ticks_from_seconds(double(t));
    if (k > 0 && ticks[k] == ticks[k - 1])
      return ctx.fail(at, key(k) + " and the key before it (" + seconds((*s)[k - 1]) +
                              ") round to the same tick of 1/" + std::to_string(ticks_per_second) + " s");
  }
  return ticks;
}

Result<Interpolation> interpolation(const ImportContext& ctx, const std::string& name, const std::string& at) {
  if (name == "STEP") return Interpolation::step;
  if (name == "LINEAR") return Interpolation::linear;
  if (name == "CUBICSPLINE") return Interpolation::cubic_spline;
  return ctx.fail(at + "/interpolation", "'" + name + "' is not STEP, LINEAR or CUBICSPLINE");
}

// The sampler's outputs for a channel of `path`, out.components floats a key.
Status read_values(ImportContext& ctx, const tinygltf::AnimationSampler& s, const std::string& at, AnimationPath path,
                   AnimationSampler& out) {
  const std::string where = at + "/output";
  const bool vec3 = path == AnimationPath::translation || path == AnimationPath::scale;
  const int element = vec3 ? 3 : path == AnimationPath::rotation ? 4 : 1;
  if (names_one_of(s.output, ctx.model.accessors.size())) {
    const tinygltf::Accessor& a = ctx.model.accessors[std::size_t(s.output)];
    if (!vec3 && a.componentType != FLOAT && !a.normalized)
      return ctx.fail(where, "accessor " + std::to_string(s.output) + ": integer " + path_name(path) +
                                 " values must be normalized");
  }
  const std::vector<int> allowed = vec3 ? std::vector<int>{FLOAT} : std::vector<int>{FLOAT, BYTE, UBYTE, SHORT, USHORT};
  Result<std::vector<float>> values = read_floats(ctx, s.output, where, element, allowed);
  if (!values) return values.error();
  const std::size_t per_key = out.components * (out.interpolation == Interpolation::cubic_spline ? 3u : 1u);
  if (values->size() != out.times.size() * per_key) {
    const char* how = out.interpolation == Interpolation::cubic_spline ? "CUBICSPLINE" : "";
    return ctx.fail(where, "accessor " + std::to_string(s.output) + " holds " + std::to_string(values->size()) +
                               " numbers; " + std::to_string(out.times.size()) + " keys of " + how + (*how ? " " : "") +
                               path_name(path) + " need " + std::to_string(out.times.size() * per_key) + " (" +
                               std::to_string(per_key) + " a key)");
  }
  out.values = std::move(*values);
  return {};
}

// The channel's node and path, or false (warned) for a path facet does not play.
Result<bool> target(ImportContext& ctx, const tinygltf::AnimationChannel& ch, std::size_t samplers,
                    const std::string& at, AnimationChannel& out, std::uint32_t& components) {
  const Scene& scene = ctx.out.scene;
  const std::optional<AnimationPath> path = path_of(ch.target_path);
  if (!path) {
    ctx.warn(at + "/target/path", "'" + ch.target_path + "' is a path facet does not animate: skipped");
    return false;
  }
  out.path = *path;
  components = out.path == AnimationPath::rotation ? 4 : 3;
  if (!names_one_of(ch.sampler, samplers))
    return ctx.fail(at + "/sampler", "sampler " + std::to_string(ch.sampler) + " does not exist");
  if (!names_one_of(ch.target_node, scene.nodes.size()))
    return ctx.fail(at + "/target/node", "node " + std::to_string(ch.target_node) + " does not exist");
  out.node = std::uint32_t(ch.target_node);
  out.sampler = std::uint32_t(ch.sampler);
  const SceneNode& node = scene.nodes[out.node];
  if (node.use_matrix && out.path != AnimationPath::weights)
    return ctx.fail(at + "/target/node",
                    "node " + std::to_string(out.node) +
                        " has a matrix; an animated node must use translation, rotation and scale");
  if (out.path == AnimationPath::weights) {
    components = node.mesh == scene_no_index ? 0 : std::uint32_t(scene.meshes[node.mesh].weights.size());
    if (components == 0)
      return ctx.fail(at + "/target/node", "node " + std::to_string(out.node) +
                                               " has no mesh with morph targets for its weights to animate");
  }
  return true;
}

struct ClipBuilder {
  const tinygltf::Animation& animation;
  std::string at;
  // Per glTF sampler: key times, interpolation, whether the file lacks the key
  // times, and the index in the clip (scene_no_index until a channel uses it).
  std::vector<std::vector<Ticks>> times;
  std::vector<Interpolation> interpolations;
  std::vector<bool> no_data;
  std::vector<std::uint32_t> slot;
  AnimationClip clip;
};

// The clip's sampler for glTF sampler `s`, made on its first use; a later channel
// must want as many values a key.
Result<std::uint32_t> use_sampler(ImportContext& ctx, ClipBuilder& b, std::size_t s, AnimationPath path,
                                  std::uint32_t components, const std::string& channel_at) {
  const std::string at = b.at + "/samplers/" + std::to_string(s);
  if (b.slot[s] != scene_no_index) {
    const AnimationSampler& used = b.clip.samplers[b.slot[s]];
    if (used.components != components)
      return ctx.fail(channel_at + "/sampler",
                      "sampler " + std::to_string(s) + " is shared with a channel that needs " +
                          std::to_string(used.components) + " values a key, this one " + std::to_string(components));
    return b.slot[s];
  }
  AnimationSampler out;
  out.components = components;
  out.interpolation = b.interpolations[s];
  out.times = std::move(b.times[s]);
  if (Status st = read_values(ctx, b.animation.samplers[s], at, path, out); !st) return st.error();
  b.slot[s] = std::uint32_t(b.clip.samplers.size());
  b.clip.samplers.push_back(std::move(out));
  return b.slot[s];
}

// The file's index of tinygltf's channel c (gltf_document.h: it drops some).
std::size_t json_channel(const ImportContext& ctx, std::size_t animation, std::size_t c) {
  if (animation < ctx.channel_index.size() &&
      ctx.channel_index[animation].size() == ctx.model.animations[animation].channels.size())
    return ctx.channel_index[animation][c];
  return c;
}

Status add_channels(ImportContext& ctx, ClipBuilder& b, std::size_t animation) {
  std::set<std::pair<std::uint32_t, AnimationPath>> targets;
  for (std::size_t c = 0; c < b.animation.channels.size(); ++c) {
    const std::string at = b.at + "/channels/" + std::to_string(json_channel(ctx, animation, c));
    AnimationChannel channel;
    std::uint32_t components = 0;
    Result<bool> kept = target(ctx, b.animation.channels[c], b.animation.samplers.size(), at, channel, components);
    if (!kept) return kept.error();
    if (!*kept || b.no_data[channel.sampler]) continue;
    Result<std::uint32_t> slot = use_sampler(ctx, b, channel.sampler, channel.path, components, at);
    if (!slot) return slot.error();
    channel.sampler = *slot;
    if (!targets.insert({channel.node, channel.path}).second)
      ctx.warn(at + "/target", "node " + std::to_string(channel.node) + "'s " + path_name(channel.path) +
                                   " is animated by an earlier channel too; this later one wins");
    b.clip.channels.push_back(channel);
  }
  return {};
}

Result<AnimationClip> clip(ImportContext& ctx, std::size_t a) {
  const tinygltf::Animation& animation = ctx.model.animations[a];
  ClipBuilder b{animation, ptr("animations", a),
                {},        {},
                {},        std::vector<std::uint32_t>(animation.samplers.size(), scene_no_index),
                {}};
  b.clip.name = animation.name;
  // Every sampler's key times and interpolation are checked, used or not: a file
  // facet accepts has no malformed sampler anywhere.
  for (std::size_t s = 0; s < animation.samplers.size(); ++s) {
    const tinygltf::AnimationSampler& sampler = animation.samplers[s];
    const std::string at = b.at + "/samplers/" + std::to_string(s);
    Result<Interpolation> how = interpolation(ctx, sampler.interpolation, at);
    if (!how) return how.error();
    if (!names_one_of(sampler.output, ctx.model.accessors.size()))
      return ctx.fail(at + "/output", "accessor " + std::to_string(sampler.output) + " does not exist");
    if (!names_one_of(sampler.input, ctx.model.accessors.size()))
      return ctx.fail(at + "/input", "accessor " + std::to_string(sampler.input) + " does not exist");
    // Zeros are no key times (they do not increase): nothing to play.
    const bool no_data = !carries_data(ctx, sampler.input);
    if (no_data)
      ctx.warn(at + "/input", "the key times are not in the file (no buffer data): its channels are skipped");
    Result<std::vector<Ticks>> t = no_data ? std::vector<Ticks>{} : key_times(ctx, sampler.input, at + "/input");
    if (!t) return t.error();
    b.interpolations.push_back(*how);
    b.no_data.push_back(no_data);
    b.times.push_back(std::move(*t));
  }
  if (Status s = add_channels(ctx, b, a); !s) return s.error();
  for (std::size_t s = 0; s < b.clip.samplers.size(); ++s) {
    const std::vector<Ticks>& times = b.clip.samplers[s].times;
    b.clip.start = s == 0 ? times.front() : std::min(b.clip.start, times.front());
    b.clip.duration = std::max(b.clip.duration, times.back());
  }
  return std::move(b.clip);
}

}  // namespace

Status import_animations(ImportContext& ctx) {
  for (std::size_t a = 0; a < ctx.model.animations.size(); ++a) {
    Result<AnimationClip> c = clip(ctx, a);
    if (!c) return c.error();
    ctx.out.scene.animations.push_back(std::move(*c));
  }
  return {};
}

}  // namespace facet::gltf
