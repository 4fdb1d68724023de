// Golden-image checks for rendering tests: EXPECT_TRUE(matches_golden(surface, "soft/cube")).
// The reference is a PNG under tests/golden/reference/<name>.png. It is decoded and
// re-encoded into the surface's own pixel format, and the target bytes are
// compared, so one reference set holds for every pixel format a test renders to
// and for every CPU the suite runs on.
//
// On a mismatch <name>.actual.png and <name>.diff.png are written beside the
// reference (diff: black where equal, magenta where different, dark blue where
// different but within tolerance). With FACET_UPDATE_GOLDENS=1 in the environment
// the reference is (over)written from the surface instead and the check passes.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "runtime/backend/target.h"

namespace facet {

// <facet source>/tests/golden/reference.
std::string golden_reference_dir();

// tolerance: the largest difference allowed per decoded 8-bit channel of a pixel
// whose bytes differ; 0 asks for identical bytes. name is a relative path without
// ".." and without the ".png".
::testing::AssertionResult matches_golden(const ColorSurface& actual, const std::string& name, int tolerance = 0);
// The same against references in reference_dir (the harness's own tests use a
// scratch directory).
::testing::AssertionResult matches_golden(const std::string& reference_dir, const ColorSurface& actual,
                                          const std::string& name, int tolerance = 0);

// How many golden checks this process has run, passed or not. At exit the process
// prints "facet-golden: N comparisons" when N > 0, so runs of the suite on
// different CPUs can be checked to have compared the same images.
int golden_comparisons_run();

}  // namespace facet
