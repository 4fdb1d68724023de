// runtime/core/checked_arithmetic.h at the edges: sums and products that just
// fit and just wrap 64 bits, the range checks a loader makes of file offsets,
// and a tally that saturates instead of wrapping.
#include "runtime/core/checked_arithmetic.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace facet {
namespace {

constexpr std::uint64_t max64 = UINT64_MAX;

TEST(CheckedArithmetic, AddAndMultiplyFitOrSayNot) {
  EXPECT_EQ(checked_add<std::uint64_t>(max64 - 1, 1), max64);
  EXPECT_FALSE(checked_add<std::uint64_t>(max64, 1));
  EXPECT_FALSE(checked_add<std::uint64_t>(0xFFFFFFFFFFFFFFF0u, 36));
  EXPECT_EQ(checked_mul<std::uint64_t>(std::uint64_t{1} << 32, (std::uint64_t{1} << 32) - 1),
            max64 - ((std::uint64_t{1} << 32) - 1));
  EXPECT_FALSE(checked_mul<std::uint64_t>(std::uint64_t{1} << 32, std::uint64_t{1} << 32));
  EXPECT_EQ(checked_mul<std::uint32_t>(65536, 65535), 0xFFFF0000u);
  EXPECT_FALSE(checked_mul<std::uint32_t>(65536, 65536));
  EXPECT_EQ(checked_mul<std::uint64_t>(0, max64), 0u);
}

// The check a wrapping sum used to pass: offset near 2^64 plus a small size.
TEST(CheckedArithmetic, RangesNear2To64DoNotFit) {
  EXPECT_TRUE(range_fits(0, 36, 36));
  EXPECT_FALSE(range_fits(1, 36, 36));
  EXPECT_FALSE(range_fits(0xFFFFFFFFFFFFFFF0u, 36, 36));
  EXPECT_FALSE(range_fits(36, max64, 36));
  EXPECT_TRUE(range_fits(36, 0, 36));
}

TEST(CheckedArithmetic, ElementsFitByTheirLastOne) {
  // Three 12-byte elements 12 apart from 0: exactly 36 bytes.
  EXPECT_TRUE(elements_fit(0, 12, 3, 12, 36));
  EXPECT_FALSE(elements_fit(0, 12, 3, 12, 35));
  // A stride larger than the element: the last one ends at 2 * 16 + 12.
  EXPECT_TRUE(elements_fit(0, 16, 3, 12, 44));
  EXPECT_FALSE(elements_fit(0, 16, 3, 12, 43));
  EXPECT_TRUE(elements_fit(max64, 12, 0, 12, 0)) << "no element: nothing to read";
  EXPECT_FALSE(elements_fit(0, std::uint64_t{1} << 62, 5, 12, max64)) << "stride * (count - 1) wraps";
  EXPECT_FALSE(elements_fit(0xFFFFFFFFFFFFFFF0u, 12, 3, 12, max64)) << "offset + span wraps";
}

TEST(CheckedArithmetic, TallySaturatesInsteadOfWrapping) {
  ByteTally tally;
  tally.add(3, 12).add(1, 4);
  EXPECT_EQ(tally.total(), 40u);
  tally.add(std::uint64_t{1} << 40, std::uint64_t{1} << 40);
  EXPECT_EQ(tally.total(), max64);
  tally.add(1, 1);
  EXPECT_EQ(tally.total(), max64) << "stays saturated";
}

}  // namespace
}  // namespace facet
