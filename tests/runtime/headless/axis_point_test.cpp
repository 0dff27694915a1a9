// Where a frame lies on the sampling axes beyond the orbit camera: the
// sweep positions, the light shortcuts and the lights of a blend of grid
// points (runtime/axis_point.h, runtime/axis_sweep.h), on the CPU.
#include <gtest/gtest.h>

#include "runtime/axis_point.h"
#include "runtime/axis_sweep.h"

namespace {
using namespace wtex;
using container::AxisRole;

std::vector<container::SamplingAxis> axes() {
  return {{"turntable_deg", "deg", true, {0, 90, 180, 270}, AxisRole::View},
          {"light_zenith", "deg", false, {10, 40, 70}, AxisRole::Light},
          {"lamp_azimuth", "deg", true, {0, 45, 90, 135, 180, 225, 270, 315}, AxisRole::Light}};
}

TEST(AxisSweep, PeriodicAxisStepsOverOnePeriodOpenAxisEndToEnd) {
  EXPECT_DOUBLE_EQ(runtime::sweep_position(axes(), "turntable_deg", 3, 4).value(), 270.0);
  EXPECT_DOUBLE_EQ(runtime::sweep_position(axes(), "turntable_deg", 1, 8).value(), 45.0);
  EXPECT_DOUBLE_EQ(runtime::sweep_position(axes(), "light_zenith", 0, 3).value(), 10.0);
  EXPECT_DOUBLE_EQ(runtime::sweep_position(axes(), "light_zenith", 2, 3).value(), 70.0);
  EXPECT_DOUBLE_EQ(runtime::sweep_position(axes(), "light_zenith", 0, 1).value(), 10.0);
  auto bad = runtime::sweep_position(axes(), "nope", 0, 2);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("turntable_deg, light_zenith, lamp_azimuth"), std::string::npos);
}

TEST(AxisPoint, LightShortcutsSetTheLightAxisHoldingTheWord) {
  std::vector<double> p = {0, 10, 0};
  ASSERT_TRUE(runtime::apply_light_direction(axes(), 135.0, 55.0, p).ok());
  EXPECT_EQ(p, (std::vector<double>{0, 55, 135}));
  auto only_view = std::vector<container::SamplingAxis>{axes()[0]};
  std::vector<double> q = {0};
  auto st = runtime::apply_light_direction(only_view, 10.0, std::nullopt, q);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message().find("light axes: none"), std::string::npos);
}

TEST(AxisPoint, LightsOfABlendAreTheGridPointsLightsWeighted) {
  // Grid points 0..3 with lamps 0, 1, 1 and (1, 2).
  const nlohmann::json grid = nlohmann::json::parse(
      R"([{"lights":[0]},{"lights":[1]},{"lights":[1]},{"lights":[1,2]}])");
  auto l = runtime::lights_of_blend(grid, {{0, 0.25f}, {1, 0.25f}, {3, 0.5f}});
  ASSERT_TRUE(l.ok());
  ASSERT_EQ(l->size(), 3u);
  EXPECT_EQ(l.value()[0].light, 0u);
  EXPECT_NEAR(l.value()[0].share, 0.25, 1e-7);
  EXPECT_NEAR(l.value()[1].share, 0.75, 1e-7);
  EXPECT_NEAR(l.value()[2].share, 0.5, 1e-7);
  // On one grid point: its lights at full intensity.
  auto one = runtime::lights_of_blend(grid, {{2, 1.0f}});
  ASSERT_TRUE(one.ok());
  ASSERT_EQ(one->size(), 1u);
  EXPECT_EQ(one.value()[0].light, 1u);
  EXPECT_DOUBLE_EQ(one.value()[0].share, 1.0);
  EXPECT_FALSE(runtime::lights_of_blend(nlohmann::json::parse(R"([{"lights":[-1]}])"), {{0, 1.0f}}).ok());
}

TEST(AxisPositions, NamesMapOntoAxesAndUnknownNamesListTheAxes) {
  auto at = decode::parse_axis_positions("lamp_azimuth=90,turntable_deg=-30");
  ASSERT_TRUE(at.ok());
  std::vector<double> p(3, 0.0);
  ASSERT_TRUE(decode::apply_axis_positions(axes(), at.value(), p).ok());
  EXPECT_EQ(p, (std::vector<double>{-30, 0, 90}));
  auto bad = decode::apply_axis_positions(axes(), {{"zenith", 1.0}}, p);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("no sampling axis named 'zenith'"), std::string::npos);
  EXPECT_FALSE(decode::parse_axis_positions("a=1,b").ok());
  auto g = decode::grid_point_positions(axes(), 1 * 24 + 2 * 8 + 5);
  ASSERT_TRUE(g.ok());
  EXPECT_EQ(g.value(), (std::vector<double>{90, 70, 225}));
  EXPECT_FALSE(decode::grid_point_positions(axes(), 96).ok());
}

}  // namespace
