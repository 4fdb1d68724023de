// Snapping a subset of the varyings (snap.h): snap_vertex snaps only those a
// draw reads and leaves the rest 0, and snap_varyings re-snaps a range (a
// two-sided draw's back colours) into a vertex snapped before, touching nothing
// else. Values are exact in both builds (powers of two).
#include "backends/soft/snap.h"

#include <gtest/gtest.h>

namespace facet::soft {
namespace {

ClipVertex vertex() {
  ClipVertex v;
  v.position = rvec4(real(0), real(0), real(0), real(1));  // the viewport's centre, depth 0.5
  for (int i = 0; i < max_varyings; ++i) v.varyings[i] = real(0.5f);
  v.varyings[varying_u] = real(2);
  return v;
}

TEST(Snap, OnlyTheReadVaryingsAreSnapped) {
  const SnapViewport vp{0, 0, 10, 10};
  const ScreenVertex all = snap_vertex(vertex(), vp);
  const ScreenVertex colour = snap_vertex(vertex(), vp, varying_a + 1);
  EXPECT_EQ(colour.x, 80);  // 5 px in 28.4
  EXPECT_EQ(colour.y, 80);
  EXPECT_EQ(colour.z, 1u << 31);
  for (int i = varying_r; i <= varying_a; ++i) {
    EXPECT_EQ(colour.varyings[i], 8355840);  // 0.5 * 255 in 16.16
    EXPECT_EQ(all.varyings[i], 8355840);
  }
  EXPECT_EQ(all.varyings[varying_u], 131072);  // 2.0 in 16.16
  EXPECT_EQ(all.varyings[varying_nx], 32768);
  for (int i = varying_u; i < max_varyings; ++i) EXPECT_EQ(colour.varyings[i], 0) << i;
}

TEST(Snap, BackColoursReplaceOnlyTheColour) {
  ClipVertex back = vertex();
  back.varyings[varying_r] = real(0.25f);
  back.varyings[varying_a] = real(1);
  ScreenVertex s = snap_vertex(vertex(), {0, 0, 10, 10});
  snap_varyings(back, varying_r, varying_a + 1, s);
  EXPECT_EQ(s.varyings[varying_r], 4177920);  // 0.25 * 255 in 16.16
  EXPECT_EQ(s.varyings[varying_g], 8355840);
  EXPECT_EQ(s.varyings[varying_a], 16711680);  // 255 in 16.16
  EXPECT_EQ(s.varyings[varying_u], 131072);
  EXPECT_EQ(s.x, 80);
}

}  // namespace
}  // namespace facet::soft
