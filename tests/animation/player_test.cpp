// The animation player: modes, speed, pause and seek, frame-rate independence,
// layers blending with the rest pose, crossfades, limits.
#include "runtime/animation/animation_player.h"

#include <gtest/gtest.h>

#include "runtime/animation/pose.h"
#include "tests/animation/animation_scenes.h"

namespace facet {
namespace {

constexpr Ticks second = ticks_per_second;

struct PlayerTest : ::testing::Test {
  Scene scene = test::two_clip_scene();
  AnimationPlayer player = *AnimationPlayer::create(scene);

  float x_after(const PlayDesc& desc, Ticks t) {
    const LayerId id = *player.play(desc);
    player.advance(t);
    player.apply(scene);
    player.stop(id);
    return scene.nodes[0].translation.x;
  }
};

TEST_F(PlayerTest, LoopWrapsPingPongFoldsOnceStops) {
  EXPECT_FLOAT_EQ(x_after({.clip = 0, .mode = PlaybackMode::loop}, second * 3 / 2), 5.0f);
  EXPECT_FLOAT_EQ(x_after({.clip = 0, .mode = PlaybackMode::ping_pong}, second * 5 / 4), 7.5f);
  EXPECT_FLOAT_EQ(x_after({.clip = 0, .mode = PlaybackMode::ping_pong}, second * 9 / 4), 2.5f);
  EXPECT_FLOAT_EQ(x_after({.clip = 0, .mode = PlaybackMode::once}, 3 * second), 10.0f);
}

TEST_F(PlayerTest, SpeedScalesAndReversesTime) {
  EXPECT_FLOAT_EQ(x_after({.clip = 0, .speed = 2.0f}, second / 4), 5.0f);
  EXPECT_FLOAT_EQ(x_after({.clip = 0, .speed = -1.0f}, second / 4), 7.5f);  // looping backwards from 0
  EXPECT_FLOAT_EQ(x_after({.clip = 0, .mode = PlaybackMode::once, .speed = -1.0f, .start = second / 2}, second), 0.0f);
}

TEST_F(PlayerTest, PauseSeekAndSpeedChangesKeepTheClock) {
  const LayerId id = *player.play({.clip = 0});
  player.advance(second / 10);
  player.pause(id);
  player.advance(second);  // paused: no time passes for the layer
  EXPECT_EQ(player.clip_time(id), second / 10);
  player.resume(id);
  player.set_speed(id, 0.5f);  // re-anchored: the time so far stays
  player.advance(second / 5);
  EXPECT_EQ(player.clip_time(id), second / 10 + second / 10);
  player.seek(id, second * 3 / 4);
  player.apply(scene);
  EXPECT_FLOAT_EQ(scene.nodes[0].translation.x, 7.5f);
  EXPECT_TRUE(scene.world_transforms_dirty);
}

TEST_F(PlayerTest, TheTimeReachedDoesNotDependOnTheFrameRate) {
  Scene other = test::two_clip_scene();
  AnimationPlayer at60 = *AnimationPlayer::create(scene);
  AnimationPlayer at25 = *AnimationPlayer::create(other);
  const PlayDesc desc{.clip = 2, .mode = PlaybackMode::ping_pong, .speed = 0.7f};
  const LayerId a = *at60.play(desc), b = *at25.play(desc);
  for (int i = 0; i < 60 * 3; ++i) at60.advance(second / 60);
  for (int i = 0; i < 25 * 3; ++i) at25.advance(second / 25);
  EXPECT_EQ(at60.clip_time(a), at25.clip_time(b));
  at60.apply(scene);
  at25.apply(other);
  EXPECT_EQ(scene.nodes[0].rotation, other.nodes[0].rotation);  // bit for bit
}

TEST_F(PlayerTest, OneLayerOfWeightOneIsTheClipsPose) {
  const LayerId id = *player.play({.clip = 2});
  player.advance(second / 3);
  player.apply(scene);
  Scene direct = test::two_clip_scene();
  apply_clip(direct.animations[2], player.clip_time(id), direct);
  const glm::quat a = scene.nodes[0].rotation, b = direct.nodes[0].rotation;
  EXPECT_NEAR(a.w, b.w, 1e-7f);
  EXPECT_NEAR(a.z, b.z, 1e-7f);
}

TEST_F(PlayerTest, WeightBelowOneBlendsWithTheRestPose) {
  // Rest x = 3: a quarter of the clip's 5 and three quarters of 3.
  EXPECT_FLOAT_EQ(x_after({.clip = 0, .weight = 0.25f}, second / 2), 0.25f * 5 + 0.75f * 3);
}

TEST_F(PlayerTest, NodesNoLayerAnimatesAreLeftAlone) {
  scene.nodes[1].translation = {1, 2, 3};  // the application moved it
  x_after({.clip = 0}, second / 2);
  EXPECT_EQ(scene.nodes[1].translation, glm::vec3(1, 2, 3));
}

TEST_F(PlayerTest, CrossfadeRampsBothWeightsAndEndsTheOldLayer) {
  const LayerId ramp = *player.play({.clip = 0, .mode = PlaybackMode::once});
  player.advance(second / 2);  // ramp at x = 5
  const LayerId hold = *player.crossfade(ramp, {.clip = 1}, second / 2);
  EXPECT_FLOAT_EQ(player.effective_weight(ramp), 1.0f);
  EXPECT_FLOAT_EQ(player.effective_weight(hold), 0.0f);
  player.advance(second / 4);
  EXPECT_FLOAT_EQ(player.effective_weight(ramp), 0.5f);
  EXPECT_FLOAT_EQ(player.effective_weight(hold), 0.5f);
  player.apply(scene);
  EXPECT_FLOAT_EQ(scene.nodes[0].translation.x, 0.5f * 7.5f + 0.5f * 100.0f);
  player.advance(second / 4);
  EXPECT_FALSE(player.playing(ramp));
  EXPECT_TRUE(player.playing(hold));
  EXPECT_FLOAT_EQ(player.effective_weight(hold), 1.0f);
  player.apply(scene);
  EXPECT_FLOAT_EQ(scene.nodes[0].translation.x, 100.0f);
}

TEST_F(PlayerTest, RotationsBlendAlongTheShorterWay) {
  const LayerId a = *player.play({.clip = 2, .mode = PlaybackMode::once, .weight = 0.5f});
  player.advance(second);  // 90 degrees about z
  (void)a;
  const LayerId b = *player.play({.clip = 2, .weight = 0.5f});  // at 0: the identity
  (void)b;
  player.apply(scene);
  const glm::quat q = scene.nodes[0].rotation;
  const glm::quat expected =
      glm::angleAxis(0.78539816f, glm::vec3(0, 0, 1));  // the normalized lerp of the two: 45 degrees
  EXPECT_NEAR(q.w, expected.w, 1e-6f);
  EXPECT_NEAR(q.z, expected.z, 1e-6f);
}

TEST_F(PlayerTest, LimitsAndBadRequests) {
  AnimationPlayer two = *AnimationPlayer::create(scene, {.max_layers = 2});
  ASSERT_TRUE(two.play({.clip = 0}));
  ASSERT_TRUE(two.play({.clip = 1}));
  Result<LayerId> third = two.play({.clip = 2});
  ASSERT_FALSE(third);
  EXPECT_EQ(third.error().code, ErrorCode::budget_exceeded);
  EXPECT_EQ(two.layers_playing(), 2u);
  Result<LayerId> missing = player.play({.clip = 9});
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("clip 9"), std::string::npos);
  EXPECT_FALSE(player.play({.clip = 0, .weight = -1.0f}));
  EXPECT_EQ(player.play({.clip = 0, .weight = -1.0f}).code(), ErrorCode::out_of_range);
  EXPECT_FALSE(AnimationPlayer::create(scene, {.max_layers = 0}));
  EXPECT_EQ(AnimationPlayer::create(scene, {.max_layers = 0}).code(), ErrorCode::out_of_range);
  // A stopped layer's id stays dead even when its slot plays again.
  const LayerId old = *player.play({.clip = 0});
  player.stop(old);
  const LayerId fresh = *player.play({.clip = 0});
  EXPECT_NE(old, fresh);
  EXPECT_FALSE(player.playing(old));
  player.seek(old, second);  // ignored
  EXPECT_EQ(player.clip_time(fresh), 0);
}

TEST_F(PlayerTest, CreateRefusesABadClip) {
  scene.animations[0].samplers[0].times = {10, 5};
  scene.animations[0].samplers[0].values.resize(6);
  Result<AnimationPlayer> p = AnimationPlayer::create(scene);
  ASSERT_FALSE(p);
  EXPECT_EQ(p.code(), ErrorCode::bad_format);
  EXPECT_NE(p.error().message.find("animation 'ramp': sampler 0: key times must increase"), std::string::npos)
      << p.error().message;
}

}  // namespace
}  // namespace facet
