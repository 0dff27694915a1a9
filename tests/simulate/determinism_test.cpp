// Same seed → identical bytes (whatever the thread count); different seed →
// different noise.
#include <cmath>

#include <gtest/gtest.h>

#include "common/session/session_io.h"
#include "tests/simulate/sim_test_util.h"

namespace wtex::sim {
namespace {

nlohmann::json noisy_scene() {
  nlohmann::json j = test::small_sphere_scene();
  j["rig"]["steps"] = 2;
  j["material"]["specular"] = {{"model", "ward"}, {"ks", {0.2, 0.2, 0.2}}, {"alpha_x", 0.2}, {"alpha_y", 0.4}};
  j["effects"] = nlohmann::json::parse(R"({"noise": {"gain": 0.001, "read_sigma": 0.01},
      "interreflection": {"samples": 2}, "pose_jitter": {}, "camera_response": {}})");
  return j;
}

TEST(Determinism, SameSeedGivesIdenticalBytesAcrossThreadCounts) {
  test::ScratchDir dir;
  const auto scene_file = test::write_scene(dir.path(), "noisy.json", noisy_scene());
  SimulateStats a, b;
  test::simulate_ok(scene_file, dir / "a", a, 42, 1);
  test::simulate_ok(scene_file, dir / "b", b, 42, 2);
  auto session = load_session(dir / "a");
  ASSERT_TRUE(session.ok()) << session.error().message();
  ASSERT_EQ(session.value().images.size(), 4u);
  for (const auto& e : session.value().images)
    EXPECT_EQ(test::read_bytes(dir / "a" / e.file), test::read_bytes(dir / "b" / e.file)) << e.file;
  EXPECT_EQ(test::read_bytes(dir / "a" / "session.json"), test::read_bytes(dir / "b" / "session.json"));
}

TEST(Determinism, DifferentSeedGivesDifferentNoise) {
  test::ScratchDir dir;
  nlohmann::json j = noisy_scene();
  j["effects"] = nlohmann::json::parse(R"({"noise": {"gain": 0.001, "read_sigma": 0.01}})");
  const auto scene_file = test::write_scene(dir.path(), "noisy.json", j);
  SimulateStats a, b;
  test::simulate_ok(scene_file, dir / "a", a, 1);
  test::simulate_ok(scene_file, dir / "b", b, 2);
  auto sa = load_session(dir / "a");
  auto sb = load_session(dir / "b");
  ASSERT_TRUE(sa.ok() && sb.ok());
  auto ia = load_session_image(sa.value(), 0);
  auto ib = load_session_image(sb.value(), 0);
  ASSERT_TRUE(ia.ok() && ib.ok());
  double diff2 = 0;
  size_t differing = 0;
  for (size_t i = 0; i < ia.value().data.size(); ++i) {
    const double d = ia.value().data[i] - ib.value().data[i];
    diff2 += d * d;
    differing += d != 0.0;
  }
  EXPECT_GT(differing, ia.value().data.size() * 9 / 10);
  // Two independent draws differ with variance 2σ² >= 2·0.01² everywhere.
  EXPECT_GT(diff2 / ia.value().data.size(), 1.5 * 0.01 * 0.01);
}

}  // namespace
}  // namespace wtex::sim
