// The GBM display without a card: open() says which node it could not use and
// why, as the DRM display's selection code (which it shares) words it. The
// display itself, its flips and buffer objects, is tested on the emulated
// board (tests/board/gbm_display_test.cpp).
#include <gtest/gtest.h>

#include <string>

#include "backends/display/gbm/gbm_display.h"

namespace facet::gbm {
namespace {

TEST(GbmDisplay, ANodeThatIsNotThereIsNamedInTheError) {
  drm::DrmDisplayDesc desc;
  desc.display.device = "/nonexistent/dri/card7";
  desc.log.write = [](void*, std::string_view) {};
  Result<std::unique_ptr<GbmDisplay>> display = GbmDisplay::open(desc);
  ASSERT_FALSE(display.ok());
  EXPECT_NE(display.error().message.find("/nonexistent/dri/card7"), std::string::npos) << display.error().message;
}

TEST(GbmDisplay, ABadDescIsRefusedBeforeAnyCardIsOpened) {
  drm::DrmDisplayDesc desc;
  desc.display.buffers = 5;
  Result<std::unique_ptr<GbmDisplay>> display = GbmDisplay::open(desc);
  ASSERT_FALSE(display.ok());
  EXPECT_EQ(display.error().code, ErrorCode::invalid_argument) << display.error().message;
  EXPECT_NE(display.error().message.find("buffers"), std::string::npos) << display.error().message;
}

}  // namespace
}  // namespace facet::gbm
