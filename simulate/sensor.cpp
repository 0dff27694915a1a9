#include "simulate/sensor.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "common/core/parallel.h"
#include "simulate/random.h"

namespace wtex::sim {

double specular_transmission(double theta_deg, std::optional<double> extinction_ratio) {
  const double c = std::cos(theta_deg * std::numbers::pi / 180.0);
  const double e = extinction_ratio.value_or(0.0);
  return (1.0 - e) * c * c + e;
}

void compose_polarized(const ShotRadiance& radiance, int width, int height, double theta_deg,
                       std::optional<double> extinction_ratio, ImageF& out) {
  out = ImageF(width, height, 3);
  const float t = static_cast<float>(specular_transmission(theta_deg, extinction_ratio));
  const size_t n = radiance.diffuse.size();
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3 v = 0.5f * radiance.diffuse[i] + t * radiance.specular[i];
    out.data[3 * i] = v.r;
    out.data[3 * i + 1] = v.g;
    out.data[3 * i + 2] = v.b;
  }
}

void scale_image(ImageF& image, double factor) {
  const float f = static_cast<float>(factor);
  for (float& v : image.data) v *= f;
}

void add_sensor_noise(ImageF& image, const NoiseSpec& noise, uint64_t seed, uint64_t image_key, int threads) {
  const size_t n = image.data.size();
  const double read_var = noise.read_sigma * noise.read_sigma;
  float* data = image.data.data();
  auto perturb = [&](size_t i, double z) {
    const double v = data[i];
    // Variance >= 0: the Poisson part uses max(v, 0).
    const double sd = std::sqrt(noise.gain * std::max(v, 0.0) + read_var);
    data[i] = static_cast<float>(v + sd * z);
  };
  // Values 2k and 2k+1 share one key and use both Box–Muller outputs.
  parallel_for(
      (n + 1) / 2,
      [&](size_t a, size_t b) {
        for (size_t k = a; k < b; ++k) {
          double z0, z1;
          standard_normal_pair(random_key(seed, RandomStream::Noise, image_key, k), z0, z1);
          perturb(2 * k, z0);
          if (2 * k + 1 < n) perturb(2 * k + 1, z1);
        }
      },
      threads);
}

ResponseCurve draw_response_curve(const CameraResponseSpec& spec, uint64_t seed, uint64_t image_key) {
  ResponseCurve c;
  const double u = uniform01(random_key(seed, RandomStream::CameraResponse, image_key, 0));
  c.gamma = spec.gamma_min + (spec.gamma_max - spec.gamma_min) * u;
  // Gain stays positive: clamp the draw at 0.1 so a wild sigma cannot flip it.
  c.gain = std::max(0.1, 1.0 + spec.gain_sigma * standard_normal(random_key(seed, RandomStream::CameraResponse, image_key, 1)));
  return c;
}

void apply_response_curve(ImageF& image, const ResponseCurve& curve, double full_scale) {
  // full_scale > 0 (parser: saturation >= 1e-9, default 1).
  const double inv = 1.0 / full_scale;
  for (float& v : image.data) {
    // pow of a negative base is NaN: noise below 0 maps to 0 (a real sensor
    // cannot report negative light after its response curve either).
    const double x = std::max(static_cast<double>(v), 0.0) * inv;
    v = static_cast<float>(curve.gain * full_scale * std::pow(x, curve.gamma));
  }
}

void saturate_image(ImageF& image, double saturation) {
  const float s = static_cast<float>(saturation);
  for (float& v : image.data) v = std::clamp(v, 0.0f, s);
}

glm::dmat4 jitter_pose(const glm::dmat4& nominal, const PoseJitterSpec& spec, uint64_t seed, uint64_t view) {
  auto normal = [&](uint64_t k) { return standard_normal(random_key(seed, RandomStream::PoseJitter, view, k)); };
  glm::dvec3 axis{normal(0), normal(1), normal(2)};
  const double len = glm::length(axis);
  // A zero-length draw (probability 0) falls back to the z axis.
  axis = len > 1e-12 ? axis / len : glm::dvec3(0, 0, 1);
  const double angle = spec.rotation_deg * normal(3) * std::numbers::pi / 180.0;
  glm::dmat4 jitter = glm::rotate(glm::dmat4(1.0), angle, axis);
  jitter[3] = glm::dvec4(spec.translation * normal(4), spec.translation * normal(5), spec.translation * normal(6), 1.0);
  return jitter * nominal;
}

}  // namespace wtex::sim
