// The quadrature decoder (backends/gpio/quadrature_decoder.h) on synthetic
// edge sequences: turns both ways in both step modes, bounce on one contact,
// missed edges (an invalid transition never counts the wrong way).
#include "backends/gpio/quadrature_decoder.h"

#include <gtest/gtest.h>

#include <vector>

namespace facet::gpio {
namespace {

struct QuarterEdge {
  int line;
  bool level;
};

// One full clockwise cycle from rest (00): A up, B up, A down, B down.
const std::vector<QuarterEdge> clockwise = {{0, true}, {1, true}, {0, false}, {1, false}};
const std::vector<QuarterEdge> anticlockwise = {{1, true}, {0, true}, {1, false}, {0, false}};

std::int32_t feed(QuadratureDecoder& decoder, const std::vector<QuarterEdge>& edges) {
  std::int32_t detents = 0;
  for (const QuarterEdge& edge : edges) detents += decoder.edge(edge.line, edge.level);
  return detents;
}

std::vector<QuarterEdge> repeated(const std::vector<QuarterEdge>& cycle, int times) {
  std::vector<QuarterEdge> edges;
  for (int i = 0; i < times; ++i) edges.insert(edges.end(), cycle.begin(), cycle.end());
  return edges;
}

TEST(QuadratureDecoder, FullStepCountsOneDetentPerCycleEachWay) {
  QuadratureDecoder decoder(EncoderStep::full);
  EXPECT_EQ(feed(decoder, repeated(clockwise, 5)), 5);
  EXPECT_EQ(feed(decoder, repeated(anticlockwise, 3)), -3);
  EXPECT_EQ(decoder.invalid(), 0u);
}

TEST(QuadratureDecoder, FullStepCountsAtRestOnly) {
  QuadratureDecoder decoder(EncoderStep::full);
  EXPECT_EQ(decoder.edge(0, true), 0);
  EXPECT_EQ(decoder.edge(1, true), 0);
  EXPECT_EQ(decoder.edge(0, false), 0);
  EXPECT_EQ(decoder.edge(1, false), 1);
}

TEST(QuadratureDecoder, HalfStepCountsTwoDetentsPerCycle) {
  QuadratureDecoder decoder(EncoderStep::half);
  EXPECT_EQ(feed(decoder, repeated(clockwise, 4)), 8);
  EXPECT_EQ(feed(decoder, repeated(anticlockwise, 2)), -4);
  // The first detent of a cycle is at 11.
  EXPECT_EQ(decoder.edge(0, true), 0);
  EXPECT_EQ(decoder.edge(1, true), 1);
}

TEST(QuadratureDecoder, BounceOnOneContactNetsNothing) {
  for (EncoderStep step : {EncoderStep::full, EncoderStep::half}) {
    QuadratureDecoder decoder(step);
    // A chatters at rest, then the knob goes one cycle with B bouncing at its edge.
    const std::vector<QuarterEdge> edges = {{0, true},  {0, false}, {0, true},  {0, false}, {0, true},  {1, true},
                                            {1, false}, {1, true},  {1, false}, {1, true},  {0, false}, {1, false}};
    EXPECT_EQ(feed(decoder, edges), step == EncoderStep::full ? 1 : 2) << "step " << int(step);
  }
}

TEST(QuadratureDecoder, StepBackBeforeRestCountsNothing) {
  QuadratureDecoder decoder(EncoderStep::full);
  EXPECT_EQ(feed(decoder, {{0, true}, {1, true}, {0, false}, {0, true}, {1, false}, {0, false}}), 0);
}

TEST(QuadratureDecoder, InvalidTransitionIsDroppedNotCountedBackwards) {
  QuadratureDecoder decoder(EncoderStep::full);
  // 00 -> 11 at once: both lines changed between two samples.
  EXPECT_EQ(decoder.sample(true, true), 0);
  EXPECT_EQ(decoder.invalid(), 1u);
  EXPECT_EQ(decoder.state(), 3);
  // Then the rest of a clockwise cycle: two quarter steps, not enough for a detent, none the wrong way.
  EXPECT_EQ(decoder.sample(false, true), 0);
  EXPECT_EQ(decoder.sample(false, false), 0);
  // And a whole cycle after it counts again.
  EXPECT_EQ(feed(decoder, clockwise), 1);
}

TEST(QuadratureDecoder, MissedEdgesNeverCountTheWrongWay) {
  for (EncoderStep step : {EncoderStep::full, EncoderStep::half}) {
    for (std::size_t missed = 0; missed < 4; ++missed) {
      QuadratureDecoder decoder(step);
      std::vector<QuarterEdge> edges = repeated(clockwise, 6);
      // One edge of the third cycle never arrives.
      edges.erase(edges.begin() + static_cast<std::ptrdiff_t>(8 + missed));
      const std::int32_t detents = feed(decoder, edges);
      const std::int32_t all = step == EncoderStep::full ? 6 : 12;
      EXPECT_GE(detents, all - 2) << "step " << int(step) << ", edge " << missed << " missed";
      EXPECT_LE(detents, all) << "step " << int(step) << ", edge " << missed << " missed";
    }
  }
}

TEST(QuadratureDecoder, RepeatedLevelIsCountedInvalid) {
  QuadratureDecoder decoder;
  EXPECT_EQ(decoder.edge(0, true), 0);
  EXPECT_EQ(decoder.edge(0, true), 0);
  EXPECT_EQ(decoder.invalid(), 1u);
  EXPECT_EQ(decoder.state(), 2);
}

TEST(QuadratureDecoder, ResetStartsFromTheLinesLevels) {
  QuadratureDecoder decoder(EncoderStep::full);
  decoder.reset(true, false);
  EXPECT_EQ(decoder.state(), 2);
  // From 10 clockwise: B up, A down, B down reaches rest: three quarter steps, one detent.
  EXPECT_EQ(feed(decoder, {{1, true}, {0, false}, {1, false}}), 1);
}

}  // namespace
}  // namespace facet::gpio
