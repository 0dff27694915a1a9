#include "simulate/sensor.h"

#include <cmath>

#include <gtest/gtest.h>

namespace wtex::sim {
namespace {

TEST(Polarizer, TransmissionFollowsCosSquaredAndLeaks) {
  EXPECT_DOUBLE_EQ(specular_transmission(0, std::nullopt), 1.0);
  EXPECT_NEAR(specular_transmission(90, std::nullopt), 0.0, 1e-15);
  EXPECT_NEAR(specular_transmission(45, std::nullopt), 0.5, 1e-12);
  EXPECT_NEAR(specular_transmission(90, 0.03), 0.03, 1e-12);
  EXPECT_NEAR(specular_transmission(0, 0.03), 1.0, 1e-12);
}

TEST(SensorNoise, MeanAndVarianceMatchPoissonGaussianModel) {
  const float level = 0.4f;
  ImageF img(256, 256, 3, level);
  NoiseSpec spec{0.01, 0.02};
  add_sensor_noise(img, spec, 7, 3, 2);
  double sum = 0, sum2 = 0;
  for (float v : img.data) sum += v;
  const double mean = sum / img.data.size();
  for (float v : img.data) sum2 += (v - mean) * (v - mean);
  const double var = sum2 / img.data.size();
  const double expected_var = spec.gain * level + spec.read_sigma * spec.read_sigma;
  EXPECT_NEAR(mean, level, 5 * std::sqrt(expected_var / img.data.size()));
  EXPECT_NEAR(var / expected_var, 1.0, 0.02);
}

TEST(SensorNoise, IndependentOfThreadCount) {
  ImageF a(64, 32, 3, 0.3f), b = a;
  add_sensor_noise(a, NoiseSpec{}, 11, 5, 1);
  add_sensor_noise(b, NoiseSpec{}, 11, 5, 2);
  EXPECT_EQ(a.data, b.data);
}

TEST(CameraResponse, CurveIsGainTimesPower) {
  ImageF img(2, 1, 1);
  img.data = {0.25f, -0.1f};
  apply_response_curve(img, ResponseCurve{2.0, 1.5}, 1.0);
  EXPECT_NEAR(img.data[0], 1.5 * 0.0625, 1e-7);
  EXPECT_EQ(img.data[1], 0.0f);  // negative noise maps to 0, never NaN
}

TEST(PoseJitter, ZeroJitterKeepsPoseAndNonZeroMovesIt) {
  glm::dmat4 pose(1.0);
  pose[3] = glm::dvec4(0.1, 0.2, 3.0, 1.0);
  const glm::dmat4 same = jitter_pose(pose, PoseJitterSpec{0.0, 0.0}, 1, 0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(same[c][r], pose[c][r], 1e-15);
  const glm::dmat4 moved = jitter_pose(pose, PoseJitterSpec{0.5, 0.01}, 1, 0);
  double diff = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) diff += std::fabs(moved[c][r] - pose[c][r]);
  EXPECT_GT(diff, 1e-4);
  // Still a rigid transform: the rotation block stays orthonormal.
  const glm::dmat3 rot(moved);
  const glm::dmat3 rtr = glm::transpose(rot) * rot;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(rtr[c][r], c == r ? 1.0 : 0.0, 1e-12);
}

}  // namespace
}  // namespace wtex::sim
