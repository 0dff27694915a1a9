// The window's Vulkan-free parts: the script format, the orbit camera
// against setup_view, the error figures and the budget footprint.
#include <cmath>

#include <gtest/gtest.h>

#include "../headless/runtime_test_util.h"
#include "runtime/window/axis_controls.h"
#include "runtime/window/container_facts.h"
#include "runtime/window/image_compare.h"
#include "runtime/window/orbit_camera.h"
#include "runtime/window/plot_axis.h"
#include "runtime/window/viewer_script.h"

namespace {
using namespace wtex::runtime;
using namespace wtex::runtime::window;

TEST(ViewerScript, ParsesEveryAction) {
  auto s = parse_script(
      "# demo\n0 view 3\n0.5 orbit 30 -5\n1 pan 10 0\n1 dolly 0.8\n1 light 20 0\n1 step 0 1\n1 frame\n"
      "2 budget 0.1\n2 mode error\n2 open other.wtex\n3 screenshot a.png\n3 screenshot b.png overlay  # c\n4 quit\n",
      "t.txt");
  ASSERT_TRUE(s.ok()) << s.error().message();
  ASSERT_EQ(s->size(), 13u);
  EXPECT_EQ((*s)[0].verb, ScriptVerb::View);
  EXPECT_EQ((*s)[0].a, 3);
  EXPECT_EQ((*s)[1].verb, ScriptVerb::Orbit);
  EXPECT_DOUBLE_EQ((*s)[1].b, -5);
  EXPECT_EQ((*s)[7].verb, ScriptVerb::Budget);
  EXPECT_DOUBLE_EQ((*s)[7].a, 0.1);
  EXPECT_EQ((*s)[8].text, "error");
  EXPECT_EQ((*s)[9].verb, ScriptVerb::Open);
  EXPECT_FALSE((*s)[10].overlay);
  EXPECT_TRUE((*s)[11].overlay);
  EXPECT_EQ((*s)[12].verb, ScriptVerb::Quit);
  EXPECT_EQ((*s)[12].line, 14);
}

TEST(ViewerScript, RejectsBadLinesNamingFileAndLine) {
  for (const char* bad : {"1 jump 3", "1 budget 0", "1 budget 1.5", "2 quit\n1 quit", "x orbit 1 2", "1 orbit 1",
                          "1 mode shiny", "1 screenshot", "1 screenshot a.png glossy", "1 view -1", "1 step 0 0.5",
                          "-1 quit", "1 quit now"}) {
    auto s = parse_script(bad, "bad.txt");
    ASSERT_FALSE(s.ok()) << bad;
    EXPECT_NE(s.error().message().find("bad.txt:"), std::string::npos) << s.error().message();
  }
  EXPECT_FALSE(load_script("/nonexistent/script.txt").ok());
}

TEST(ViewerScript, AtTakesAnAxisNameAndAValue) {
  auto s = parse_script("0 at light_index 1.5\n", "t.txt");
  ASSERT_TRUE(s.ok()) << s.error().message();
  EXPECT_EQ((*s)[0].verb, ScriptVerb::At);
  EXPECT_EQ((*s)[0].text, "light_index");
  EXPECT_DOUBLE_EQ((*s)[0].a, 1.5);
  for (const char* bad : {"0 at", "0 at light_index", "0 at light_index x", "0 at light_index 1 2"})
    EXPECT_FALSE(parse_script(bad, "bad.txt").ok()) << bad;
}

// Sliders and the light drag set axis positions: periodic axes wrap, open
// ones clamp, an index axis moves one step per 30 degrees of drag.
TEST(AxisControls, SetWrapsOrClampsAndTheLightDragFollowsTheLightAxes) {
  using wtex::container::AxisRole;
  const std::vector<wtex::container::SamplingAxis> axes = {
      {"turntable_deg", "deg", true, {0, 90, 180, 270}, AxisRole::View},
      {"light_index", "index", false, {0, 1, 2}, AxisRole::Light}};
  OrbitCamera cam;
  set_axis(cam, axes[0], 370);
  ASSERT_EQ(cam.at.size(), 1u);
  EXPECT_DOUBLE_EQ(cam.at[0].second, 10);
  EXPECT_DOUBLE_EQ(axis_range(axes[0]).hi, 360);
  ASSERT_TRUE(move_light_axes(cam, axes, {0, 1}, 30, 0));
  EXPECT_EQ(cam.at[1].first, "light_index");
  EXPECT_DOUBLE_EQ(cam.at[1].second, 2);
  ASSERT_TRUE(move_light_axes(cam, axes, {0, 2}, 90, 0));
  EXPECT_DOUBLE_EQ(cam.at[1].second, 2) << "an open axis clamps at its last value";
  EXPECT_FALSE(move_light_axes(cam, {axes[0]}, {0}, 30, 0)) << "no light axis";
  EXPECT_FALSE(set_axis_by_name(cam, axes, "nope", 1).ok());
}

class CameraTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto c = wtex::container::read_container(runtime_test::sphere_container());
    ASSERT_TRUE(c.ok()) << c.error().message();
    container_ = std::make_unique<wtex::container::Container>(std::move(c.value()));
    auto r = CameraRig::make(container_->view());
    ASSERT_TRUE(r.ok()) << r.error().message();
    rig_.emplace(std::move(r.value()));
  }
  std::unique_ptr<wtex::container::Container> container_;
  std::optional<CameraRig> rig_;
};

TEST_F(CameraTest, CapturedViewIsExactlyTheHeadlessOne) {
  OrbitCamera cam = rig_->initial();
  ASSERT_TRUE(rig_->jump_to_view(cam, 4).ok());
  auto a = rig_->setup(cam, 96, 64);
  ViewRequest req;
  req.view_index = 4;
  req.width = 96;
  req.height = 64;
  auto b = setup_view(container_->view(), req);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->pose, b->pose);
  EXPECT_EQ(a->fx, b->fx);
  ASSERT_EQ(a->weights.size(), 1u);
  EXPECT_EQ(a->weights[0].flat_index, b->weights[0].flat_index);
  EXPECT_EQ(rig_->nearest_captured_view(a->camera_position), 4u);
}

TEST_F(CameraTest, OrbitPanDollyFrameMoveTheCamera) {
  OrbitCamera cam = rig_->initial();
  auto s0 = rig_->setup(cam, 64, 64);
  ASSERT_TRUE(s0.ok());
  // Orbiting 20 degrees lands nearest the captured view two turntable steps away (10 degrees each).
  rig_->orbit(cam, 20, 0);
  EXPECT_FALSE(cam.captured_view);
  auto s1 = rig_->setup(cam, 64, 64);
  ASSERT_TRUE(s1.ok());
  EXPECT_NE(rig_->nearest_captured_view(s1->camera_position), rig_->nearest_captured_view(s0->camera_position));
  const double d1 = std::hypot(s1->camera_position[0], s1->camera_position[1], s1->camera_position[2]);
  rig_->dolly(cam, 0.5);
  auto s2 = rig_->setup(cam, 64, 64);
  ASSERT_TRUE(s2.ok());
  EXPECT_NEAR(std::hypot(s2->camera_position[0], s2->camera_position[1], s2->camera_position[2]), 0.5 * d1, 1e-6 * d1);
  // Pan moves the target, so the camera translates without turning.
  rig_->pan(cam, 10, 0, 64);
  auto s3 = rig_->setup(cam, 64, 64);
  ASSERT_TRUE(s3.ok());
  for (int k : {0, 1, 2, 4, 5, 6, 8, 9, 10}) EXPECT_NEAR(s3->pose[k], s2->pose[k], 1e-12);
  EXPECT_GT(std::abs(s3->pose[3] - s2->pose[3]), 1e-6);
  // F: the whole bounding sphere in view, centred again.
  rig_->frame(cam, 64, 64);
  EXPECT_EQ(cam.target_offset, (std::array<double, 3>{0, 0, 0}));
  EXPECT_GT(cam.distance, rig_->radius());
}

TEST_F(CameraTest, ArrowStepsWalkTheTurntableAxisAndWrap) {
  OrbitCamera cam = rig_->initial();
  ASSERT_TRUE(rig_->step_axis(cam, 0, -1).ok());  // periodic: from grid point 0 to the last one
  ASSERT_TRUE(cam.grid_point);
  EXPECT_EQ(*cam.grid_point, 35u);
  ASSERT_TRUE(rig_->step_axis(cam, 0, 2).ok());
  EXPECT_EQ(*cam.grid_point, 1u);
  EXPECT_FALSE(rig_->step_axis(cam, 1, 1).ok());  // the sphere has one sampling axis
}

TEST_F(CameraTest, LightDragMovesTheLightsOnly) {
  OrbitCamera cam = rig_->initial();
  auto a = rig_->setup(cam, 64, 64);
  rig_->move_light(cam, 90, 0);
  auto b = rig_->setup(cam, 64, 64);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_FALSE(a->lights.empty());
  EXPECT_EQ(a->pose, b->pose);
  EXPECT_GT(std::abs(a->lights[0].position[0] - b->lights[0].position[0]) +
                std::abs(a->lights[0].position[2] - b->lights[0].position[2]),
            1e-3);
}

TEST(ImageCompare, PsnrAndHeatMap) {
  wtex::ImageF a(4, 2, 3, 0.5f), r(4, 2, 3, 0.5f), m(4, 2, 1, 1.0f);
  auto same = compare_images(a, r, m);
  ASSERT_TRUE(same.ok());
  EXPECT_TRUE(std::isinf(same->psnr_db));
  a.data[0] = 0.6f;  // one value off by 0.1 over 8 pixels x 3: MSE = 0.01 / 24
  auto one = compare_images(a, r, m);
  ASSERT_TRUE(one.ok());
  EXPECT_NEAR(one->psnr_db, -10 * std::log10(0.01 / 24), 1e-4);
  m.data[0] = 0;  // masked out: identical again
  EXPECT_TRUE(std::isinf(compare_images(a, r, m)->psnr_db));
  m.data[0] = 1;
  auto heat = error_heat_map(a, r, m, 0.2f);
  ASSERT_TRUE(heat.ok());
  EXPECT_NEAR(heat->data[2], 0.5f, 1e-4);  // mean error 0.1/3 is 1/6 of full scale: half way to blue
  EXPECT_EQ(heat->data[5], 0.0f);   // no error: black
  EXPECT_FALSE(compare_images(a, wtex::ImageF(3, 2, 3), m).ok());
  EXPECT_FALSE(compare_images(a, r, wtex::ImageF(4, 2, 1, 0.0f)).ok());
}

TEST(PlotAxis, TicksAreRoundStepsCoveringTheData) {
  const PlotAxis a = plot_axis(3.2, 41.7, 5);
  EXPECT_DOUBLE_EQ(a.step, 10);
  EXPECT_DOUBLE_EQ(a.lo, 0);
  EXPECT_DOUBLE_EQ(a.hi, 50);
  EXPECT_EQ(a.ticks.size(), 6u);
  const PlotAxis db = plot_axis(37.07, 58.03, 4);
  EXPECT_DOUBLE_EQ(db.step, 10);
  EXPECT_LE(db.lo, 37.07);
  EXPECT_GE(db.hi, 58.03);
  const PlotAxis one = plot_axis(0.42, 0.42, 5);  // a single point still gets a span
  EXPECT_LT(one.lo, 0.42);
  EXPECT_GT(one.hi, 0.42);
  EXPECT_GE(one.ticks.size(), 2u);
}

TEST(ContainerFacts, BudgetFootprintGrowsWithTheBudget) {
  auto c = wtex::container::read_container(runtime_test::sphere_container());
  ASSERT_TRUE(c.ok());
  const auto tenth = budget_footprint(c->view(), 0.1), all = budget_footprint(c->view(), 1.0);
  EXPECT_EQ(all.entries, c->view().coefficients->entry_count());
  EXPECT_LT(tenth.entries, all.entries / 5);
  EXPECT_GT(tenth.entries, 0u);
  const auto f = container_facts(c->view(), "sphere.wtex", 1000);
  EXPECT_EQ(f.method, "wavelet-texture");
  EXPECT_EQ(f.axes.size(), 1u);
  EXPECT_FALSE(f.sections.empty());
  EXPECT_NE(ratio_text(f).find("needs --session"), std::string::npos) << "no ratio without the session's count";
  ContainerFacts known = f;
  known.raw_bytes = 19740, known.bytes_without_mesh = 1000;
  EXPECT_NE(ratio_text(known).find("ratio 19.74:1"), std::string::npos) << ratio_text(known);
}

}  // namespace
