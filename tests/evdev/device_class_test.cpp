// Device kinds by capabilities (backends/input/device_class.h): the devices
// a kiosk or handheld has, each described by the bits its driver sets.
#include "backends/input/device_class.h"

#include <linux/input.h>

#include <gtest/gtest.h>

#include <set>
#include <utility>

namespace facet::evdev {
namespace {

struct Bits {
  std::set<unsigned int> properties;
  std::set<std::pair<unsigned int, unsigned int>> codes;
  DeviceClass classify() const {
    return classify_device({[this](unsigned int p) { return properties.count(p) > 0; },
                            [this](unsigned int t, unsigned int c) {
                              return codes.count({t, c}) > 0;
                            }});
  }
};

TEST(DeviceClass, DirectMultitouchIsATouchscreen) {
  const Bits screen{{INPUT_PROP_DIRECT},
                    {{EV_KEY, BTN_TOUCH},
                     {EV_ABS, ABS_X},
                     {EV_ABS, ABS_Y},
                     {EV_ABS, ABS_MT_SLOT},
                     {EV_ABS, ABS_MT_POSITION_X},
                     {EV_ABS, ABS_MT_POSITION_Y}}};
  const DeviceClass found = screen.classify();
  EXPECT_EQ(found.kind, DeviceKind::touchscreen);
  EXPECT_TRUE(found.direct);
  EXPECT_TRUE(found.multitouch);
  EXPECT_TRUE(found.absolute_xy);
  EXPECT_STREQ(device_kind_name(found.kind), "touchscreen");
}

TEST(DeviceClass, ResistivePanelWithoutPropertiesIsATouchscreen) {
  const Bits ads7846{{}, {{EV_KEY, BTN_TOUCH}, {EV_ABS, ABS_X}, {EV_ABS, ABS_Y}, {EV_ABS, ABS_PRESSURE}}};
  const DeviceClass found = ads7846.classify();
  EXPECT_EQ(found.kind, DeviceKind::touchscreen);
  EXPECT_FALSE(found.multitouch);
}

TEST(DeviceClass, PointersAreNotTouchscreens) {
  const Bits touchpad{{INPUT_PROP_POINTER},
                      {{EV_KEY, BTN_TOUCH},
                       {EV_KEY, BTN_TOOL_FINGER},
                       {EV_ABS, ABS_MT_POSITION_X},
                       {EV_ABS, ABS_MT_POSITION_Y},
                       {EV_ABS, ABS_MT_SLOT}}};
  EXPECT_EQ(touchpad.classify().kind, DeviceKind::touchpad);
  const Bits tablet{{}, {{EV_KEY, BTN_LEFT}, {EV_ABS, ABS_X}, {EV_ABS, ABS_Y}}};
  EXPECT_EQ(tablet.classify().kind, DeviceKind::mouse);
  const Bits mouse{{}, {{EV_KEY, BTN_LEFT}, {EV_REL, REL_X}, {EV_REL, REL_Y}, {EV_REL, REL_WHEEL}}};
  const DeviceClass found = mouse.classify();
  EXPECT_EQ(found.kind, DeviceKind::mouse);
  EXPECT_TRUE(found.has_rotary);
}

TEST(DeviceClass, KnobsKeysAndTheRest) {
  const Bits knob{{}, {{EV_REL, REL_DIAL}}};
  EXPECT_EQ(knob.classify().kind, DeviceKind::rotary);
  const Bits knob_with_button{{}, {{EV_REL, REL_WHEEL}, {EV_KEY, KEY_ENTER}}};
  const DeviceClass both = knob_with_button.classify();
  EXPECT_EQ(both.kind, DeviceKind::rotary);
  EXPECT_TRUE(both.has_keys);
  const Bits buttons{{}, {{EV_KEY, KEY_POWER}, {EV_KEY, KEY_VOLUMEUP}}};
  EXPECT_EQ(buttons.classify().kind, DeviceKind::keys);
  const Bits accelerometer{{INPUT_PROP_ACCELEROMETER}, {{EV_ABS, ABS_Z}}};
  EXPECT_EQ(accelerometer.classify().kind, DeviceKind::other);
  EXPECT_STREQ(device_kind_name(DeviceKind::other), "other");
}

}  // namespace
}  // namespace facet::evdev
