// Hotplug's pieces (backends/input/hotplug_watch.h): inotify on a temporary
// folder sees nodes appear, change and go; the retry table's backoff; the
// timer fires.
#include "backends/input/hotplug_watch.h"

#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace facet::evdev {
namespace {

struct Change {
  NodeChange change;
  std::string name;
  friend bool operator==(const Change&, const Change&) = default;
};

void record(NodeChange change, const char* name, void* user) {
  static_cast<std::vector<Change>*>(user)->push_back({change, name});
}

TEST(HotplugWatch, SeesNodesAppearChangeAndGo) {
  const auto folder = std::filesystem::temp_directory_path() / ("facet-hotplug-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  auto watch = HotplugWatch::open(folder.string());
  ASSERT_TRUE(watch) << watch.error().message;
  const std::string node = (folder / "event7").string();
  std::ofstream(node) << "";
  ::chmod(node.c_str(), 0660);
  std::filesystem::remove(node);
  pollfd ready{watch->fd(), POLLIN, 0};
  ASSERT_EQ(::poll(&ready, 1, 1000), 1);
  std::vector<Change> changes;
  watch->read(record, &changes);
  std::filesystem::remove_all(folder);
  // The create, then IN_ATTRIB for the write's close and the chmod (at least one), then the delete.
  ASSERT_GE(changes.size(), 3u);
  EXPECT_EQ(changes.front(), (Change{NodeChange::appeared, "event7"}));
  EXPECT_EQ(changes.back(), (Change{NodeChange::removed, "event7"}));
  EXPECT_NE(std::find(changes.begin(), changes.end(), Change{NodeChange::changed, "event7"}), changes.end());
}

TEST(HotplugWatch, AFolderThatIsNotThereIsNamed) {
  auto watch = HotplugWatch::open("/nonexistent/input");
  ASSERT_FALSE(watch);
  EXPECT_EQ(watch.code(), ErrorCode::device_unavailable);
  EXPECT_NE(watch.error().message.find("/nonexistent/input"), std::string::npos);
}

TEST(RetryBackoff, DoublesItsDelayAndGivesUp) {
  RetryBackoff backoff;
  ASSERT_TRUE(backoff.schedule("/dev/input/event4", 0));
  EXPECT_TRUE(backoff.schedule("/dev/input/event4", 5));  // once only
  EXPECT_EQ(backoff.next_due(), RetryBackoff::first_delay_ns);
  bool last = false;
  EXPECT_FALSE(backoff.take_due(RetryBackoff::first_delay_ns - 1, last));
  std::int64_t now = RetryBackoff::first_delay_ns;
  int attempts = 0;
  std::vector<std::int64_t> delays;
  while (auto path = backoff.take_due(now, last)) {
    EXPECT_EQ(*path, "/dev/input/event4");
    ++attempts;
    if (last) break;
    delays.push_back(*backoff.next_due() - now);
    now = *backoff.next_due();
  }
  EXPECT_EQ(attempts, RetryBackoff::max_attempts);
  ASSERT_EQ(delays.size(), std::size_t(RetryBackoff::max_attempts - 1));
  for (std::size_t i = 1; i < delays.size(); ++i) EXPECT_EQ(delays[i], 2 * delays[i - 1]);
  EXPECT_FALSE(backoff.waiting("/dev/input/event4"));
  EXPECT_FALSE(backoff.next_due());
}

TEST(RetryBackoff, HurryCancelAndAFullTable) {
  RetryBackoff backoff;
  ASSERT_TRUE(backoff.schedule("a", 0));
  backoff.hurry("a", 3);
  bool last = false;
  EXPECT_EQ(backoff.take_due(3, last), "a");
  backoff.cancel("a");
  EXPECT_FALSE(backoff.waiting("a"));
  for (std::size_t i = 0; i < RetryBackoff::capacity; ++i) EXPECT_TRUE(backoff.schedule(std::to_string(i), 0));
  EXPECT_FALSE(backoff.schedule("one more", 0));
}

TEST(RetryTimer, FiresAtItsTime) {
  auto timer = RetryTimer::open();
  ASSERT_TRUE(timer);
  timer->arm(monotonic_now_ns() + 5'000'000);
  pollfd ready{timer->fd(), POLLIN, 0};
  ASSERT_EQ(::poll(&ready, 1, 2000), 1);
  timer->acknowledge();
  EXPECT_EQ(::poll(&ready, 1, 0), 0);
  timer->arm(std::nullopt);
  EXPECT_EQ(::poll(&ready, 1, 20), 0);
}

}  // namespace
}  // namespace facet::evdev
