// Stability suite, view interpolation (docs/stability.md): the weights of
// common/decode/view_interpolation exactly on a sample, across the
// wrap-around between the last and the first turntable view, and outside a
// non-periodic axis (clamped). Weights are finite, in [0, 1], sum to 1
// within 1e-6, and name only grid points that exist.
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "common/decode/view_interpolation.h"

namespace wtex::decode {
namespace {

container::SamplingAxis turntable() {
  container::SamplingAxis a{"view", "deg", true, {}};
  for (int i = 0; i < 36; ++i) a.values.push_back(10.0 * i);
  return a;
}

container::SamplingAxis open_axis() { return {"light", "deg", false, {-30.0, 0.0, 15.0, 60.0}}; }

// flat index -> weight, after checking the invariants.
std::map<uint32_t, float> weights_of(const std::vector<container::SamplingAxis>& axes, const std::vector<double>& pos) {
  auto w = interpolation_weights(axes, pos);
  EXPECT_TRUE(w.ok()) << (w.ok() ? "" : w.error().message());
  std::map<uint32_t, float> out;
  if (!w.ok()) return out;
  uint32_t count = 1;
  for (const auto& a : axes) count *= uint32_t(a.values.size());
  double sum = 0;
  for (const GridWeight& g : w.value()) {
    EXPECT_TRUE(std::isfinite(g.weight));
    EXPECT_GT(g.weight, 0.0f);  // zero weights are dropped
    EXPECT_LE(g.weight, 1.0f);
    EXPECT_LT(g.flat_index, count);
    out[g.flat_index] += g.weight;
    sum += g.weight;
  }
  EXPECT_NEAR(sum, 1.0, 1e-6);
  return out;
}

TEST(InterpolationStability, ExactlyOnASampleUsesThatSampleAlone) {
  const auto t = turntable();
  for (int i = 0; i < 36; ++i) {
    const auto w = weights_of({t}, {10.0 * i});
    ASSERT_EQ(w.size(), 1u) << i;
    EXPECT_EQ(w.begin()->first, uint32_t(i));
    EXPECT_EQ(w.begin()->second, 1.0f);
  }
  const auto o = open_axis();
  for (uint32_t i = 0; i < o.values.size(); ++i) {
    const auto w = weights_of({o}, {o.values[i]});
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w.begin()->first, i);
  }
  // On a sample of both axes at once: one grid point, row-major index.
  const auto w = weights_of({o, t}, {15.0, 120.0});
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w.begin()->first, 2u * 36 + 12);
}

TEST(InterpolationStability, WrapsAroundBetweenTheLastAndFirstTurntableView) {
  const auto t = turntable();
  // Half-way between view 35 (350°) and view 0 (360° = 0°).
  auto w = weights_of({t}, {355.0});
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w[35], 0.5f, 1e-6f);
  EXPECT_NEAR(w[0], 0.5f, 1e-6f);
  // The same place one or many turns away, and from below zero.
  for (double p : {355.0 - 360.0, 355.0 + 360.0, 355.0 + 360.0 * 1000, -5.0, -725.0}) {
    w = weights_of({t}, {p});
    ASSERT_EQ(w.size(), 2u) << p;
    EXPECT_NEAR(w[35], 0.5f, 1e-6f) << p;
    EXPECT_NEAR(w[0], 0.5f, 1e-6f) << p;
  }
  // A full turn lands exactly on view 0; just below it, all but nothing on 0.
  w = weights_of({t}, {360.0});
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w.begin()->first, 0u);
  for (double eps : {1e-9, 1e-300, 0.0}) {
    w = weights_of({t}, {-eps});
    EXPECT_NEAR(w[0], 1.0f, 1e-6f) << eps;
  }
  // A periodic axis with uneven steps wraps by its mean step: 0, 10, 30 →
  // period 45, so 40° is two thirds of the way from 30° back to 0°.
  container::SamplingAxis uneven{"view", "deg", true, {0.0, 10.0, 30.0}};
  w = weights_of({uneven}, {40.0});
  EXPECT_NEAR(w[2], 1.0f / 3, 1e-6f);
  EXPECT_NEAR(w[0], 2.0f / 3, 1e-6f);
}

TEST(InterpolationStability, OutsideANonPeriodicAxisClampsToTheEnd) {
  const auto o = open_axis();
  for (double p : {-30.0 - 1e-9, -31.0, -1e12, -std::numeric_limits<double>::max()}) {
    const auto w = weights_of({o}, {p});
    ASSERT_EQ(w.size(), 1u) << p;
    EXPECT_EQ(w.begin()->first, 0u) << p;
  }
  for (double p : {60.0 + 1e-9, 61.0, 1e12, std::numeric_limits<double>::max()}) {
    const auto w = weights_of({o}, {p});
    ASSERT_EQ(w.size(), 1u) << p;
    EXPECT_EQ(w.begin()->first, 3u) << p;
  }
  // Clamped on one axis, interpolated (and wrapped) on the other.
  auto w = weights_of({o, turntable()}, {1e6, 355.0});
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w[3 * 36 + 35], 0.5f, 1e-6f);
  EXPECT_NEAR(w[3 * 36 + 0], 0.5f, 1e-6f);
}

TEST(InterpolationStability, DegenerateAxesAndPositionsAreHandled) {
  // One value: every position is that sample (no 0/0 over a zero span).
  for (bool periodic : {false, true}) {
    container::SamplingAxis one{"view", "deg", periodic, {42.0}};
    for (double p : {-1e9, 42.0, 1e9}) {
      const auto w = weights_of({one}, {p});
      ASSERT_EQ(w.size(), 1u);
      EXPECT_EQ(w.begin()->first, 0u);
    }
  }
  // Samples 1e-9 apart on a wide axis: the weight stays a finite ratio.
  container::SamplingAxis close{"light", "deg", false, {0.0, 1e-9, 1.0}};
  auto w = weights_of({close}, {0.5e-9});
  EXPECT_NEAR(w[0], 0.5f, 1e-6f);
  EXPECT_NEAR(w[1], 0.5f, 1e-6f);
  // Non-finite positions and non-increasing values are refused, not NaN.
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    EXPECT_FALSE(interpolation_weights({turntable()}, {bad}).ok());
  container::SamplingAxis repeated{"view", "deg", true, {0.0, 10.0, 10.0}};
  EXPECT_FALSE(interpolation_weights({repeated}, {5.0}).ok());
}

}  // namespace
}  // namespace wtex::decode
