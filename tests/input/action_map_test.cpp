#include "runtime/input/action_map.h"

#include <gtest/gtest.h>

namespace facet::input {
namespace {

TEST(ActionMap, InternGivesOneIndexAName) {
  ActionMap map;
  const auto next = map.intern("next");
  const auto back = map.intern("back");
  ASSERT_TRUE(next.ok() && back.ok());
  EXPECT_NE(next.value(), back.value());
  EXPECT_EQ(map.intern("next").value(), next.value());
  EXPECT_EQ(map.name(back.value()), "back");
  EXPECT_EQ(map.name(99), "");
  EXPECT_FALSE(map.intern("").ok());
}

TEST(ActionMap, KeysTakeTheirBoundAction) {
  ActionMap map;
  const std::int16_t select = map.intern("select").value();
  ASSERT_TRUE(map.bind_key(28, select).ok());  // KEY_ENTER
  InputEvent enter;
  enter.kind = EventKind::key;
  enter.code = 28;
  map.apply(enter);
  EXPECT_EQ(enter.action, select);
  InputEvent other = enter;
  other.code = 1;
  other.action = no_action;
  map.apply(other);
  EXPECT_EQ(other.action, no_action);
}

TEST(ActionMap, AProducersOwnActionStays) {
  ActionMap map;
  const std::int16_t a = map.intern("a").value(), b = map.intern("b").value();
  ASSERT_TRUE(map.bind_key(0, a).ok());
  InputEvent gpio;
  gpio.kind = EventKind::key;
  gpio.action = b;
  map.apply(gpio);
  EXPECT_EQ(gpio.action, b);
}

TEST(ActionMap, RefusesUnknownActionsAndOverflow) {
  ActionMap map;
  EXPECT_EQ(map.bind_key(1, 0).error().code, ErrorCode::invalid_handle);
  for (std::size_t i = 0; i < ActionMap::max_actions; ++i) ASSERT_TRUE(map.intern("a" + std::to_string(i)).ok());
  EXPECT_EQ(map.intern("one more").error().code, ErrorCode::pool_full);
  for (std::uint16_t code = 0; code < ActionMap::max_key_bindings; ++code) ASSERT_TRUE(map.bind_key(code, 0).ok());
  EXPECT_EQ(map.bind_key(9999, 0).error().code, ErrorCode::pool_full);
  EXPECT_TRUE(map.bind_key(3, 1).ok());  // rebinding needs no room
  EXPECT_EQ(map.action_for_key(3), 1);
}

}  // namespace
}  // namespace facet::input
