// The device pool on the real poll() loop (backends/input/evdev_input.h),
// without input devices: nodes that are no evdev device, missing nodes, a
// node refused to the user, hotplug in a temporary folder. Each failure is a
// line in the log naming the node, and the pool keeps going. Real devices
// are the board's (tests/board/evdev_input_board_test.cpp).
#include "backends/input/evdev_input.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "backends/loop/event_loop.h"
#include "runtime/input/input_queue.h"
#include "tests/evdev/log_lines.h"

namespace facet::evdev {
namespace {

using test::LogLines;

class EvdevInputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() / ("facet-evdev-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
    std::filesystem::permissions(folder_, std::filesystem::perms::all);
    auto loop = loop::EventLoop::create({.quit_on_signals = false});
    ASSERT_TRUE(loop) << loop.error().message;
    loop_ = std::move(*loop);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  EvdevInputDesc desc() {
    EvdevInputDesc desc;
    desc.input_dir = folder_.string();
    desc.touch.logical_width = 800;
    desc.touch.logical_height = 480;
    desc.log = log_.sink();
    return desc;
  }
  std::filesystem::path folder_;
  std::unique_ptr<loop::EventLoop> loop_;
  input::InputQueue queue_{64};
  LogLines log_;
};

TEST_F(EvdevInputTest, NodesThatAreNoInputDeviceAreNamedAndSkipped) {
  EvdevInputDesc wanted = desc();
  wanted.devices = {"/dev/null", (folder_ / "event9").string()};
  auto input = EvdevInput::create(wanted, *loop_, queue_);
  ASSERT_TRUE(input) << input.error().message;
  EXPECT_EQ((*input)->open_count(), 0u);
  EXPECT_TRUE(log_.has("input: /dev/null is not an evdev node")) << log_.all();
  EXPECT_TRUE(log_.has("event9: no such node")) << log_.all();
}

TEST_F(EvdevInputTest, TouchesNeedTheDisplaysSize) {
  EvdevInputDesc wanted = desc();
  wanted.touch.logical_width = 0;
  EXPECT_EQ(EvdevInput::create(wanted, *loop_, queue_).code(), ErrorCode::invalid_argument);
}

TEST_F(EvdevInputTest, HotplugSeesANewNodeWhileTheLoopRuns) {
  auto input = EvdevInput::create(desc(), *loop_, queue_);
  ASSERT_TRUE(input);
  EXPECT_TRUE((*input)->hotplug_active());
  std::ofstream((folder_ / "event3").string()) << "not a device";
  std::ofstream((folder_ / "mouse0").string()) << "not an event node";
  for (int i = 0; i < 20 && !log_.has("event3"); ++i) ASSERT_TRUE(loop_->wait_until(monotonic_now_ns() + 50'000'000));
  EXPECT_TRUE(log_.has((folder_ / "event3").string() + " is not a character device")) << log_.all();
  EXPECT_FALSE(log_.has("mouse0")) << log_.all();
  std::filesystem::remove(folder_ / "event3");
  ASSERT_TRUE(loop_->wait_until(monotonic_now_ns() + 20'000'000));
  EXPECT_EQ((*input)->open_count(), 0u);
}

// A listed node that is not there yet is tried again when the folder changes.
TEST_F(EvdevInputTest, AListedNodeIsTriedAgainWhenItAppears) {
  EvdevInputDesc wanted = desc();
  const std::string node = (folder_ / "event5").string();
  wanted.devices = {node};
  auto input = EvdevInput::create(wanted, *loop_, queue_);
  ASSERT_TRUE(input);
  EXPECT_TRUE(log_.has(node + ": no such node")) << log_.all();
  std::ofstream(node) << "not a device";
  for (int i = 0; i < 20 && !log_.has("not a character device"); ++i)
    ASSERT_TRUE(loop_->wait_until(monotonic_now_ns() + 50'000'000));
  EXPECT_TRUE(log_.has(node + " is not a character device")) << log_.all();
}

TEST_F(EvdevInputTest, NoHotplugWithoutTheFolderAndItSaysSo) {
  EvdevInputDesc wanted = desc();
  wanted.input_dir = (folder_ / "missing").string();
  auto input = EvdevInput::create(wanted, *loop_, queue_);
  ASSERT_TRUE(input);
  EXPECT_FALSE((*input)->hotplug_active());
  EXPECT_TRUE(log_.has("no hotplug: inotify_add_watch " + wanted.input_dir)) << log_.all();
}

// As a user the node refuses (root drops to nobody in a child): the log says
// which node and why, and the pool is made all the same.
TEST_F(EvdevInputTest, ARefusedNodeIsReportedAndTheProgramGoesOn) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to make a node another user cannot open";
  const std::string node = (folder_ / "event2").string();
  std::ofstream(node) << "";
  ::chmod(node.c_str(), 0600);
  const pid_t child = ::fork();
  if (child == 0) {
    if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(3);
    auto input = EvdevInput::create(desc(), *loop_, queue_);
    if (!input) ::_exit(4);
    const bool says_so = log_.has("cannot open " + node + ": Permission denied") && log_.has("only its owner 'root'");
    ::_exit(says_so ? 0 : 2);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace facet::evdev
