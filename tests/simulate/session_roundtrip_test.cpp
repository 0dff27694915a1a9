// A simulated session reloads through the session loader and matches the
// scene: image count, axes, poses, lights, image sizes.
#include <gtest/gtest.h>

#include "common/session/session_io.h"
#include "simulate/camera_rig.h"
#include "tests/simulate/sim_test_util.h"

namespace wtex::sim {
namespace {

TEST(SessionRoundTrip, TurntableSessionMatchesScene) {
  test::ScratchDir dir;
  nlohmann::json j = test::small_sphere_scene();
  j["rig"]["steps"] = 4;
  j["rig"]["step_deg"] = 90;
  const auto scene_file = test::write_scene(dir.path(), "turn.json", j);
  SimulateStats stats;
  test::simulate_ok(scene_file, dir / "session", stats);

  auto session = load_session(dir / "session");
  ASSERT_TRUE(session.ok()) << session.error().message();
  const Session& s = session.value();
  EXPECT_EQ(s.kind, SessionKind::Image);
  ASSERT_EQ(s.images.size(), 8u);  // 4 views × 2 polarizers
  ASSERT_EQ(s.axes.size(), 1u);
  EXPECT_EQ(s.axes[0].name, "turntable_deg");
  EXPECT_EQ(s.axes[0].values, (std::vector<double>{0, 90, 180, 270}));
  EXPECT_TRUE(s.axes[0].periodic);
  ASSERT_TRUE(s.camera.has_value());
  EXPECT_EQ(view_count(*s.camera), 4u);
  EXPECT_EQ(s.camera->intrinsics.width, 48);
  EXPECT_EQ(s.camera->intrinsics.height, 32);

  // Pose of view 2 = base pose ∘ 180° about y through the target (the origin).
  auto scene = parse_scene(scene_file);
  ASSERT_TRUE(scene.ok());
  const glm::dmat4 base = look_at_pose(scene.value().rig.view);
  auto pose2 = view_pose(*s.camera, 2);
  ASSERT_TRUE(pose2.ok());
  const glm::dmat4 rot180(glm::dvec4(-1, 0, 0, 0), glm::dvec4(0, 1, 0, 0), glm::dvec4(0, 0, -1, 0),
                          glm::dvec4(0, 0, 0, 1));
  const glm::dmat4 expected = base * rot180;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(pose2.value()[c][r], expected[c][r], 1e-9) << c << "," << r;

  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].frame, LightFrame::Camera);
  EXPECT_EQ(s.lights[0].position, glm::dvec3(-1, -1, 0));
  for (size_t i = 0; i < s.images.size(); ++i) {
    EXPECT_EQ(s.images[i].indices, std::vector<int>{static_cast<int>(i / 2)});
    EXPECT_EQ(s.images[i].view, static_cast<int>(i / 2));
    EXPECT_DOUBLE_EQ(s.images[i].polarizer_deg, i % 2 ? 90.0 : 0.0);
  }
  auto img = load_session_image(s, 3);
  ASSERT_TRUE(img.ok()) << img.error().message();
  EXPECT_EQ(img.value().width, 48);
  EXPECT_EQ(img.value().height, 32);
  auto mesh = load_session_mesh(s);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  EXPECT_GT(mesh.value().triangle_count(), 1000u);
  ASSERT_TRUE(s.ground_truth.has_value());
  auto albedo = load_session_albedo(s);
  ASSERT_TRUE(albedo.ok()) << albedo.error().message();
  EXPECT_EQ(albedo.value().width, 512);
  EXPECT_TRUE(std::filesystem::exists(dir / "session" / kStatsFileName));
}

TEST(SessionRoundTrip, LightSweepHasOneLightPerImage) {
  test::ScratchDir dir;
  nlohmann::json j = test::small_sphere_scene();
  j["rig"] = nlohmann::json::parse(R"({"type": "light-sweep", "view": {"eye": [0, 0, 4]},
      "axis": {"name": "light_deg", "unit": "deg", "values": [-30, 0, 30]}})");
  j["lights"] = nlohmann::json::array();
  for (double x : {-2.0, 0.0, 2.0}) j["lights"].push_back({{"position", {x, 0, 4}}, {"frame", "object"}});
  const auto scene_file = test::write_scene(dir.path(), "sweep.json", j);
  SimulateStats stats;
  test::simulate_ok(scene_file, dir / "session", stats);
  auto session = load_session(dir / "session");
  ASSERT_TRUE(session.ok()) << session.error().message();
  const Session& s = session.value();
  ASSERT_EQ(s.images.size(), 6u);
  EXPECT_EQ(s.axes[0].name, "light_deg");
  EXPECT_EQ(s.axes[0].values, (std::vector<double>{-30, 0, 30}));
  EXPECT_EQ(view_count(*s.camera), 1u);
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[2].frame, LightFrame::Object);
  for (size_t i = 0; i < s.images.size(); ++i) EXPECT_EQ(s.images[i].lights, std::vector<int>{static_cast<int>(i / 2)});
}

TEST(SessionRoundTrip, ExplicitRigGivesOnePosePerShot) {
  test::ScratchDir dir;
  nlohmann::json j = test::small_sphere_scene();
  j["rig"] = nlohmann::json::parse(R"({"type": "explicit",
      "axis": {"name": "shot", "unit": "index", "values": [0, 1]},
      "shots": [{"view": {"eye": [0, 0, 4]}, "lights": [0]},
                {"view": {"eye": [4, 0, 0]}, "lights": [0, 1]}]})");
  j["lights"].push_back({{"position", {0, 3, 3}}, {"frame", "object"}});
  const auto scene_file = test::write_scene(dir.path(), "explicit.json", j);
  SimulateStats stats;
  test::simulate_ok(scene_file, dir / "session", stats);
  EXPECT_EQ(stats.primary_rays.load(), 2u * 48 * 32);
  auto session = load_session(dir / "session");
  ASSERT_TRUE(session.ok()) << session.error().message();
  const Session& s = session.value();
  ASSERT_EQ(view_count(*s.camera), 2u);
  const glm::dmat4 expected = look_at_pose(LookAt{{4, 0, 0}, {0, 0, 0}, {0, 1, 0}});
  EXPECT_EQ(all_view_poses(*s.camera)[1], expected);
  ASSERT_EQ(s.images.size(), 4u);
  EXPECT_EQ(s.images[2].view, 1);
  EXPECT_EQ(s.images[2].lights, (std::vector<int>{0, 1}));
  EXPECT_EQ(s.images[0].lights, std::vector<int>{0});
}

}  // namespace
}  // namespace wtex::sim
