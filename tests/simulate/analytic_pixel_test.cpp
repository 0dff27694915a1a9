// A Lambert sphere lit head-on (point light at the camera) shows
// albedo · cos θ; through a polarizer the diffuse part passes at one half
// (paper eq. 6), so pixel = ½ · albedo · N·L exactly, checked at known pixels
// against an analytic ray–sphere intersection.
#include <cmath>

#include <gtest/gtest.h>

#include "common/session/session_io.h"
#include "simulate/camera_rig.h"
#include "tests/simulate/sim_test_util.h"

namespace wtex::sim {
namespace {

TEST(AnalyticPixel, LambertSphereLitHeadOnGivesHalfAlbedoCosTheta) {
  test::ScratchDir dir;
  const int w = 96, h = 96;
  const glm::dvec3 albedo(0.5, 0.25, 0.75);
  nlohmann::json j = test::small_sphere_scene();
  j["mesh"] = {{"primitive", "sphere"}, {"radius", 1.0}, {"rings", 512}, {"segments", 1024}};
  j["camera"] = {{"width", w}, {"height", h}, {"fov_y_deg", 30}};
  j["rig"] = nlohmann::json::parse(R"({"type": "turntable", "view": {"eye": [0, 0, 5], "target": [0, 0, 0]},
                                      "steps": 2, "step_deg": 180})");
  j["lights"] = nlohmann::json::parse(R"([{"position": [0, 0, 0], "frame": "camera", "intensity": [1, 1, 1]}])");
  j["material"]["albedo"] = {{"source", "procedural"}, {"pattern", "constant"}, {"color_a", {albedo.x, albedo.y, albedo.z}}};
  const auto scene_file = test::write_scene(dir.path(), "lambert.json", j);
  SimulateStats stats;
  test::simulate_ok(scene_file, dir / "s", stats);
  auto session = load_session(dir / "s");
  ASSERT_TRUE(session.ok()) << session.error().message();
  auto img = load_session_image(session.value(), 0);
  ASSERT_TRUE(img.ok()) << img.error().message();
  auto crossed = load_session_image(session.value(), 1);
  ASSERT_TRUE(crossed.ok());

  const Intrinsics k = session.value().camera->intrinsics;
  const glm::dvec3 eye(0, 0, 5);
  int checked = 0, background = 0;
  for (int y = 4; y < h; y += 7)
    for (int x = 3; x < w; x += 5) {
      // Camera looks down −z with +x right and +y up, so image y is −world y.
      const glm::dvec3 d = glm::normalize(glm::dvec3((x + 0.5 - k.cx) / k.fx, -(y + 0.5 - k.cy) / k.fy, -1.0));
      // |eye + t d|² = 1 → t² + 2 (eye·d) t + |eye|² − 1 = 0.
      const double b = glm::dot(eye, d), c = glm::dot(eye, eye) - 1.0;
      const double disc = b * b - c;
      for (int ch = 0; ch < 3; ++ch) EXPECT_EQ(img.value().at(x, y, ch), crossed.value().at(x, y, ch));
      if (disc < 0.02) {  // misses the sphere (or grazes its rim): skip the facet-sensitive rim
        if (disc < -0.02) {
          EXPECT_EQ(img.value().at(x, y, 0), 0.0f);
          ++background;
        }
        continue;
      }
      const glm::dvec3 p = eye + (-b - std::sqrt(disc)) * d;  // disc >= 0.02 here
      const double cos_theta = glm::dot(glm::normalize(p), glm::normalize(eye - p));
      for (int ch = 0; ch < 3; ++ch)
        EXPECT_NEAR(img.value().at(x, y, ch), 0.5 * albedo[ch] * cos_theta, 2e-4) << "pixel " << x << "," << y;
      ++checked;
    }
  EXPECT_GT(checked, 40);
  EXPECT_GT(background, 20);
}

// A ks map scales the specular light and nothing else: with a constant
// pattern (weight 0, so the factor is `min`) the polarizer difference
// I(0°) − I(90°) = I_s is that factor times the same scene's without the map,
// and the crossed image (I_d / 2) is unchanged. Ground truth records the map.
TEST(AnalyticPixel, KsMapScalesOnlyTheSpecularLight) {
  test::ScratchDir dir;
  nlohmann::json j = test::small_sphere_scene();
  j["material"]["specular"] = {{"model", "torrance-sparrow"}, {"ks", {0.4, 0.4, 0.4}}, {"sigma", 0.3}};
  SimulateStats stats;
  test::simulate_ok(test::write_scene(dir.path(), "plain.json", j), dir / "plain", stats);
  j["material"]["specular"]["ks_map"] = {{"pattern", "constant"}, {"min", 0.25}, {"max", 1.0}};
  test::simulate_ok(test::write_scene(dir.path(), "mapped.json", j), dir / "mapped", stats);
  auto plain = load_session(dir / "plain");
  auto mapped = load_session(dir / "mapped");
  ASSERT_TRUE(plain.ok() && mapped.ok());
  ASSERT_TRUE(mapped.value().ground_truth.has_value());
  EXPECT_TRUE(std::filesystem::exists(dir / "mapped" / "ground_truth" / "ks_scale.exr"));
  auto p0 = load_session_image(plain.value(), 0), p90 = load_session_image(plain.value(), 1);
  auto m0 = load_session_image(mapped.value(), 0), m90 = load_session_image(mapped.value(), 1);
  ASSERT_TRUE(p0.ok() && p90.ok() && m0.ok() && m90.ok());
  int specular_pixels = 0;
  for (int y = 0; y < p0.value().height; ++y)
    for (int x = 0; x < p0.value().width; ++x) {
      EXPECT_EQ(m90.value().at(x, y, 0), p90.value().at(x, y, 0));
      const float plain_specular = p0.value().at(x, y, 0) - p90.value().at(x, y, 0);
      const float mapped_specular = m0.value().at(x, y, 0) - m90.value().at(x, y, 0);
      EXPECT_NEAR(mapped_specular, 0.25f * plain_specular, 1e-6f);
      if (plain_specular > 1e-3f) ++specular_pixels;
    }
  EXPECT_GT(specular_pixels, 20);
}

}  // namespace
}  // namespace wtex::sim
