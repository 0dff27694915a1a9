// The bundled scenes parse, simulate and reload. fish, cloth, ward-sphere
// and dome run at full size; oren-nayar-4d and duck-turntable-lights run on
// reduced grids (their full sessions are by-hand runs, see docs/scene.md).
#include <fstream>

#include <gtest/gtest.h>

#include "common/session/session_io.h"
#include "common/tensor/npy.h"
#include "tests/simulate/sim_test_util.h"

namespace wtex::sim {
namespace {
namespace fs = std::filesystem;

fs::path bundled(const std::string& name) { return fs::path(test::scenes_dir()) / name; }

void check_image_session(const fs::path& scene_file, size_t expected_images, const std::string& axis) {
  test::ScratchDir dir;
  SimulateStats stats;
  test::simulate_ok(scene_file, dir / "s", stats);
  auto s = load_session(dir / "s");
  ASSERT_TRUE(s.ok()) << s.error().message();
  EXPECT_EQ(s.value().images.size(), expected_images);
  ASSERT_EQ(s.value().axes.size(), 1u);
  EXPECT_EQ(s.value().axes[0].name, axis);
  auto last = load_session_image(s.value(), expected_images - 1);
  ASSERT_TRUE(last.ok()) << last.error().message();
  EXPECT_GT(stats.primary_rays.load(), 0u);
}

TEST(BundledScenes, AllParse) {
  for (const char* name : {"fish.json", "cloth.json", "ward-sphere.json", "ward-sphere-16.json", "oren-nayar-4d.json",
                           "oren-nayar-4d-half.json",
                           "duck-turntable-lights.json", "dome.json", "duck-70k.json", "duck-270k.json", "duck-1m.json",
                           "hard/varying-specular.json", "hard/anisotropic-ward.json", "hard/oren-nayar.json",
                           "hard/interreflection.json", "hard/coloured-lights.json", "hard/leakage-response.json",
                           "hard/all.json"}) {
    auto s = parse_scene(bundled(name));
    EXPECT_TRUE(s.ok()) << name << ": " << s.error().message();
  }
}

TEST(BundledScenes, FishSimulatesAndReloads) {
  auto scene = parse_scene(bundled("fish.json"));
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  EXPECT_EQ(scene.value().rig.turntable.steps, 36);
  EXPECT_TRUE(scene.value().effects.shadows);
  check_image_session(bundled("fish.json"), 72, "turntable_deg");
}

TEST(BundledScenes, ClothSimulatesAndReloads) { check_image_session(bundled("cloth.json"), 24, "light_azimuth"); }

TEST(BundledScenes, WardSphereSimulatesAndReloads) {
  check_image_session(bundled("ward-sphere.json"), 64, "light_azimuth");
}

// The full scene is 36 steps × 8 lamps at 320×240 (576 images); here 2 steps
// × the 4 lamps at 0, 90, 180 and 270 degrees at 80×60.
TEST(BundledScenes, DuckTurntableLightsOnAReducedGridHasBothAxes) {
  test::ScratchDir dir;
  std::ifstream in(bundled("duck-turntable-lights.json"));
  nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["lights"].size(), 8u);
  j["rig"]["steps"] = 2;
  j["rig"]["light_axis"]["step"] = 90;
  j["rig"]["light_axis"]["count"] = 4;
  j["lights"] = {j["lights"][0], j["lights"][2], j["lights"][4], j["lights"][6]};
  j["camera"]["width"] = 80;
  j["camera"]["height"] = 60;
  j["mesh"]["gltf"] = test::duck_path();
  SimulateStats stats;
  test::simulate_ok(test::write_scene(dir.path(), "duck_small.json", j), dir / "s", stats);
  auto s = load_session(dir / "s");
  ASSERT_TRUE(s.ok()) << s.error().message();
  ASSERT_EQ(s->axes.size(), 2u);
  EXPECT_EQ(s->axes[0].name, "turntable_deg");
  EXPECT_EQ(s->axes[1].name, "light_azimuth");
  EXPECT_EQ(s->axes[1].values, (std::vector<double>{0, 90, 180, 270}));
  EXPECT_TRUE(s->axes[1].periodic);
  EXPECT_EQ(s->images.size(), 2u * 4u * 2u);
  EXPECT_EQ(stats.primary_rays.load(), 2u * 80u * 60u);
}

TEST(BundledScenes, DomeSimulatesAndReloads) {
  test::ScratchDir dir;
  SimulateStats stats;
  test::simulate_ok(bundled("dome.json"), dir / "s", stats);
  auto s = load_session(dir / "s");
  ASSERT_TRUE(s.ok()) << s.error().message();
  ASSERT_EQ(s->axes.size(), 2u);
  EXPECT_TRUE(s->axes[0].periodic);
  EXPECT_FALSE(s->axes[1].periodic);
  EXPECT_EQ(s->lights.size(), 24u);
  EXPECT_EQ(s->images.size(), 48u);
  auto last = load_session_image(s.value(), 47);
  ASSERT_TRUE(last.ok()) << last.error().message();
}

TEST(BundledScenes, OrenNayar4dOnAReducedGridGivesTheTexelTensor) {
  test::ScratchDir dir;
  std::ifstream in(bundled("oren-nayar-4d.json"));
  nlohmann::json j = nlohmann::json::parse(in);
  const std::vector<std::pair<std::string, int>> counts = {
      {"light_azimuth", 4}, {"light_zenith", 3}, {"view_azimuth", 4}, {"view_zenith", 2}};
  for (const auto& [axis, n] : counts) j["rig"][axis]["count"] = n;
  const auto scene_file = test::write_scene(dir.path(), "on4d_small.json", j);
  SimulateStats stats;
  test::simulate_ok(scene_file, dir / "s", stats);
  EXPECT_EQ(stats.primary_rays.load(), 0u);  // texel space: no ray casting
  EXPECT_EQ(stats.specular_evaluations.load(), 0u);
  EXPECT_EQ(stats.diffuse_evaluations.load(), 4u * 3 * 4 * 2 * 256);
  auto s = load_session(dir / "s");
  ASSERT_TRUE(s.ok()) << s.error().message();
  EXPECT_EQ(s.value().kind, SessionKind::Texel);
  ASSERT_EQ(s.value().axes.size(), 4u);
  EXPECT_EQ(s.value().axes[0].name, "light_azimuth");
  EXPECT_EQ(s.value().axes[3].name, "view_zenith");
  auto t = read_npy_as<float>(dir / "s" / s.value().texel->file);
  ASSERT_TRUE(t.ok()) << t.error().message();
  EXPECT_EQ(t.value().shape(), (Shape{4, 3, 4, 2, 2, 16, 16, 3}));
  // Diffuse only: both polarizer slices are I_d/2 and equal.
  const size_t slice = 16 * 16 * 3;
  for (size_t i = 0; i < t.value().size(); i += 2 * slice)
    for (size_t k = 0; k < slice; ++k) ASSERT_EQ(t.value()[i + k], t.value()[i + slice + k]);
  // Oren–Nayar is view dependent: two view zeniths of the same texel differ.
  EXPECT_NE(t.value()[0], t.value()[2 * slice]);
}

}  // namespace
}  // namespace wtex::sim
