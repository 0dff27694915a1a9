// Building one face's n-D blocks, one per colour channel, laid out
// [x][y][grid] (x slowest, the sampling grid fastest, row-major over the
// session's axes): the tensor the wavelet transforms (paper Fig. 18).
#pragma once

#include <array>
#include <vector>

#include <glm/vec3.hpp>

#include "encoder/core/model_terms.h"
#include "encoder/core/reflection_model.h"
#include "encoder/core/sample_store.h"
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
  // When held, the albedo-free terms of this lobe at every sample of the
  // faces it covers (model_terms.h); other faces evaluate the model.
  const ModelTerms* terms = nullptr;
};

// Writes the 3 blocks of m·m·grid floats of `face` into out[0..2] (each
// resized; only the channels in `which` when given) and the per-block
// presence mask (1 = measured sample) into `present` ([x][y][g]), then fills
// the samples without data (residual_fill.h).
Status build_face_blocks(const ResidualContext& ctx, const SampleStore& samples, size_t face,
                         std::vector<float> (&out)[3], std::vector<uint8_t>& present,
                         std::array<bool, 3> which = {true, true, true});

// The part of SampleStore::scatter every in-memory store shares: the
// samples' values (or residuals) at [x][y][grid].
void scatter_samples(const ResidualContext& ctx, size_t face, const std::vector<CachedSample>& samples,
                     const ChannelBlocks& blocks, std::vector<uint8_t>& present);

// The albedo-free terms at one cached sample: S and the lobe.
SampleTerms sample_terms_at(const ResidualContext& ctx, size_t face, const CachedSample& s,
                            ObservationGeometry& scratch);

// The model's two terms at one cached sample: K_d ⊙ S and the lobe.
struct ModelParts {
  glm::vec3 diffuse{0.0f};
  glm::vec3 specular{0.0f};
};
ModelParts model_parts_at(const ResidualContext& ctx, size_t face, const CachedSample& s, ObservationGeometry& scratch);

// The model prediction I_reflect at one cached sample (for evaluation).
glm::vec3 model_at(const ResidualContext& ctx, size_t face, const CachedSample& s, ObservationGeometry& scratch);

}  // namespace wtex::encoder
