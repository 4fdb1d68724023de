// Clips from code (book 6.1): keys in seconds, rounded to ticks once, Catmull-Rom
// tangents for cubic tracks, and clear errors.
#include "runtime/animation/clip_builder.h"

#include <gtest/gtest.h>

#include "runtime/animation/pose.h"
#include "runtime/animation/sampling.h"
#include "tests/animation/animation_scenes.h"

namespace facet {
namespace {

TEST(ClipBuilder, KeysBecomeTicksAndTheClipSpansThem) {
  const Vec3Key keys[] = {{0.5, {0, 0, 0}}, {1.0 / 3.0, {1, 1, 1}}};
  EXPECT_FALSE(ClipBuilder("bad").translation(0, keys).build());  // decreasing
  const Vec3Key move[] = {{0.25, {0, 0, 0}}, {2.0, {1, 2, 3}}};
  const RotationKey spin[] = {{0.5, glm::quat(1, 0, 0, 0)}};
  Result<AnimationClip> clip = ClipBuilder("walk").translation(0, move).rotation(1, spin, Interpolation::step).build();
  ASSERT_TRUE(clip) << clip.error().message;
  EXPECT_EQ(clip->start, 12000);
  EXPECT_EQ(clip->duration, 96000);
  ASSERT_EQ(clip->channels.size(), 2u);
  EXPECT_EQ(clip->channels[1].path, AnimationPath::rotation);
  EXPECT_EQ(clip->samplers[1].interpolation, Interpolation::step);
}

TEST(ClipBuilder, CubicKeysOnALineStayOnTheLine) {
  // Catmull-Rom through collinear keys at uneven times is the straight line when
  // the speed is constant: x = 2 t.
  const Vec3Key keys[] = {{0.0, {0, 0, 0}}, {0.5, {1, 0, 0}}, {2.0, {4, 0, 0}}, {2.5, {5, 0, 0}}};
  AnimationClip clip = *ClipBuilder().translation(0, keys, Interpolation::cubic_spline).build();
  ASSERT_EQ(clip.samplers[0].values.size(), 4u * 3 * 3);
  for (double t = 0; t <= 2.5; t += 0.125) {
    float v[3];
    sample(clip.samplers[0], AnimationPath::translation, ticks_from_seconds(t), v);
    EXPECT_NEAR(v[0], 2 * t, 1e-5) << t;
  }
}

TEST(ClipBuilder, WeightsKeysNeedOneCount) {
  const WeightsKey keys[] = {{0.0, {0.0f, 1.0f}}, {1.0, {1.0f}}};
  Result<AnimationClip> clip = ClipBuilder("morph").weights(0, keys).build();
  ASSERT_FALSE(clip);
  EXPECT_EQ(clip.code(), ErrorCode::bad_format);
  EXPECT_NE(clip.error().message.find("clip 'morph': weights of node 0"), std::string::npos) << clip.error().message;
}

TEST(ValidateClip, ChecksTheClipAgainstTheScene) {
  Scene scene = test::two_clip_scene();
  const Vec3Key keys[] = {{0.0, {0, 0, 0}}};
  EXPECT_TRUE(validate_clip(*ClipBuilder().translation(1, keys).build(), scene));
  Status missing = validate_clip(*ClipBuilder("x").translation(5, keys).build(), scene);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.code(), ErrorCode::bad_format);
  EXPECT_NE(missing.error().message.find("node 5 does not exist"), std::string::npos);
  const WeightsKey w[] = {{0.0, {1.0f}}};
  Status no_targets = validate_clip(*ClipBuilder().weights(0, w).build(), scene);
  ASSERT_FALSE(no_targets);
  EXPECT_EQ(no_targets.code(), ErrorCode::bad_format);
  EXPECT_NE(no_targets.error().message.find("no targets"), std::string::npos);
  scene.nodes[0].use_matrix = true;
  const Status on_a_matrix = validate_clip(*ClipBuilder().translation(0, keys).build(), scene);
  EXPECT_FALSE(on_a_matrix);
  EXPECT_EQ(on_a_matrix.code(), ErrorCode::bad_format) << on_a_matrix.message();
  AnimationClip short_values = *ClipBuilder().translation(1, keys).build();
  short_values.samplers[0].values.pop_back();
  Status s = validate_clip(short_values, scene);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.code(), ErrorCode::bad_format);
  EXPECT_NE(s.error().message.find("2 values for 1 keys of 3"), std::string::npos) << s.error().message;
}

}  // namespace
}  // namespace facet
