// Stage "fit" of the model-based methods: the per-texel Lambert albedo
// (eq. 8) and one global lobe (eq. 13 or eq. 9) from the shadow-free
// samples (docs/encoder.md, "diffuse fit", "specular fit").
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "common/core/result.h"
#include "encoder/core/encode_options.h"
#include "encoder/core/encode_report.h"
#include "encoder/core/reflection_model.h"
#include "encoder/core/session_sampling.h"

namespace wtex::encoder {

// The reflection model as fitted (before coding), or as a decoder sees it.
struct FittedModel {
  std::vector<glm::vec3> albedo;  // faces·m·m K_d, patch-major
  SpecularLobe lobe;
};

// No model: zero albedo, no lobe (image-based coding and the baselines).
FittedModel empty_model(const SampledSession& session);

// Fits the albedo of every texel (unmeasured texels filled from their patch)
// and the global lobe; reports the lobe fit and the filled texel count.
// Io when a streamed store cannot be read. `progress` hears "fit samples"
// per face and "fit lobe" before and after the lobe's iterations.
Result<FittedModel> fit_reflection_model(const SampledSession& session, const FitOptions& options, int threads,
                                         EncodeReport& report, const ProgressFn& progress = {});

}  // namespace wtex::encoder
