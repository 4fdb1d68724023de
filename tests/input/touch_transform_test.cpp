#include "runtime/input/touch_transform.h"

#include <gtest/gtest.h>

#include "runtime/input/input_event.h"

namespace facet::input {
namespace {

// A 0..1023 touch foil on a 320x240 logical image; coordinates worked by hand.
TouchTransform make(Rotation rotation, std::array<double, 6> calibration = {1, 0, 0, 0, 1, 0}, bool follows = true) {
  TouchTransformDesc desc;
  desc.x = {0, 1023};
  desc.y = {0, 1023};
  desc.calibration = calibration;
  desc.rotation = rotation;
  desc.follows_rotation = follows;
  desc.logical_width = 320;
  desc.logical_height = 240;
  auto t = TouchTransform::make(desc);
  EXPECT_TRUE(t.ok()) << t.error().message;
  return std::move(t).value();
}

constexpr std::int32_t px(double p) { return std::int32_t(p * touch_subpixels); }

TEST(TouchTransform, UnturnedScalesTheRange) {
  EXPECT_EQ(make(Rotation::none).map(512, 256), (TouchPoint{px(160), px(60)}));
}

TEST(TouchTransform, Turned90TakesThePanelsTopLeftToTheLogicalBottomLeft) {
  // Panel 240x320: raw (512, 0) is panel (120, 0); 90 maps (x, y) to (y, 240 - x).
  EXPECT_EQ(make(Rotation::cw90).map(512, 0), (TouchPoint{px(0), px(120)}));
}

TEST(TouchTransform, Turned180) {
  // Panel 320x240: raw (256, 768) is panel (80, 180); 180 maps it to (240, 60).
  EXPECT_EQ(make(Rotation::cw180).map(256, 768), (TouchPoint{px(240), px(60)}));
}

TEST(TouchTransform, Turned270) {
  // Panel 240x320: raw (0, 512) is panel (0, 160); 270 maps (x, y) to (320 - y, x).
  EXPECT_EQ(make(Rotation::cw270).map(0, 512), (TouchPoint{px(160), px(0)}));
}

TEST(TouchTransform, CalibrationMirrorsBeforeTheTurn) {
  // x' = 1 - x: raw x 256 (u 0.25) lands at 0.75 of the width.
  EXPECT_EQ(make(Rotation::none, {-1, 0, 1, 0, 1, 0}).map(256, 512), (TouchPoint{px(240), px(120)}));
  // Turned 90 as well: panel (180, 160) goes to (160, 60).
  EXPECT_EQ(make(Rotation::cw90, {-1, 0, 1, 0, 1, 0}).map(256, 512), (TouchPoint{px(160), px(60)}));
}

TEST(TouchTransform, TouchThatDoesNotFollowTheRotationIsLogicalAlready) {
  EXPECT_EQ(make(Rotation::cw90, {1, 0, 0, 0, 1, 0}, false).map(512, 256), (TouchPoint{px(160), px(60)}));
}

TEST(TouchTransform, AbsurdValuesClampToTheImage) {
  const TouchTransform t = make(Rotation::none);
  EXPECT_EQ(t.map(-2147483647 - 1, 2147483647), (TouchPoint{0, px(240) - 1}));
}

TEST(TouchTransform, RefusesAnEmptyRangeAndAMissingSize) {
  TouchTransformDesc desc;
  desc.x = {5, 5};
  desc.y = {0, 10};
  desc.logical_width = 10;
  desc.logical_height = 10;
  EXPECT_FALSE(TouchTransform::make(desc).ok());
  desc.x = {0, 10};
  desc.logical_height = 0;
  EXPECT_FALSE(TouchTransform::make(desc).ok());
}

}  // namespace
}  // namespace facet::input
