// Layers, their clocks and fades, and the blend into the scene (see animation_player.h).
#include "runtime/animation/animation_player.h"

#include <algorithm>
#include <cmath>

#include "runtime/animation/pose.h"
#include "runtime/animation/sampling.h"
#include "runtime/core/check.h"

namespace facet {
namespace {

constexpr std::uint32_t max_player_layers = 32;
constexpr std::uint32_t layer_bits = 5;  // a LayerId: generation above, layer index below

void rest_values(const SceneNode& node, AnimationPath path, float* out) {
  switch (path) {
    case AnimationPath::translation: std::copy(&node.translation.x, &node.translation.x + 3, out); break;
    case AnimationPath::scale: std::copy(&node.scale.x, &node.scale.x + 3, out); break;
    case AnimationPath::rotation:
      out[0] = node.rotation.x, out[1] = node.rotation.y, out[2] = node.rotation.z, out[3] = node.rotation.w;
      break;
    case AnimationPath::weights:
      for (std::size_t i = 0; i < node.weights.size() && i < 8; ++i) out[i] = node.weights[i];
      break;
  }
}

// Wrapping into [0, period) for negative times too.
Ticks positive_mod(Ticks t, Ticks period) {
  const Ticks m = t % period;
  return m < 0 ? m + period : m;
}

Ticks scaled(Ticks ticks, float speed) { return Ticks(std::llround(double(ticks) * double(speed))); }

}  // namespace

Result<AnimationPlayer> AnimationPlayer::create(const Scene& scene, const AnimationPlayerDesc& desc) {
  if (desc.max_layers == 0 || desc.max_layers > max_player_layers)
    return make_error(ErrorCode::out_of_range, "animation player: max_layers " + std::to_string(desc.max_layers) +
                                                   " is not in 1.." + std::to_string(max_player_layers));
  AnimationPlayer p;
  p.scene_ = &scene;
  p.layers_.resize(desc.max_layers);
  for (const AnimationClip& clip : scene.animations) {
    if (Status s = validate_clip(clip, scene); !s) return s.error();
    std::vector<std::uint32_t> slots;
    for (const AnimationChannel& ch : clip.channels) {
      auto same = [&](const Slot& s) { return s.node == ch.node && s.path == ch.path; };
      auto it = std::find_if(p.slots_.begin(), p.slots_.end(), same);
      if (it == p.slots_.end()) {
        Slot slot;
        slot.node = ch.node;
        slot.path = ch.path;
        slot.components = clip.samplers[ch.sampler].components;
        rest_values(scene.nodes[ch.node], ch.path, slot.rest);
        p.slots_.push_back(slot);
        it = p.slots_.end() - 1;
      }
      slots.push_back(std::uint32_t(it - p.slots_.begin()));
    }
    p.max_channels_ = std::max(p.max_channels_, std::uint32_t(clip.channels.size()));
    p.channel_slots_.push_back(std::move(slots));
  }
  p.cursors_.assign(std::size_t(desc.max_layers) * p.max_channels_, 0);
  return p;
}

AnimationPlayer::Layer* AnimationPlayer::live_layer(LayerId id) {
  const std::uint32_t index = id & ((1u << layer_bits) - 1);
  if (index >= layers_.size()) return nullptr;
  Layer& l = layers_[index];
  return l.live && l.generation == (id >> layer_bits) ? &l : nullptr;
}

const AnimationPlayer::Layer* AnimationPlayer::live_layer(LayerId id) const {
  return const_cast<AnimationPlayer*>(this)->live_layer(id);
}

Result<LayerId> AnimationPlayer::play(const PlayDesc& desc) {
  if (desc.clip >= scene_->animations.size())
    return make_error(ErrorCode::out_of_range, "animation player: clip " + std::to_string(desc.clip) +
                                                   " is not one of the " + std::to_string(scene_->animations.size()) +
                                                   " clips");
  if (!(desc.weight >= 0.0f) || !std::isfinite(desc.speed))
    return make_error(ErrorCode::out_of_range, "animation player: weight must be >= 0 and speed finite");
  for (std::uint32_t i = 0; i < layers_.size(); ++i) {
    Layer& l = layers_[i];
    if (l.live) continue;
    const std::uint32_t generation = l.generation + 1;
    l = Layer{};
    l.live = true;
    l.desc = desc;
    l.anchor_time = desc.start;
    l.generation = generation;
    std::fill_n(cursors_.begin() + std::ptrdiff_t(i) * max_channels_, max_channels_, 0u);
    return LayerId((generation << layer_bits) | i);
  }
  return make_error(ErrorCode::budget_exceeded,
                    "animation player: all " + std::to_string(layers_.size()) + " layers are playing");
}

Result<LayerId> AnimationPlayer::crossfade(LayerId from, const PlayDesc& to, Ticks duration) {
  Layer* out = live_layer(from);
  if (!out)
    return make_error(ErrorCode::invalid_argument, "animation player: crossfade from a layer that is not playing");
  Result<LayerId> in = play(to);
  if (!in) return in;
  if (duration <= 0) {
    stop(from);
    return in;
  }
  out = live_layer(from);
  out->fade_from = effective_weight(from) / (out->desc.weight > 0.0f ? out->desc.weight : 1.0f);
  out->fade_to = 0.0f;
  out->fade_elapsed = 0;
  out->fade_length = duration;
  out->stop_after_fade = true;
  Layer* l = live_layer(*in);
  l->fade_from = 0.0f;
  l->fade_to = 1.0f;
  l->fade_length = duration;
  return in;
}

void AnimationPlayer::stop(LayerId layer) {
  if (Layer* l = live_layer(layer)) l->live = false;
}
void AnimationPlayer::pause(LayerId layer) {
  if (Layer* l = live_layer(layer)) l->paused = true;
}
void AnimationPlayer::resume(LayerId layer) {
  if (Layer* l = live_layer(layer)) l->paused = false;
}

void AnimationPlayer::reanchor(Layer& l) {
  l.anchor_time = unfolded_time(l);
  l.since_anchor = 0;
}

void AnimationPlayer::seek(LayerId layer, Ticks clip_time) {
  if (Layer* l = live_layer(layer)) {
    l->anchor_time = clip_time;
    l->since_anchor = 0;
  }
}

void AnimationPlayer::set_speed(LayerId layer, float speed) {
  Layer* l = live_layer(layer);
  if (!l || !std::isfinite(speed)) return;
  reanchor(*l);
  l->desc.speed = speed;
}

void AnimationPlayer::set_weight(LayerId layer, float weight) {
  if (Layer* l = live_layer(layer); l && weight >= 0.0f) l->desc.weight = weight;
}

void AnimationPlayer::advance(Ticks dt) {
  FACET_CHECK(dt >= 0, "AnimationPlayer::advance: time runs forwards");
  for (Layer& l : layers_) {
    if (!l.live) continue;
    if (!l.paused) l.since_anchor += dt;
    if (l.fade_length > 0) {
      l.fade_elapsed = std::min(l.fade_elapsed + dt, l.fade_length);
      if (l.fade_elapsed == l.fade_length) {
        if (l.stop_after_fade) l.live = false;
        l.fade_from = l.fade_to;
        l.fade_length = 0;
      }
    }
  }
}

Ticks AnimationPlayer::unfolded_time(const Layer& l) const {
  return l.anchor_time + scaled(l.since_anchor, l.desc.speed);
}

Ticks AnimationPlayer::clip_time(LayerId layer) const {
  const Layer* l = live_layer(layer);
  if (!l) return 0;
  const Ticks duration = scene_->animations[l->desc.clip].duration;
  const Ticks t = unfolded_time(*l);
  if (duration <= 0) return 0;
  switch (l->desc.mode) {
    case PlaybackMode::once: return std::clamp<Ticks>(t, 0, duration);
    case PlaybackMode::loop: return positive_mod(t, duration);
    case PlaybackMode::ping_pong: {
      const Ticks m = positive_mod(t, 2 * duration);
      return m <= duration ? m : 2 * duration - m;
    }
  }
  return t;
}

float AnimationPlayer::effective_weight(LayerId layer) const {
  const Layer* l = live_layer(layer);
  if (!l) return 0.0f;
  float fade = l->fade_from;
  if (l->fade_length > 0)
    fade = l->fade_from + (l->fade_to - l->fade_from) * (float(l->fade_elapsed) / float(l->fade_length));
  return l->desc.weight * fade;
}

std::uint32_t AnimationPlayer::layers_playing() const {
  return std::uint32_t(std::count_if(layers_.begin(), layers_.end(), [](const Layer& l) { return l.live; }));
}

std::size_t AnimationPlayer::bytes() const {
  std::size_t n = sizeof(*this) + layers_.capacity() * sizeof(Layer) + slots_.capacity() * sizeof(Slot) +
                  cursors_.capacity() * sizeof(std::uint32_t);
  for (const auto& c : channel_slots_) n += c.capacity() * sizeof(std::uint32_t);
  return n;
}

// One layer's samples into the slots, weighted.
void AnimationPlayer::accumulate(const Layer& l, std::uint32_t index) {
  const LayerId id = (l.generation << layer_bits) | index;
  const float w = effective_weight(id);
  if (!(w > 0.0f)) return;
  const AnimationClip& clip = scene_->animations[l.desc.clip];
  const Ticks t = clip_time(id);
  std::uint32_t* cursors = &cursors_[std::size_t(index) * max_channels_];
  float v[8];
  for (std::size_t c = 0; c < clip.channels.size(); ++c) {
    const AnimationChannel& ch = clip.channels[c];
    Slot& slot = slots_[channel_slots_[l.desc.clip][c]];
    sample(clip.samplers[ch.sampler], ch.path, t, v, &cursors[c]);
    if (slot.path == AnimationPath::rotation && slot.total > 0.0f &&
        v[0] * slot.sum[0] + v[1] * slot.sum[1] + v[2] * slot.sum[2] + v[3] * slot.sum[3] < 0.0f)
      for (int i = 0; i < 4; ++i) v[i] = -v[i];
    for (std::uint32_t i = 0; i < slot.components; ++i) slot.sum[i] += w * v[i];
    slot.total += w;
  }
}

void AnimationPlayer::apply(Scene& scene) {
  FACET_CHECK(&scene == scene_, "AnimationPlayer::apply: not the scene the player was created for");
  for (Slot& s : slots_) {
    std::fill(std::begin(s.sum), std::end(s.sum), 0.0f);
    s.total = 0.0f;
  }
  for (std::uint32_t i = 0; i < layers_.size(); ++i)
    if (layers_[i].live) accumulate(layers_[i], i);
  for (Slot& s : slots_) {
    if (s.total == 0.0f) continue;  // no playing layer animates it: the node keeps what it has
    float v[8];
    if (s.total >= 1.0f) {
      for (std::uint32_t i = 0; i < s.components; ++i) v[i] = s.sum[i] / s.total;
    } else {
      float sign = 1.0f;
      if (s.path == AnimationPath::rotation &&
          s.rest[0] * s.sum[0] + s.rest[1] * s.sum[1] + s.rest[2] * s.sum[2] + s.rest[3] * s.sum[3] < 0.0f)
        sign = -1.0f;
      for (std::uint32_t i = 0; i < s.components; ++i) v[i] = s.sum[i] + (1.0f - s.total) * sign * s.rest[i];
    }
    SceneNode& node = scene.nodes[s.node];
    switch (s.path) {
      case AnimationPath::translation: node.translation = {v[0], v[1], v[2]}; break;
      case AnimationPath::scale: node.scale = {v[0], v[1], v[2]}; break;
      case AnimationPath::rotation: {
        const float n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
        node.rotation = n > 0.0f ? glm::quat(v[3] / n, v[0] / n, v[1] / n, v[2] / n) : glm::quat(1, 0, 0, 0);
        break;
      }
      case AnimationPath::weights:
        if (node.weights.size() != s.components) node.weights.resize(s.components);  // once: the mesh's count
        std::copy(v, v + s.components, node.weights.begin());
        break;
    }
  }
  scene.world_transforms_dirty = true;
}

bool AnimationPlayer::playing(LayerId layer) const { return live_layer(layer) != nullptr; }

}  // namespace facet
