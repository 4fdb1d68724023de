// input.keys through libevdev's names into an ActionMap (backends/input/key_names.h).
#include "backends/input/key_names.h"

#include <linux/input.h>

#include <gtest/gtest.h>

namespace facet::evdev {
namespace {

TEST(KeyNames, BindsKeyAndButtonNamesToActions) {
  input::ActionMap actions;
  ASSERT_TRUE(bind_key_names({{"KEY_ENTER", "select"}, {"KEY_ESC", "back"}, {"BTN_SOUTH", "select"}}, actions));
  const auto select = actions.find("select"), back = actions.find("back");
  ASSERT_TRUE(select && back);
  EXPECT_EQ(actions.action_for_key(KEY_ENTER), *select);
  EXPECT_EQ(actions.action_for_key(BTN_SOUTH), *select);
  EXPECT_EQ(actions.action_for_key(KEY_ESC), *back);
  EXPECT_EQ(actions.action_for_key(KEY_A), input::no_action);
}

TEST(KeyNames, RefusesANameThatIsNoKey) {
  input::ActionMap actions;
  const Status status = bind_key_names({{"KEY_ENTRE", "select"}}, actions);
  EXPECT_EQ(status.code(), ErrorCode::invalid_argument);
  EXPECT_NE(status.message().find("'KEY_ENTRE' is not an evdev key name"), std::string::npos) << status.message();
  EXPECT_EQ(bind_key_names({{"ABS_X", "select"}}, actions).code(), ErrorCode::invalid_argument);
  EXPECT_EQ(bind_key_names({{"KEY_ENTER", ""}}, actions).code(), ErrorCode::invalid_argument);
}

}  // namespace
}  // namespace facet::evdev
