// The console session's choices without a console: which devices are VTs,
// display.vt off touching nothing, and a tty named that is not a VT refused
// with its name. (The console modes themselves, and VT switching, are tested
// on the emulated board: tests/board/vt_session_test.cpp.)
#include "backends/display/vt/vt_session.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace facet::vt {
namespace {

TEST(VtTty, OnlyTtyOneToSixtyThreeAreVirtualTerminals) {
  EXPECT_TRUE(is_vt_device(4, 1));
  EXPECT_TRUE(is_vt_device(4, 63));
  EXPECT_FALSE(is_vt_device(4, 0)) << "/dev/tty0 is whichever VT is in front, not one";
  EXPECT_FALSE(is_vt_device(4, 64)) << "/dev/ttyS0 shares the major";
  EXPECT_FALSE(is_vt_device(5, 1)) << "/dev/console";
  EXPECT_FALSE(is_vt_device(136, 1)) << "a pty";
  EXPECT_FALSE(is_vt_device(204, 64)) << "/dev/ttyAMA0";
  EXPECT_EQ(vt_path(7), "/dev/tty7");
}

struct Lines {
  std::vector<std::string> lines;
};

void keep_line(void* user, std::string_view line) { static_cast<Lines*>(user)->lines.emplace_back(line); }

TEST(VtSession, OffLeavesTheConsoleAsItIsAndSaysSo) {
  Lines log;
  VtSessionDesc desc;
  desc.use = VtUse::off;
  desc.log = {keep_line, &log};
  auto session = VtSession::open(desc);
  ASSERT_TRUE(session.ok()) << session.error().message;
  EXPECT_EQ((*session)->owner(), VtOwner::none);
  EXPECT_TRUE((*session)->tty().empty());
  EXPECT_FALSE((*session)->switching());
  ASSERT_EQ(log.lines.size(), 1u);
  EXPECT_NE(log.lines[0].find("display.vt off"), std::string::npos) << log.lines[0];
}

TEST(VtSession, ATtyNamedThatIsNotAVtIsRefusedNamingIt) {
  VtSessionDesc desc;
  desc.tty = "/dev/null";
  auto session = VtSession::open(desc);
  ASSERT_FALSE(session.ok());
  EXPECT_EQ(session.code(), ErrorCode::invalid_argument);
  EXPECT_NE(session.error().message.find("/dev/null: not a virtual terminal"), std::string::npos)
      << session.error().message;
}

TEST(VtSession, ATtyThatCannotBeOpenedIsRefusedNamingIt) {
  VtSessionDesc desc;
  desc.tty = "/nonexistent/tty9";
  auto session = VtSession::open(desc);
  ASSERT_FALSE(session.ok());
  EXPECT_EQ(session.code(), ErrorCode::device_unavailable);
  EXPECT_NE(session.error().message.find("/nonexistent/tty9: cannot be opened"), std::string::npos)
      << session.error().message;
}

}  // namespace
}  // namespace facet::vt
