#include "tests/stability/brdf/brdf_cases.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "common/brdf/angles.h"
#include "common/brdf/conventions.h"
#include "common/brdf/lambert.h"
#include "common/brdf/torrance_sparrow.h"

namespace wtex::stability {

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

glm::vec3 direction(double theta, double phi) {
  if (theta == kPi / 2) return direction_with_cosine(0.0f, phi);  // exactly grazing
  return glm::vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
}

glm::vec3 direction_with_cosine(float c, double phi) {
  const double s = std::sqrt(std::max(0.0, 1.0 - double(c) * c));  // |c| <= 1 by construction
  return glm::vec3(float(s * std::cos(phi)), float(s * std::sin(phi)), c);
}

std::vector<BrdfCase> stability_cases() {
  std::vector<BrdfCase> out;
  const glm::vec3 z(0, 0, 1);
  auto add = [&](const std::string& group, glm::vec3 n, glm::vec3 l, glm::vec3 v, float k, float sigma,
                 float eta = 1.5f) { out.push_back({n, l, v, k, sigma, eta, glm::vec3(0.0f), 0, group}); };

  // Dense grid: L over 25 zeniths x 8 azimuths (90° exactly included, and
  // beyond it back-facing light), V over 13 zeniths x 4 azimuths.
  for (int il = 0; il <= 24; ++il)
    for (int jl = 0; jl < 8; ++jl)
      for (int iv = 0; iv <= 12; ++iv)
        for (int jv = 0; jv < 4; ++jv)
          for (float s : {1e-6f, 0.2f, 10.0f}) {
            const double tl = il == 12 ? kPi / 2 : kPi * il / 24, tv = iv == 6 ? kPi / 2 : kPi * iv / 12;
            add("grid", z, direction(tl, 2 * kPi * jl / 8), direction(tv, 2 * kPi * jv / 4 + 0.3), 0.7f, s);
          }

  // Grazing: N·L and N·V from 0.1 down to exactly 0, through fp32 subnormals.
  const float cosines[] = {0.1f, 1e-3f, 1e-7f, 1e-20f, 1e-30f, 1e-37f, 1e-39f, 1e-44f, 0.0f, -0.0f};
  for (float c : cosines)
    for (float s : {1e-6f, 0.05f, 0.5f, 10.0f}) {
      add("grazing view", z, direction(0.4, 0.0), direction_with_cosine(c, kPi), 0.7f, s);
      add("grazing light", z, direction_with_cosine(c, 0.0), direction(0.4, kPi), 0.7f, s);
      add("grazing both", z, direction_with_cosine(c, 0.0), direction_with_cosine(c, kPi + 0.1), 0.7f, s);
      add("grazing both", z, direction_with_cosine(c, 0.0), direction_with_cosine(c, 0.2), 0.7f, s);
    }
  // Back-facing light, view, both, and exactly −N.
  for (float c : {-1e-30f, -1e-7f, -0.1f, -0.9f, -1.0f}) {
    add("back-facing view", z, direction(0.4, 0.0), direction_with_cosine(c, kPi), 0.7f, 0.2f);
    add("back-facing light", z, direction_with_cosine(c, 0.0), direction(0.4, kPi), 0.7f, 0.2f);
    add("back-facing both", z, direction_with_cosine(c, 0.0), direction_with_cosine(c, 1.0), 0.7f, 0.2f);
  }
  // L = −V: exactly, and nearly (|L + V| around the 1e-6 guard).
  for (double t : {0.0, 0.4, 1.2, kPi / 2}) {
    const glm::vec3 l = direction(t, 0.3);
    add("L = -V", z, l, -l, 0.7f, 0.2f);
    for (double d : {1e-8, 1e-7, 1e-6, 1e-5, 1e-3})
      add("L ~ -V", z, l, -glm::normalize(l + glm::vec3(0.0f, float(d), 0.0f)), 0.7f, 0.2f);
  }
  // N·H → 1: L and V mirror images up to an offset d, so α ≈ d/2, at a
  // roughness that makes the lobe sensitive to α (acos(N·H) would give 0 for
  // α below ~2.4e-4 in fp32).
  for (double d : {0.0, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 3e-4, 1e-3, 1e-2})
    for (float s : {1e-6f, 1e-4f, 1e-3f, 1e-2f}) {
      add("N.H -> 1", z, direction(0.5, 0.0), direction(0.5 + d, kPi), 0.7f, s);
      add("N.H -> 1", z, direction(1e-3, 0.0), direction(1e-3 + d, kPi), 0.7f, s);
    }
  // σ extremes, including 0 and a negative value (floored like 1e-6).
  for (float s : {-1.0f, 0.0f, 1e-30f, 1e-6f, 1e-4f, 1.0f, 10.0f, 1e3f, 1e30f})
    for (double t : {0.0, 0.3, 1.0, 1.5})
      add("sigma extreme", z, direction(t, 0.0), direction(t + 0.05, kPi), 0.7f, s);
  // K_s = 0 at the lobe peak, at grazing and at every σ extreme.
  for (float s : {1e-6f, 0.2f, 10.0f}) {
    add("K_s = 0", z, direction(0.5, 0.0), direction(0.5, kPi), 0.0f, s);
    add("K_s = 0", z, direction_with_cosine(1e-7f, 0.0), direction_with_cosine(1e-7f, kPi), 0.0f, s);
  }
  // A tilted normal, with η at the ends of the scene parser's range.
  const glm::vec3 tilted = glm::normalize(glm::vec3(0.3f, -0.2f, 0.9f));
  for (float eta : {1.0001f, 1.01f, 1.5f, 4.0f})
    for (int i = 0; i < 16; ++i)
      add("tilted normal", tilted, direction(0.1 * i, 0.4 * i), direction(0.08 * i, 2.0 + 0.3 * i), 0.7f, 0.15f, eta);

  // Shading inputs (mode 1): lights and camera at zero distance, zero-length
  // and extreme-length interpolated normals.
  auto shading = [&](const std::string& group, glm::vec3 n, glm::vec3 light, glm::vec3 camera, glm::vec3 p) {
    out.push_back({n, light, camera, 0.7f, 0.2f, 1.5f, p, 1, group});
  };
  const glm::vec3 p(0.3f, -0.2f, 0.5f), cam = p + glm::vec3(0.0f, 1.0f, 3.0f), light = p + glm::vec3(1.0f, 0.5f, 2.0f);
  shading("light at zero distance", z, p, cam, p);
  shading("light at zero distance", z, p + glm::vec3(0, 0, 1e-12f), cam, p);
  shading("light at zero distance", z, p + glm::vec3(0, 0, 5e-11f), cam, p);
  shading("light at zero distance", z, glm::vec3(0, 0, 1e-9f), cam, glm::vec3(0.0f));  // just above the guard
  shading("light at zero distance", z, glm::vec3(1e-30f, 0, 1e-30f), cam, glm::vec3(0.0f));
  shading("camera at zero distance", z, light, p, p);
  shading("light far away", z, glm::vec3(0, 1e30f, 1e30f), cam, glm::vec3(0.0f));
  for (float len : {0.0f, 1e-38f, 1e-25f, 1e-21f, 1e-19f, 1e-15f, 1e-6f, 1.0f, 1e20f, 1e38f}) {
    shading("normal length", glm::vec3(0.0f, 0.6f, 0.8f) * len, light, cam, p);
    shading("normal length", glm::vec3(len, 0.0f, 0.0f), light, cam, p);
  }
  shading("normal length", glm::vec3(std::numeric_limits<float>::infinity(), 0.0f, 1.0f), light, cam, p);
  shading("normal length", glm::vec3(-0.0f, 0.0f, -0.0f), light, cam, p);
  return out;
}

BrdfOutputs evaluate_cpu(const BrdfCase& c) {
  glm::vec3 n = c.n, l = c.l, v = c.v;
  if (c.mode == 1) {
    n = brdf::normalize_or_zero(c.n, brdf::kMinNormalLength);
    l = brdf::direction_or_zero(c.p, c.l);
    v = brdf::direction_or_zero(c.p, c.v);
  }
  BrdfOutputs o;
  o.lambert = brdf::lambert(n, l, v, c.k);
  o.simple = brdf::torrance_sparrow_simple(n, l, v, c.k, c.sigma);
  o.full = brdf::torrance_sparrow_full(n, l, v, c.k, c.sigma, c.eta);
  o.angle = brdf::angle_between(n, l);
  o.n = n;
  o.l_length = glm::length(l);
  return o;
}

DoubleReference evaluate_double(const glm::vec3& nf, const glm::vec3& lf, const glm::vec3& vf, double k, double sigma,
                                double eta) {
  const glm::dvec3 n(nf), l(lf), v(vf);
  DoubleReference r;
  r.n_dot_l = glm::dot(n, l);
  r.n_dot_v = glm::dot(n, v);
  // Same guards as common/brdf (conventions.h): grazing or back-facing, and
  // a half vector shorter than 1e-6.
  if (!(r.n_dot_l > brdf::kMinCosine) || !(r.n_dot_v > brdf::kMinCosine)) return r;
  const glm::dvec3 sum = l + v;
  const double len = glm::length(sum);
  if (!(len >= brdf::kDegenerateHalfLength)) return r;
  const glm::dvec3 h = sum / len;  // len >= 1e-6
  r.alpha = std::atan2(glm::length(glm::cross(n, h)), glm::dot(n, h));
  const double s = std::max(sigma, double(brdf::kMinGaussianSigma));
  const double lobe = std::exp(-r.alpha * r.alpha / (2 * s * s));
  r.simple = k * lobe;
  // Eq. 9: exact dielectric Fresnel and the V-groove G, in double.
  const double nh = glm::dot(n, h), vh = glm::dot(v, h);
  if (!(vh > 0)) return r;
  const double g = std::clamp(std::min(2 * nh * r.n_dot_v / vh, 2 * nh * r.n_dot_l / vh), 0.0, 1.0);
  const double c = std::clamp(vh, 0.0, 1.0), e = std::max(eta, 1.0001);
  const double gg = std::sqrt(e * e - 1 + c * c);
  const double f = 0.5 * (gg - c) * (gg - c) / ((gg + c) * (gg + c)) *
                   (1 + std::pow(c * (gg + c) - 1, 2) / std::pow(c * (gg - c) + 1, 2));
  r.full = std::clamp(f, 0.0, 1.0) * g * k / r.n_dot_v * lobe;
  return r;
}

}  // namespace wtex::stability
