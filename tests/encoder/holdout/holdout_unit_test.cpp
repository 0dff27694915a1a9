// Hold-out selection and the session-grid blend (encoder/core/holdout.h).
#include <gtest/gtest.h>

#include "encoder/core/holdout.h"

namespace wtex::encoder {
namespace {

Session turntable_session(int views, bool periodic) {
  Session s;
  SamplingAxis a;
  a.name = "turntable_deg";
  a.periodic = periodic;
  for (int i = 0; i < views; ++i) a.values.push_back(10.0 * i);
  s.axes.push_back(a);
  for (int i = 0; i < views; ++i)
    for (double pol : {0.0, 90.0}) {
      ImageEntry e;
      e.file = "v" + std::to_string(i) + "_" + std::to_string(static_cast<int>(pol)) + ".exr";
      e.indices = {i};
      e.polarizer_deg = pol;
      e.view = i;
      s.images.push_back(e);
    }
  return s;
}

std::vector<container::SamplingAxis> container_axes(const Session& s) {
  std::vector<container::SamplingAxis> out;
  for (const SamplingAxis& a : s.axes) {
    container::SamplingAxis c{a.name, a.unit, a.periodic, a.values};
    out.push_back(c);
  }
  return out;
}

TEST(Holdout, ParsesEveryK) {
  auto h = parse_holdout("every=3");
  ASSERT_TRUE(h.ok());
  EXPECT_EQ(h->every, 3);
  EXPECT_TRUE(h->held_out(4));
  EXPECT_FALSE(h->held_out(6));
  for (const char* bad : {"every=1", "every=", "every=2x", "2", "each=2", "every=-2"})
    EXPECT_FALSE(parse_holdout(bad).ok()) << bad;
}

TEST(Holdout, TrainingSessionKeepsEveryKthViewReindexed) {
  const Session full = turntable_session(36, true);
  auto t = holdout_training_session(full, {2}, "session.json");
  ASSERT_TRUE(t.ok()) << t.error().message();
  ASSERT_EQ(t->axes[0].values.size(), 18u);
  EXPECT_DOUBLE_EQ(t->axes[0].values[1], 20.0);
  ASSERT_EQ(t->images.size(), 36u);  // 18 views x 2 polarizer angles
  for (const ImageEntry& e : t->images) {
    EXPECT_EQ(e.view % 2, 0);           // the camera view is kept as captured
    EXPECT_EQ(e.indices[0] * 2, e.view);  // the axis index is re-numbered
  }
}

TEST(Holdout, UnevenPeriodicSplitAndTooFewSamplesAreRefused) {
  EXPECT_FALSE(holdout_training_session(turntable_session(36, true), {5}, "s").ok());  // 36 % 5 != 0
  EXPECT_TRUE(holdout_training_session(turntable_session(36, false), {5}, "s").ok());  // clamped axis: fine
  EXPECT_FALSE(holdout_training_session(turntable_session(3, false), {3}, "s").ok());  // keeps one sample
  Session none;
  EXPECT_FALSE(holdout_training_session(none, {2}, "s").ok());
}

TEST(Holdout, SameGridMapsEachPointToItself) {
  const Session full = turntable_session(12, true);
  auto w = session_grid_weights(full, container_axes(full), "c.wtex");
  ASSERT_TRUE(w.ok()) << w.error().message();
  ASSERT_EQ(w->size(), 12u);
  for (size_t g = 0; g < 12; ++g) {
    ASSERT_EQ((*w)[g].size(), 1u);
    EXPECT_EQ((*w)[g][0].flat_index, g);
    EXPECT_FLOAT_EQ((*w)[g][0].weight, 1.0f);
  }
}

TEST(Holdout, HeldOutPointsBlendTheirNeighboursAndWrapAround) {
  const Session full = turntable_session(12, true);
  auto train = holdout_training_session(full, {2}, "s");
  ASSERT_TRUE(train.ok());
  auto w = session_grid_weights(full, container_axes(*train), "c.wtex");
  ASSERT_TRUE(w.ok()) << w.error().message();
  // View 3 (30 deg) lies halfway between kept samples 1 (20 deg) and 2 (40 deg).
  ASSERT_EQ((*w)[3].size(), 2u);
  for (const auto& gw : (*w)[3]) {
    EXPECT_TRUE(gw.flat_index == 1 || gw.flat_index == 2);
    EXPECT_NEAR(gw.weight, 0.5f, 1e-6f);
  }
  // View 11 (110 deg) lies between the last kept sample (100 deg) and, across
  // the wrap, the first (0 deg = 120 deg).
  ASSERT_EQ((*w)[11].size(), 2u);
  for (const auto& gw : (*w)[11]) EXPECT_TRUE(gw.flat_index == 5 || gw.flat_index == 0);

  // The blend of a block: texel-major, grid fastest.
  const size_t kept = 6;
  std::vector<float> block(2 * kept);
  for (size_t i = 0; i < block.size(); ++i) block[i] = static_cast<float>(i);
  std::vector<float> out;
  expand_to_session_grid(block, kept, *w, out);
  ASSERT_EQ(out.size(), 2u * 12u);
  EXPECT_FLOAT_EQ(out[2], block[1]);                        // kept sample, texel 0
  EXPECT_FLOAT_EQ(out[3], 0.5f * (block[1] + block[2]));    // held out, texel 0
  EXPECT_FLOAT_EQ(out[12 + 11], 0.5f * (block[kept + 5] + block[kept + 0]));  // wrap, texel 1
}

TEST(Holdout, ContainerOfAnotherAxisIsRefused) {
  const Session full = turntable_session(12, true);
  auto axes = container_axes(full);
  axes[0].name = "light_deg";
  EXPECT_FALSE(session_grid_weights(full, axes, "c.wtex").ok());
}

}  // namespace
}  // namespace wtex::encoder
