// Building one face's n-D blocks, one per colour channel, laid out
// [x][y][grid] (x slowest, the sampling grid fastest, row-major over the
// session's axes): the tensor the wavelet transforms (paper Fig. 18).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "encoder/core/reflection_model.h"
#include "encoder/core/sample_cache.h"
#include "encoder/core/texel_sampler.h"

namespace wtex::encoder {

enum class BlockContent {
  Residual,  // input − I_reflect (eq. 1): wavelet-texture
  Input,     // the input itself: image-based texture and the other baselines
};

struct ResidualContext {
  const SamplerSetup* setup = nullptr;      // geometry, grid, views, lights
  const std::vector<glm::vec3>* albedo = nullptr;  // faces·m·m, the *decoded* K_d
  SpecularLobe lobe;
  BlockContent content = BlockContent::Residual;
};

// Writes 3 blocks of m·m·grid floats into out[0..2] (each resized) and the
// per-block presence mask (1 = measured sample) into `present` ([x][y][g]).
void build_face_blocks(const ResidualContext& ctx, size_t face, const std::vector<CachedSample>& samples,
                       std::vector<float> (&out)[3], std::vector<uint8_t>& present);

// The model prediction I_reflect at one cached sample (for evaluation).
glm::vec3 model_at(const ResidualContext& ctx, size_t face, const CachedSample& s, ObservationGeometry& scratch);

}  // namespace wtex::encoder
