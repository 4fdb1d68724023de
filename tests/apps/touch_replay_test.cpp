// facet-render's touch scene through the frame loop (apps/common/touch_run.h):
// a hand-made input stream replayed twice draws the same bytes, frame by
// frame; the input changes the picture; and a recording made while the loop
// consumes the stream replays to the same frames.
#include "apps/common/touch_run.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "backends/soft/soft_backend.h"
#include "tests/support/test_paths.h"

namespace facet::apps {
namespace {

std::uint64_t fnv(const ColorSurface& image) {
  const auto* bytes = static_cast<const std::uint8_t*>(image.pixels);
  const std::size_t size = std::size_t(image.height) * std::size_t(image.stride_bytes);
  std::uint64_t hash = 1469598103934665603ull;
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 1099511628211ull;
  return hash;
}

std::vector<std::uint64_t> frames(const std::string& replay, const std::string& record = {}) {
  soft::SoftBackend backend;
  std::vector<std::uint64_t> hashes;
  TouchRunDesc desc;
  desc.width = 96;
  desc.height = 64;
  desc.frames = 75;  // 2.5 s at 30 fps
  desc.replay_path = replay;
  desc.record_path = record;
  desc.backend = &backend;
  desc.user = &hashes;
  desc.frame_done = [](const ColorSurface& image, std::uint32_t, void* user) -> Status {
    static_cast<std::vector<std::uint64_t>*>(user)->push_back(fnv(image));
    return {};
  };
  const Status run = run_touch_frames(desc);
  EXPECT_TRUE(run.ok()) << run.message();
  return hashes;
}

std::string script() { return test::source_dir() + "/tests/apps/data/touch_script.rec"; }

TEST(TouchReplay, TwoReplaysDrawTheSameBytes) {
  const std::vector<std::uint64_t> first = frames(script()), second = frames(script());
  ASSERT_EQ(first.size(), 75u);
  EXPECT_EQ(first, second);
}

TEST(TouchReplay, TheInputChangesThePicture) {
  const std::vector<std::uint64_t> replayed = frames(script()), still = frames({});
  ASSERT_EQ(replayed.size(), still.size());
  EXPECT_EQ(replayed[0], still[0]) << "nothing has happened by the first frame";
  std::size_t differ = 0;
  for (std::size_t i = 0; i < replayed.size(); ++i) differ += replayed[i] != still[i];
  EXPECT_GT(differ, 50u);
}

TEST(TouchReplay, ARecordingOfTheStreamReplaysToTheSameFrames) {
  const std::string path = (std::filesystem::temp_directory_path() / "facet_touch_replay_test.rec").string();
  const std::vector<std::uint64_t> recorded = frames(script(), path);
  const std::vector<std::uint64_t> replayed = frames(path);
  std::filesystem::remove(path);
  EXPECT_EQ(replayed, recorded);
}

TEST(TouchReplay, ABadRecordIsRefusedNamingItsLine) {
  const std::string path = (std::filesystem::temp_directory_path() / "facet_touch_bad.rec").string();
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("facet-input-record 1\nstart_ns 0\n0 0 touch_down evdev 0 12 -1 0 0 0\n", f);
    std::fclose(f);
  }
  soft::SoftBackend backend;
  TouchRunDesc desc;
  desc.replay_path = path;
  desc.backend = &backend;
  const Status run = run_touch_frames(desc);
  std::filesystem::remove(path);
  ASSERT_FALSE(run.ok());
  EXPECT_EQ(run.message(), "--replay " + path + ":3: slot 12 is outside 0..9");
}

}  // namespace
}  // namespace facet::apps
