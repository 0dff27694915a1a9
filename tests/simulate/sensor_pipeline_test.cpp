// The per-image sensor effects as they land in a session: exposure and
// quantization, noise-free ground truth, pose jitter and camera response.
#include <cmath>

#include <gtest/gtest.h>

#include "common/session/session_io.h"
#include "tests/simulate/sim_test_util.h"

namespace wtex::sim {
namespace {

struct Simulated {
  Session session;
  std::vector<ImageF> images;
};

Simulated run(const test::ScratchDir& dir, const std::string& name, const nlohmann::json& scene) {
  SimulateStats stats;
  Simulated out;
  test::simulate_ok(test::write_scene(dir.path(), name + ".json", scene), dir / name, stats);
  auto s = load_session(dir / name);
  EXPECT_TRUE(s.ok()) << s.error().message();
  out.session = s.value();
  for (size_t i = 0; i < out.session.images.size(); ++i) {
    auto img = load_session_image(out.session, i);
    EXPECT_TRUE(img.ok()) << img.error().message();
    out.images.push_back(img.value());
  }
  return out;
}

nlohmann::json base_scene() {
  nlohmann::json j = test::small_sphere_scene();
  j["rig"]["steps"] = 2;
  j["lights"][0]["intensity"] = {6.0, 6.0, 6.0};  // some pixels exceed full scale
  return j;
}

TEST(SensorPipeline, SixteenBitExposureRoundTripsWithinOneCode) {
  test::ScratchDir dir;
  const Simulated ref = run(dir, "ref", base_scene());
  nlohmann::json j = base_scene();
  j["effects"] = nlohmann::json::parse(R"({"exposure": {"scale": 0.5, "bit_depth": 16, "transfer": "linear"}})");
  const Simulated q = run(dir, "q16", j);
  ASSERT_EQ(q.session.images.size(), ref.session.images.size());
  EXPECT_EQ(q.session.images[0].format, ImageFileFormat::Png);
  EXPECT_DOUBLE_EQ(q.session.images[0].exposure, 0.5);
  size_t clipped = 0;
  for (size_t i = 0; i < ref.images.size(); ++i)
    for (size_t k = 0; k < ref.images[i].data.size(); ++k) {
      // Loaded = code/65535 / 0.5; the scene value ×0.5 is clipped at 1.
      const float expected = std::min(ref.images[i].data[k], 2.0f);
      clipped += ref.images[i].data[k] > 2.0f;
      ASSERT_NEAR(q.images[i].data[k], expected, 1.0f / 65535.0f / 0.5f) << i << ":" << k;
    }
  EXPECT_GT(clipped, 0u);
}

TEST(SensorPipeline, EightBitSrgbQuantizesAndSaturates) {
  test::ScratchDir dir;
  const Simulated ref = run(dir, "ref", base_scene());
  nlohmann::json j = base_scene();
  j["effects"] = nlohmann::json::parse(R"({"exposure": {"scale": 1.0, "saturation": 0.6, "bit_depth": 8, "transfer": "srgb"}})");
  const Simulated q = run(dir, "q8", j);
  EXPECT_EQ(q.session.images[0].transfer, TransferFunction::Srgb);
  size_t saturated = 0;
  for (size_t i = 0; i < ref.images.size(); ++i)
    for (size_t k = 0; k < ref.images[i].data.size(); ++k) {
      const float expected = std::min(ref.images[i].data[k], 0.6f);
      saturated += ref.images[i].data[k] > 0.6f;
      // sRGB 8-bit steps are at most ~0.013 in linear units below 1.
      ASSERT_NEAR(q.images[i].data[k], expected, 0.007f) << i << ":" << k;
    }
  EXPECT_GT(saturated, 0u);
}

TEST(SensorPipeline, NoiseFreeGroundTruthEqualsTheCleanRendering) {
  test::ScratchDir dir;
  const Simulated ref = run(dir, "ref", base_scene());
  nlohmann::json j = base_scene();
  j["effects"] = nlohmann::json::parse(R"({"noise": {"gain": 0.001, "read_sigma": 0.01}})");
  j["output"] = {{"noise_free_images", true}};
  const Simulated noisy = run(dir, "noisy", j);
  ASSERT_TRUE(noisy.session.ground_truth.has_value());
  ASSERT_EQ(noisy.session.ground_truth->noise_free_images.size(), noisy.session.images.size());
  for (size_t i = 0; i < noisy.session.images.size(); ++i) {
    auto clean = load_session_noise_free_image(noisy.session, i);
    ASSERT_TRUE(clean.ok()) << clean.error().message();
    EXPECT_EQ(clean.value().data, ref.images[i].data);
    EXPECT_NE(noisy.images[i].data, ref.images[i].data);
  }
}

TEST(SensorPipeline, PoseJitterRecordsNominalPosesAndRendersTrueOnes) {
  test::ScratchDir dir;
  const Simulated ref = run(dir, "ref", base_scene());
  nlohmann::json j = base_scene();
  j["effects"] = nlohmann::json::parse(R"({"pose_jitter": {"rotation_deg": 1.0, "translation": 0.01}})");
  const Simulated jit = run(dir, "jit", j);
  const auto nominal = all_view_poses(*ref.session.camera);
  const auto recorded = all_view_poses(*jit.session.camera);
  ASSERT_EQ(nominal.size(), recorded.size());
  for (size_t v = 0; v < nominal.size(); ++v) EXPECT_EQ(nominal[v], recorded[v]);
  EXPECT_NE(jit.images[0].data, ref.images[0].data);
  const auto& truth = jit.session.calibration["pose_jitter"]["true_poses"];
  ASSERT_EQ(truth.size(), nominal.size());
  EXPECT_NE(truth[0][0][3].get<double>(), nominal[0][3][0]);  // translation x moved
}

TEST(SensorPipeline, CameraResponseIsPerImageAndRecorded) {
  test::ScratchDir dir;
  const Simulated ref = run(dir, "ref", base_scene());
  nlohmann::json j = base_scene();
  j["effects"] = nlohmann::json::parse(R"({"camera_response": {"gamma_min": 0.8, "gamma_max": 1.2, "gain_sigma": 0.05}})");
  const Simulated r = run(dir, "resp", j);
  const auto& curves = r.session.calibration["camera_response"];
  ASSERT_EQ(curves.size(), r.session.images.size());
  EXPECT_NE(curves[0]["gamma"].get<double>(), curves[1]["gamma"].get<double>());
  for (size_t i = 0; i < r.images.size(); ++i) {
    const double gamma = curves[i]["gamma"], gain = curves[i]["gain"];
    for (size_t k = 0; k < r.images[i].data.size(); k += 97)
      ASSERT_NEAR(r.images[i].data[k], gain * std::pow(std::max(ref.images[i].data[k], 0.0f), gamma), 1e-5);
  }
}

}  // namespace
}  // namespace wtex::sim
