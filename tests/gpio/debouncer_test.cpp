// Software debounce from edge timestamps (backends/gpio/debouncer.h):
// bounces inside the period, a release during it, a short glitch, the timer
// deadline, edges exactly at the period's end.
#include "backends/gpio/debouncer.h"

#include <gtest/gtest.h>

#include <vector>

namespace facet::gpio {
namespace {

constexpr std::int64_t ms = 1000000;

struct TimedEdge {
  std::int64_t time_ns;
  bool level;
};

// Feeds edges as GpioInput does (expire at each edge's time first, and at the
// deadline when it comes before the next edge), then runs the timer out.
std::vector<DebouncedChange> run(Debouncer& debouncer, const std::vector<TimedEdge>& edges) {
  std::vector<DebouncedChange> changes;
  for (const TimedEdge& edge : edges) {
    if (auto due = debouncer.deadline(); due && *due <= edge.time_ns)
      if (auto change = debouncer.expire(*due)) changes.push_back(*change);
    if (auto change = debouncer.expire(edge.time_ns)) changes.push_back(*change);
    if (auto change = debouncer.edge(edge.time_ns, edge.level)) changes.push_back(*change);
  }
  while (auto due = debouncer.deadline())
    if (auto change = debouncer.expire(*due)) changes.push_back(*change);
  return changes;
}

TEST(Debouncer, BouncyPressAndReleaseGiveOneEachAtTheirFirstEdge) {
  Debouncer debouncer(10 * ms);
  debouncer.reset(false);
  const auto changes = run(debouncer, {{100 * ms, true},
                                       {101 * ms, false},
                                       {102 * ms, true},
                                       {103 * ms, false},
                                       {104 * ms, true},
                                       {300 * ms, false},
                                       {301 * ms, true},
                                       {302 * ms, false}});
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_TRUE(changes[0].level);
  EXPECT_EQ(changes[0].time_ns, 100 * ms);
  EXPECT_FALSE(changes[1].level);
  EXPECT_EQ(changes[1].time_ns, 300 * ms);
  EXPECT_FALSE(debouncer.level());
}

TEST(Debouncer, LineLeftAtTheOtherLevelIsReportedAtThePeriodsEnd) {
  Debouncer debouncer(10 * ms);
  debouncer.reset(false);
  // A glitch: up and down again inside the period.
  EXPECT_TRUE(debouncer.edge(50 * ms, true).has_value());
  EXPECT_FALSE(debouncer.edge(52 * ms, false).has_value());
  ASSERT_TRUE(debouncer.deadline().has_value());
  EXPECT_EQ(*debouncer.deadline(), 60 * ms);
  EXPECT_FALSE(debouncer.expire(59 * ms).has_value());
  const auto change = debouncer.expire(60 * ms);
  ASSERT_TRUE(change.has_value());
  EXPECT_FALSE(change->level);
  EXPECT_EQ(change->time_ns, 52 * ms);
  EXPECT_FALSE(debouncer.deadline().has_value());
}

TEST(Debouncer, NoDeadlineWhileTheLineStandsWhereReported) {
  Debouncer debouncer(10 * ms);
  debouncer.reset(false);
  EXPECT_FALSE(debouncer.deadline().has_value());
  ASSERT_TRUE(debouncer.edge(10 * ms, true).has_value());
  EXPECT_FALSE(debouncer.deadline().has_value());
  EXPECT_FALSE(debouncer.edge(12 * ms, false).has_value());
  EXPECT_TRUE(debouncer.deadline().has_value());
  EXPECT_FALSE(debouncer.edge(14 * ms, true).has_value());
  EXPECT_FALSE(debouncer.deadline().has_value());
}

TEST(Debouncer, ReportedChangesAreAPeriodApartAndEndAtTheLinesLevel) {
  Debouncer debouncer(5 * ms);
  debouncer.reset(false);
  // A line toggled every 2 ms for 40 ms, ending high.
  std::vector<TimedEdge> edges;
  for (int i = 0; i < 21; ++i) edges.push_back({std::int64_t{i} * 2 * ms, i % 2 == 0});
  const auto changes = run(debouncer, edges);
  ASSERT_FALSE(changes.empty());
  for (std::size_t i = 1; i < changes.size(); ++i) {
    EXPECT_NE(changes[i].level, changes[i - 1].level) << "change " << i;
    EXPECT_GE(changes[i].time_ns - changes[i - 1].time_ns, 4 * ms) << "change " << i;
  }
  EXPECT_TRUE(changes.back().level);
  EXPECT_TRUE(debouncer.level());
}

TEST(Debouncer, EdgeAfterThePeriodIsReportedAtOnce) {
  Debouncer debouncer(10 * ms);
  debouncer.reset(true);
  ASSERT_TRUE(debouncer.edge(0, false).has_value());
  const auto change = debouncer.edge(10 * ms, true);
  ASSERT_TRUE(change.has_value());
  EXPECT_TRUE(change->level);
}

TEST(Debouncer, ZeroPeriodPassesEveryChange) {
  Debouncer debouncer(0);
  debouncer.reset(false);
  const auto changes = run(debouncer, {{1, true}, {2, false}, {3, true}});
  EXPECT_EQ(changes.size(), 3u);
}

}  // namespace
}  // namespace facet::gpio
