// The four bundled scenes parse, simulate and reload. fish, cloth and
// ward-sphere run at full size; oren-nayar-4d runs on a reduced grid (the full
// 1.6 GB tensor is a by-hand run, see docs/scene.md).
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

TEST(BundledScenes, AllFourParse) {
  for (const char* name : {"fish.json", "cloth.json", "ward-sphere.json", "oren-nayar-4d.json"}) {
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
