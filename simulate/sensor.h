// From radiance to a recorded image: the polarizer, then the sensor effects
// the scene lists, in this order: exposure scale → noise → camera response →
// saturation. Every random draw is keyed by (seed, image, pixel, channel).
#pragma once

#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "common/image/image.h"
#include "simulate/image_renderer.h"
#include "simulate/scene.h"

namespace wtex::sim {

// Transmission of the light's (linearly polarised) specular part through the
// camera polarizer at `theta_deg` relative to the light's polarizer:
//   cos²θ without leakage; (1 − e)·cos²θ + e with extinction ratio e,
// so the crossed state (90°) leaks e·I_s. Diffuse light is unpolarised and
// always passes at 1/2 (paper eqs. 6–7).
double specular_transmission(double theta_deg, std::optional<double> extinction_ratio);

// I = I_d/2 + T(θ)·I_s per pixel and channel, into an RGB image.
void compose_polarized(const ShotRadiance& radiance, int width, int height, double theta_deg,
                       std::optional<double> extinction_ratio, ImageF& out);

void scale_image(ImageF& image, double factor);

// Gaussian approximation of Poisson–Gaussian sensor noise (Foi et al. 2008):
// v + sqrt(gain·max(v,0) + read_sigma²)·z, z ~ N(0,1) drawn per pixel and
// channel from (seed, image_key).
void add_sensor_noise(ImageF& image, const NoiseSpec& noise, uint64_t seed, uint64_t image_key, int threads);

// Per-image response curve v' = gain · S · (max(v,0)/S)^gamma, S = full scale.
struct ResponseCurve {
  double gamma = 1.0;
  double gain = 1.0;
};
ResponseCurve draw_response_curve(const CameraResponseSpec& spec, uint64_t seed, uint64_t image_key);
void apply_response_curve(ImageF& image, const ResponseCurve& curve, double full_scale);

// Clip to [0, saturation].
void saturate_image(ImageF& image, double saturation);

// Calibration error: the true pose is the nominal one followed by a small
// random rotation (about a random axis, angle ~ N(0, rotation_deg)) and a
// translation (~ N(0, translation) per camera axis).
glm::dmat4 jitter_pose(const glm::dmat4& nominal, const PoseJitterSpec& spec, uint64_t seed, uint64_t view);

}  // namespace wtex::sim
