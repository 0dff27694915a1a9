// The decoded albedo against a simulated session's true albedo map (issue 4's
// fitting target). A texel's truth is the map sampled at the texel's texture
// coordinate (the triangle's corner texcoords interpolated at the texel's
// barycentric offsets). Texels fall into three groups, scored apart:
//  - measured: at least one sample the Lambert fit can use (seen, not in a
//    cast shadow, lit at cos θ_i above the fit's threshold);
//  - unmeasured: seen, but never lit (every sample shadowed or too grazing),
//    so the fit filled their albedo from neighbours: not recoverable;
//  - unseen: no valid sample at all (not scored).
// "seen" (measured + unmeasured) is the figure wtex-eval always reported.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "common/core/result.h"
#include "encoder/core/session_sampling.h"

namespace wtex::encoder {

struct AlbedoScore {
  std::optional<double> seen_psnr_db;        // MAX = 1, over every channel of every seen texel
  std::optional<double> measured_psnr_db;
  std::optional<double> unmeasured_psnr_db;
  uint64_t measured_texels = 0;
  uint64_t unmeasured_texels = 0;
};

// `albedo` is faces·m·m, patch-major. The session must have been sampled with
// the cast-shadow test on, or every seen sample counts as lit.
// min_cos_incidence is the encoder's diffuse-fit threshold. With csv set,
// writes one row per seen texel (sample counts, view angles, errors) there.
Result<AlbedoScore> score_albedo(const SampledSession& s, const std::vector<glm::vec3>& albedo,
                                 float min_cos_incidence, const std::filesystem::path& csv = {});

}  // namespace wtex::encoder
