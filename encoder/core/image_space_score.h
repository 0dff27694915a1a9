// Image-space scoring (wtex-eval): every input view is re-rendered through
// the mesh on the CPU — per pixel the surface point its centre sees (from the
// depth maps), the reflection model there with the decoded parameters, plus
// the decoded residual bilinearly interpolated in the face's patch — and
// compared with the input, separated like the texel samples (I_d + I_s),
// over the covered pixels.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "common/core/result.h"
#include "encoder/core/reflection_model.h"
#include "encoder/core/session_sampling.h"

namespace wtex::encoder {

struct ImageScore {
  double squared_error = 0;
  uint64_t values = 0;  // covered pixels × 3
};

// residual(face, channel) returns the decoded block [x][y][grid] (empty: zero).
using ResidualSource = std::function<Result<std::vector<float>>(size_t face, uint32_t channel)>;

// One score per grid point. When render_dir is not empty, each view's
// rendering is written there as a linear EXR (view_NNN.exr).
Result<std::vector<ImageScore>> score_image_space(const SampledSession& s, const std::vector<glm::vec3>& albedo,
                                                  const SpecularLobe& lobe, const ResidualSource& residual,
                                                  const std::filesystem::path& render_dir, int threads);

}  // namespace wtex::encoder
