// play, advance and apply allocate nothing once the player exists (the
// replacement operator new counts every allocation of this binary).
#include <gtest/gtest.h>

#include "runtime/animation/animation_player.h"
#include "tests/animation/animation_scenes.h"
#include "tests/support/counting_allocator.h"

namespace facet {
namespace {

TEST(PlayerAllocation, FramesAllocateNothing) {
  ASSERT_TRUE(test::allocations_are_counted());
  Scene scene = test::two_clip_scene();
  AnimationPlayer player = *AnimationPlayer::create(scene);
  const long before = test::allocation_count();
  const LayerId a = *player.play({.clip = 0, .mode = PlaybackMode::ping_pong});
  const LayerId b = *player.play({.clip = 2, .speed = 0.5f});
  for (int frame = 0; frame < 120; ++frame) {
    if (frame == 30) (void)player.crossfade(a, {.clip = 1}, ticks_per_second / 2);
    if (frame == 60) player.set_speed(b, 2.0f);
    player.advance(ticks_per_second / 60);
    player.apply(scene);
  }
  EXPECT_EQ(test::allocation_count(), before);
}

}  // namespace
}  // namespace facet
