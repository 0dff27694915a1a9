// The frame-time governor (runtime/frame_governor.h) and the CPU upscale of
// a scaled frame (runtime/frame_upscale.h).
#include <cmath>

#include <gtest/gtest.h>

#include "runtime/frame_governor.h"
#include "runtime/frame_upscale.h"

namespace {
using wtex::runtime::FrameGovernor;

TEST(FrameGovernor, ScalesTheDrawIntoTheBudgetWhileMoving) {
  FrameGovernor g(16.0);
  EXPECT_EQ(g.next_scale(true), 1.0) << "nothing measured yet";
  g.record(1.0, 4.0, 48.0);  // draw 48 ms at full size, decode 4 ms
  // One scale measured: draw(s) = 48 s² must fit 16 - 4 = 12 ms: s = 0.5.
  EXPECT_NEAR(g.next_scale(true), 0.5, 1e-12);
  EXPECT_EQ(g.next_scale(false), 1.0) << "input stopped: full resolution at once";
  g.record(0.5, 0.0, 12.0);  // the same cost per pixel, no fixed part; the decode of 4 ms is still remembered
  EXPECT_NEAR(g.next_scale(true), 0.5, 1e-12);
}

TEST(FrameGovernor, TwoScalesSeparateTheFixedPartOfTheDraw) {
  FrameGovernor g(16.0);
  g.record(1.0, 0.0, 40.0);
  g.record(0.25, 0.0, 12.0);
  // per_area = (40 - 12) / (1 - 1/16) = 29.87, fixed = 12 - per_area / 16 = 10.13:
  // s = sqrt((16 - 10.13) / 29.87) = 0.443 (a draw of 16 ms), where counting
  // all of the 12 ms per area would give sqrt(16 / 192) = 0.289.
  const double per_area = 28.0 / (1 - 1.0 / 16), fixed = 12.0 - per_area / 16;
  EXPECT_NEAR(g.next_scale(true), std::sqrt((16.0 - fixed) / per_area), 1e-12);
  EXPECT_NEAR(fixed + per_area * std::pow(g.next_scale(true), 2), 16.0, 1e-9);
  // A noisy pair (the larger scale drew faster) falls back to one scale.
  FrameGovernor n(16.0);
  n.record(1.0, 0.0, 10.0);
  n.record(0.5, 0.0, 12.0);
  EXPECT_NEAR(n.next_scale(true), std::sqrt(16.0 / 48.0), 1e-12);
}

TEST(FrameGovernor, PredictsTheDecodeOfTheKindTheFrameNeeds) {
  FrameGovernor g(16.0);
  g.record(1.0, 12.0, 16.0, true);   // a new sample decoded: 12 ms
  g.record(1.0, 0.0, 16.0, false);   // a frame between the same samples: no decode
  // A frame that decodes a new sample has 4 ms for its draw; one that does
  // not has all 16 ms (draw 16 s²: scale 1).
  EXPECT_NEAR(g.next_scale(true, true), 0.5, 1e-12);
  EXPECT_NEAR(g.next_scale(true, false), 1.0, 1e-12);
}

TEST(FrameGovernor, ClampsAndTurnsOff) {
  FrameGovernor g(8.0, 0.25);
  g.record(1.0, 10.0, 20.0);  // the decode alone is over the budget
  EXPECT_EQ(g.next_scale(true), 0.25);
  FrameGovernor off(0.0);
  off.record(1.0, 10.0, 100.0);
  EXPECT_FALSE(off.enabled());
  EXPECT_EQ(off.next_scale(true), 1.0);
}

TEST(FrameUpscale, StretchesTheRenderedCornerBilinearly) {
  wtex::ImageF src(4, 4, 1, 9.0f);  // 9: pixels outside the rendered 2x2 corner
  src.at(0, 0, 0) = 0;
  src.at(1, 0, 0) = 1;
  src.at(0, 1, 0) = 2;
  src.at(1, 1, 0) = 3;
  const wtex::ImageF up = wtex::runtime::upscale_bilinear(src, 2, 2, 4, 4);
  ASSERT_EQ(up.width, 4);
  EXPECT_FLOAT_EQ(up.at(0, 0, 0), 0.0f);  // clamped to the corner's first centre
  EXPECT_FLOAT_EQ(up.at(3, 3, 0), 3.0f);  // and its last: never the 9s outside
  EXPECT_FLOAT_EQ(up.at(1, 0, 0), 0.25f);
  // (2.5 / 2 - 0.5) = 0.75 in both axes: 0.25 (0.25·0 + 0.75·1) + 0.75 (0.25·2 + 0.75·3).
  EXPECT_FLOAT_EQ(up.at(2, 2, 0), 2.25f);
}

}  // namespace
