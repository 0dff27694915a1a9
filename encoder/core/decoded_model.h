// The reflection model of a container as its decoder sees it, per texel of
// the session's geometry: the decoded albedo atlas and lobe (wtex-eval
// scores against it; the point evaluation shades with it).
#pragma once

#include <string>

#include "common/container/container_reader.h"
#include "encoder/core/model_fit.h"
#include "encoder/core/session_sampling.h"

namespace wtex::encoder {

// The sampler settings the container was encoded with (its metadata), so
// that a re-sampling yields the encoder's valid samples; the diffuse fit's
// min_cos_incidence goes to `min_cos_incidence` when given.
SamplingOptions container_sampling(const container::ContainerView& container, float* min_cos_incidence = nullptr);

// Zero albedo and no lobe for containers without those sections (the
// baselines, image-based coding). Errors name `what`.
Result<FittedModel> decode_model(const container::ContainerView& container, const SampledSession& session,
                                 const std::string& what);

}  // namespace wtex::encoder
