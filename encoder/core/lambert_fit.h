// Per-texel Lambert albedo (paper eq. 8) by least squares over the valid
// samples of one texel: I_d,c = K_d,c · S_c, where S_c = Σ_lights I_l,c cos θ_i,l
// is the shading of that sample. Minimising Σ (I_d − K_d S)² gives
// K_d = Σ S·I_d / Σ S². Samples whose best cos θ_i is below a threshold are
// left out: near grazing incidence the diffuse term is tiny and dominated by
// normal and calibration errors.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "encoder/core/atlas.h"

namespace wtex::encoder {

struct LambertAccumulator {
  glm::dvec3 s_dot_i{0.0};
  glm::dvec3 s_dot_s{0.0};
  size_t samples = 0;

  void add(const glm::vec3& diffuse, const glm::vec3& shading) {
    s_dot_i += glm::dvec3(shading) * glm::dvec3(diffuse);
    s_dot_s += glm::dvec3(shading) * glm::dvec3(shading);
    ++samples;
  }
};

struct LambertTexel {
  glm::vec3 kd{0.0f};
  bool measured = false;  // false: no valid sample, value filled from neighbours
};

// Solves each texel's accumulator. Channels with Σ S² = 0 give K_d = 0.
// Negative estimates (noise on a black texel) are clamped to 0: albedo is
// physically non-negative.
LambertTexel solve_lambert(const LambertAccumulator& acc);

// Fills texels without samples from measured neighbours inside the same
// patch (repeated 4-neighbour averaging, which grows the measured region one
// ring per pass), then any patch with no measured texel at all from the mean
// of all measured texels. `patch_texels` = m·m, `texels` is faces·m·m in
// patch-major order, `usable` marks texels that belong to a triangle.
// Returns the number of texels that were filled.
size_t fill_unmeasured_texels(std::vector<LambertTexel>& texels, const std::vector<bool>& usable, int m);
// The same over an atlas's patches, each of its own side (AtlasLayout::first_texel).
size_t fill_unmeasured_texels(std::vector<LambertTexel>& texels, const std::vector<bool>& usable,
                              const AtlasLayout& atlas);

}  // namespace wtex::encoder
