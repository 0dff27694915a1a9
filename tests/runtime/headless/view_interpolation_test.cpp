#include "common/decode/view_interpolation.h"

#include <gtest/gtest.h>

namespace {
using wtex::container::SamplingAxis;
using wtex::decode::bracket_on_axis;
using wtex::decode::interpolation_weights;

SamplingAxis turntable() {
  SamplingAxis a{"turntable", "deg", true, {}};
  for (int i = 0; i < 36; ++i) a.values.push_back(10.0 * i);
  return a;
}

TEST(ViewInterpolation, LinearBetweenNeighbours) {
  auto b = bracket_on_axis(turntable(), 37.0);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->lower, 3u);
  EXPECT_EQ(b->upper, 4u);
  EXPECT_NEAR(b->upper_weight, 0.7f, 1e-6f);
}

TEST(ViewInterpolation, PeriodicAxisWraps) {
  auto b = bracket_on_axis(turntable(), 355.0);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->lower, 35u);
  EXPECT_EQ(b->upper, 0u);
  EXPECT_NEAR(b->upper_weight, 0.5f, 1e-6f);
  auto neg = bracket_on_axis(turntable(), -5.0);  // the same place, one turn earlier
  ASSERT_TRUE(neg.ok());
  EXPECT_EQ(neg->lower, 35u);
  EXPECT_NEAR(neg->upper_weight, 0.5f, 1e-6f);
}

TEST(ViewInterpolation, NonPeriodicAxisClamps) {
  SamplingAxis a{"elevation", "deg", false, {0, 20, 40}};
  auto lo = bracket_on_axis(a, -10);
  auto hi = bracket_on_axis(a, 99);
  ASSERT_TRUE(lo.ok() && hi.ok());
  EXPECT_EQ(lo->lower, 0u);
  EXPECT_EQ(lo->upper, 0u);
  EXPECT_EQ(hi->lower, 2u);
  EXPECT_EQ(hi->upper, 2u);
}

TEST(ViewInterpolation, MultilinearWeightsSumToOne) {
  SamplingAxis e{"elevation", "deg", false, {0, 20, 40}};
  auto w = interpolation_weights({turntable(), e}, {355.0, 30.0});
  ASSERT_TRUE(w.ok());
  ASSERT_EQ(w->size(), 4u);
  float sum = 0;
  for (auto& g : w.value()) sum += g.weight;
  EXPECT_NEAR(sum, 1.0f, 1e-6f);
  // (35, 1) row-major over (36, 3): 35*3 + 1.
  EXPECT_EQ(w.value()[0].flat_index, 106u);
  EXPECT_NEAR(w.value()[0].weight, 0.25f, 1e-6f);
}

TEST(ViewInterpolation, RejectsBadAxesAndPositions) {
  SamplingAxis bad{"x", "", false, {0, 0, 1}};
  EXPECT_FALSE(bracket_on_axis(bad, 0.5).ok());
  EXPECT_FALSE(bracket_on_axis(turntable(), std::nan("")).ok());
  EXPECT_FALSE(interpolation_weights({turntable()}, {}).ok());
}

TEST(CapturedView, FindsPoseGridPointAndLights) {
  nlohmann::json extra = {
      {"camera", {{"fx", 100}, {"fy", 100}, {"cx", 50}, {"cy", 50}, {"width", 100}, {"height", 100},
                  {"poses", {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 4}, {0, 0, 0, 1}},
                             {{1, 0, 0, 1}, {0, 1, 0, 0}, {0, 0, 1, 4}, {0, 0, 0, 1}}}}}},
      {"lights", {{{"position", {1, 2, 3}}, {"frame", "camera"}, {"intensity", {1, 1, 1}}}}},
      {"grid_points", {{{"view", 0}, {"lights", {0}}}, {{"view", 1}, {"lights", {0}}}}}};
  auto v = wtex::decode::captured_view(extra, 1);
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_EQ(v->grid_index, 1u);
  EXPECT_EQ(v->pose[3], 1.0);
  ASSERT_EQ(v->lights.size(), 1u);
  EXPECT_EQ(wtex::decode::captured_view(extra, 2).error().code(), wtex::ErrorCode::OutOfBounds);
  EXPECT_FALSE(wtex::decode::captured_view(nlohmann::json::object(), 0).ok());
  auto l = wtex::decode::rig_lights(extra);
  ASSERT_TRUE(l.ok());
  EXPECT_TRUE(l.value()[0].camera_frame);
}

}  // namespace
