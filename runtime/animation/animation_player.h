// The animation player: several clips of a scene playing at once, each in a
// layer of its own with its time, speed, mode and weight, blended into the
// scene's nodes (book 6.1-6.2: the computer tweens between keys; 6.2's rule
// that every frame is computed from a kept copy of the original pose, never
// accumulated in place).
//
// Time is integer ticks (runtime/scene/animation_clip.h). A layer's clip time is its start plus the
// wall ticks advanced since, times its speed, rounded once (halves away from
// zero): the same wherever the frames fall, so the pose at a time does not
// depend on the frame rate. Changing speed or seeking re-anchors that count.
//
// Blending, per animated property: the layers' samples weighted by their
// weights and summed (rotations aligned to the same hemisphere first, then
// normalized: a normalized lerp), divided by the total weight when it passes
// 1; below 1 the rest pose, as the scene held it when the player was created,
// makes up the rest. One layer of weight 1 gives the clip's pose exactly.
//
// Memory is fixed at create(): a slot per animated (node, property) of the
// scene's clips and a cursor per channel per layer; play, advance and apply
// allocate nothing (tests/animation/player_test.cpp counts). apply() writes
// only the animated nodes.
#pragma once

#include <cstdint>
#include <vector>

#include "runtime/core/error.h"
#include "runtime/scene/animation_clip.h"
#include "runtime/scene/scene.h"

namespace facet {

enum class PlaybackMode : std::uint8_t {
  once = 0,   // to the end (or the start, playing backwards) and stays there
  loop,       // wraps around the clip's duration
  ping_pong,  // forwards, then backwards, then forwards...
};

struct PlayDesc {
  std::uint32_t clip = 0;  // into Scene::animations
  PlaybackMode mode = PlaybackMode::loop;
  float speed = 1.0f;   // clip seconds a wall second; negative plays backwards
  float weight = 1.0f;  // >= 0
  Ticks start = 0;      // clip time to start at
};

struct AnimationPlayerDesc {
  std::uint32_t max_layers = 4;  // clips playing at once, crossfades counting two; 1..32
};

using LayerId = std::uint32_t;

class AnimationPlayer {
 public:
  // Validates every clip of the scene against it (validate_clip) and sizes the
  // player for them. The scene must outlive the player and keep its clips.
  static Result<AnimationPlayer> create(const Scene& scene, const AnimationPlayerDesc& desc = {});

  // A new layer playing desc.clip. out_of_range for a clip that is not the
  // scene's or a negative weight; budget_exceeded when every layer plays.
  Result<LayerId> play(const PlayDesc& desc);
  // Starts `to` at weight 0 and fades it in over `duration` ticks while `from`
  // fades out; `from` stops when the fade ends. duration 0 switches at once.
  Result<LayerId> crossfade(LayerId from, const PlayDesc& to, Ticks duration);
  void stop(LayerId layer);
  void pause(LayerId layer);
  void resume(LayerId layer);
  void seek(LayerId layer, Ticks clip_time);
  void set_speed(LayerId layer, float speed);
  void set_weight(LayerId layer, float weight);

  // Moves every playing layer on by dt wall ticks (dt >= 0) and ends fades.
  void advance(Ticks dt);
  // The blended pose of every playing layer into the scene's animated nodes;
  // marks the world transforms dirty. The same scene create() was given.
  void apply(Scene& scene);

  bool playing(LayerId layer) const;  // a live layer (paused ones too)
  // The layer's clip time, within [0, duration] after the mode has folded it.
  Ticks clip_time(LayerId layer) const;
  // The weight the layer blends with now: its weight times its fade.
  float effective_weight(LayerId layer) const;
  std::uint32_t layers_playing() const;
  // Bytes the player holds (fixed at create).
  std::size_t bytes() const;

 private:
  struct Layer {
    bool live = false;
    bool paused = false;
    PlayDesc desc;
    Ticks anchor_time = 0;   // clip time at the anchor
    Ticks since_anchor = 0;  // wall ticks advanced since
    // Fade: weight ramps from fade_from to fade_to over fade_length wall ticks.
    Ticks fade_elapsed = 0, fade_length = 0;
    float fade_from = 1.0f, fade_to = 1.0f;
    bool stop_after_fade = false;
    std::uint32_t generation = 0;
  };
  // One animated (node, property): what apply() blends into.
  struct Slot {
    std::uint32_t node = 0;
    AnimationPath path = AnimationPath::translation;
    std::uint32_t components = 3;
    float rest[8] = {};
    float sum[8] = {};
    float total = 0.0f;
  };

  AnimationPlayer() = default;
  Layer* live_layer(LayerId id);
  const Layer* live_layer(LayerId id) const;
  Ticks unfolded_time(const Layer& layer) const;
  void reanchor(Layer& layer);
  void accumulate(const Layer& layer, std::uint32_t index);

  const Scene* scene_ = nullptr;
  std::vector<Layer> layers_;
  std::vector<Slot> slots_;
  std::vector<std::vector<std::uint32_t>> channel_slots_;  // per clip, per channel
  std::vector<std::uint32_t> cursors_;                     // per layer, per channel of the longest clip
  std::uint32_t max_channels_ = 0;
};

}  // namespace facet
