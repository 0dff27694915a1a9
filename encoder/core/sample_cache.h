// The valid samples of every face, kept after sampling so that the later
// passes (statistics, selection, writing) rebuild each face's residual
// blocks without tracing rays or reading images again. Only valid samples are
// stored (about half of a turntable grid is unseen), so the cache is about the
// size of the 8-bit input times 9, never the size of the dense residual tensor.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "encoder/core/texel_sampler.h"

namespace wtex::encoder {

struct CachedSample {
  uint32_t texel = 0;  // y·m + x
  uint32_t grid = 0;   // grid point
  glm::vec3 diffuse{0.0f};
  glm::vec3 specular{0.0f};
  bool shadow_free = true;  // no light that is on is blocked (kSampleShadowFree)
  glm::vec3 total() const { return diffuse + specular; }
};

struct SampleCache {
  std::vector<std::vector<CachedSample>> faces;
  size_t valid_samples() const;
};

// Appends the valid samples of `s` (face s.face) to the cache slot.
void cache_face_samples(const FaceSamples& s, std::vector<CachedSample>& slot);

}  // namespace wtex::encoder
