// FloorStepper (edge_stepper.h) gives floor_div's quotient on every row.
#include <gtest/gtest.h>

#include <cstdint>

#include "backends/soft/edge_stepper.h"

namespace facet::soft {
namespace {

TEST(FloorStepper, MatchesFloorDivisionRowByRow) {
  const std::int64_t starts[] = {0, 1, -1, 37, -37, 1234567, -7654321, (std::int64_t(1) << 40) - 3};
  const std::int64_t steps[] = {0, 1, -1, 16, -16, 255, -4097, 100003};
  const std::int64_t divisors[] = {1, 16, 48, 4096, 65535, 1 << 23};
  for (std::int64_t k0 : starts) {
    for (std::int64_t dk : steps) {
      for (std::int64_t d : divisors) {
        FloorStepper f(k0, dk, d);
        for (std::int64_t n = 0; n < 200; ++n, f.step())
          ASSERT_EQ(f.value(), floor_div(k0 + n * dk, d)) << k0 << " " << dk << " " << d << " row " << n;
      }
    }
  }
}

}  // namespace
}  // namespace facet::soft
