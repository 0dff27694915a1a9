// "Compute only the effects a scene asks for": the counters prove it.
#include <gtest/gtest.h>

#include "common/image/image_io.h"
#include "tests/simulate/sim_test_util.h"

namespace wtex::sim {
namespace {

TEST(EffectCounters, NothingBeyondPrimaryRaysAndDiffuseWhenNothingIsAsked) {
  test::ScratchDir dir;
  const auto scene_file = test::write_scene(dir.path(), "plain.json", test::small_sphere_scene());
  SimulateStats stats;
  test::simulate_ok(scene_file, dir / "s", stats);
  EXPECT_EQ(stats.primary_rays.load(), 48u * 32u * 3u);  // one per pixel per view
  EXPECT_EQ(stats.shadow_rays.load(), 0u);
  EXPECT_EQ(stats.interreflection_rays.load(), 0u);
  EXPECT_EQ(stats.specular_evaluations.load(), 0u);
  EXPECT_GT(stats.diffuse_evaluations.load(), 0u);
  EXPECT_EQ(stats.stage_seconds.count("shadows"), 0u);
  EXPECT_EQ(stats.stage_seconds.count("interreflection"), 0u);
  EXPECT_EQ(stats.stage_seconds.count("effect.noise"), 0u);

  // The same counters are in simulate_stats.json.
  const auto j = nlohmann::json::parse(test::read_bytes(dir / "s" / kStatsFileName));
  EXPECT_EQ(j["rays"]["shadow"], 0);
  EXPECT_EQ(j["rays"]["interreflection"], 0);
  EXPECT_EQ(j["brdf_evaluations"]["specular"], 0);
  EXPECT_EQ(j["rays"]["primary"], 48 * 32 * 3);
}

// The Duck is concave (head over body, tail), so bounce rays hit it again.
nlohmann::json small_duck_scene() {
  nlohmann::json j = test::small_sphere_scene();
  j["mesh"] = {{"gltf", test::duck_path()}};
  j["camera"] = {{"width", 64}, {"height", 48}, {"fov_y_deg", 30}};
  j["rig"] = nlohmann::json::parse(R"({"type": "turntable", "steps": 2, "step_deg": 90,
      "view": {"eye": [0.13, 1.6, 4.0], "target": [0.13, 0.87, -0.04]}})");
  j["material"]["albedo"] = {{"source", "texture"}};
  return j;
}

TEST(EffectCounters, EachEffectTracesItsRaysWhenAsked) {
  test::ScratchDir dir;
  nlohmann::json j = small_duck_scene();
  j["material"]["specular"] = {{"model", "torrance-sparrow"}, {"ks", {0.3, 0.3, 0.3}}, {"sigma", 0.2}};
  j["effects"] = nlohmann::json::parse(R"({"shadows": true, "interreflection": {"samples": 3}})");
  const auto scene_file = test::write_scene(dir.path(), "all.json", j);
  SimulateStats stats;
  test::simulate_ok(scene_file, dir / "s", stats);
  EXPECT_GT(stats.shadow_rays.load(), 0u);
  EXPECT_GT(stats.specular_evaluations.load(), 0u);
  // Three bounce rays per hit pixel: a multiple of 3, and at most 3 per pixel.
  EXPECT_GT(stats.interreflection_rays.load(), 0u);
  EXPECT_EQ(stats.interreflection_rays.load() % 3, 0u);
  EXPECT_LE(stats.interreflection_rays.load(), 3u * stats.primary_rays.load());
  // One specular evaluation per direct diffuse one; the bounces that hit the
  // Duck again add diffuse evaluations only.
  EXPECT_GT(stats.diffuse_evaluations.load(), stats.specular_evaluations.load());
  EXPECT_GT(stats.stage_seconds.count("shadows"), 0u);
  EXPECT_GT(stats.stage_seconds.count("interreflection"), 0u);
}

// One diffuse bounce only adds light: every pixel is at least as bright as
// without it, and the concave parts are brighter.
TEST(EffectCounters, InterreflectionOnlyAddsLight) {
  test::ScratchDir dir;
  nlohmann::json direct = small_duck_scene();
  nlohmann::json bounce = direct;
  bounce["effects"] = {{"interreflection", {{"samples", 8}}}};
  SimulateStats s1, s2;
  test::simulate_ok(test::write_scene(dir.path(), "direct.json", direct), dir / "d", s1);
  test::simulate_ok(test::write_scene(dir.path(), "bounce.json", bounce), dir / "b", s2);
  EXPECT_EQ(s1.interreflection_rays.load(), 0u);
  const std::string file = image_file_name(0, 0, 32);
  auto a = read_image(dir / "d" / file, TransferFunction::Linear);
  auto b = read_image(dir / "b" / file, TransferFunction::Linear);
  ASSERT_TRUE(a.ok() && b.ok());
  size_t brighter = 0;
  for (size_t i = 0; i < a.value().data.size(); ++i) {
    EXPECT_GE(b.value().data[i], a.value().data[i] - 1e-6f);
    brighter += b.value().data[i] > a.value().data[i] + 1e-4f;
  }
  EXPECT_GT(brighter, 20u);
}

TEST(EffectCounters, ShadowsAloneAddOnlyShadowRays) {
  test::ScratchDir dir;
  nlohmann::json j = test::small_sphere_scene();
  j["effects"] = {{"shadows", true}};
  const auto scene_file = test::write_scene(dir.path(), "shadows.json", j);
  SimulateStats stats;
  test::simulate_ok(scene_file, dir / "s", stats);
  EXPECT_GT(stats.shadow_rays.load(), 0u);
  EXPECT_EQ(stats.interreflection_rays.load(), 0u);
  EXPECT_EQ(stats.specular_evaluations.load(), 0u);
}

}  // namespace
}  // namespace wtex::sim
