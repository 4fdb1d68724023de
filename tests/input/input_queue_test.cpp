#include "runtime/input/input_queue.h"

#include <gtest/gtest.h>

namespace facet::input {
namespace {

InputEvent touch(EventKind kind, std::int8_t slot, std::int32_t x, std::int64_t t = 0) {
  InputEvent e;
  e.kind = kind;
  e.slot = slot;
  e.x = x;
  e.time_ns = t;
  return e;
}

TEST(InputQueue, PopsInPushOrder) {
  InputQueue queue(4);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(queue.push(touch(EventKind::touch_move, 0, i)));
  InputEvent out;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(queue.pop(out));
    EXPECT_EQ(out.x, i);
  }
  EXPECT_FALSE(queue.pop(out));
  EXPECT_TRUE(queue.empty());
}

TEST(InputQueue, WrapsAroundItsRing) {
  InputQueue queue(3);
  InputEvent out;
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(queue.push(touch(EventKind::touch_down, 0, i)));
    ASSERT_TRUE(queue.pop(out));
    EXPECT_EQ(out.x, i);
  }
}

TEST(InputQueue, FullQueueMergesAMoveIntoTheContactsLastMove) {
  InputQueue queue(3);
  ASSERT_TRUE(queue.push(touch(EventKind::touch_down, 0, 1)));
  ASSERT_TRUE(queue.push(touch(EventKind::touch_move, 0, 2)));
  ASSERT_TRUE(queue.push(touch(EventKind::touch_down, 1, 50)));
  EXPECT_TRUE(queue.push(touch(EventKind::touch_move, 0, 3, 99)));
  EXPECT_EQ(queue.stats().coalesced, 1u);
  InputEvent out;
  ASSERT_TRUE(queue.pop(out));
  ASSERT_TRUE(queue.pop(out));
  EXPECT_EQ(out.kind, EventKind::touch_move);
  EXPECT_EQ(out.x, 3);
  EXPECT_EQ(out.time_ns, 99);
}

TEST(InputQueue, FullQueueRefusesWhatCannotMerge) {
  InputQueue queue(2);
  ASSERT_TRUE(queue.push(touch(EventKind::touch_down, 0, 1)));
  ASSERT_TRUE(queue.push(touch(EventKind::touch_up, 0, 1)));
  // The slot's newest event is an up: a move cannot pass it.
  EXPECT_FALSE(queue.push(touch(EventKind::touch_move, 0, 5)));
  EXPECT_FALSE(queue.push(touch(EventKind::touch_down, 2, 5)));
  EXPECT_EQ(queue.stats().refused, 2u);
  EXPECT_EQ(queue.size(), 2u);
}

TEST(InputQueue, AFloodCostsOnlyItsCapacity) {
  InputQueue queue(16);
  ASSERT_TRUE(queue.push(touch(EventKind::touch_down, 0, 0)));
  for (int i = 0; i < 100000; ++i) queue.push(touch(EventKind::touch_move, 0, i));
  EXPECT_EQ(queue.size(), 16u);
  EXPECT_EQ(queue.bytes(), 16 * sizeof(InputEvent));
  InputEvent out, last;
  while (queue.pop(out)) last = out;
  EXPECT_EQ(last.x, 99999);
}

}  // namespace
}  // namespace facet::input
