// Where the encoder's stages read the measured samples of each face from:
// the in-memory cache of an image session (sample_cache.h), or the tensor
// file of a texel session, streamed (texel_stream.h). The fits, the block
// builder, the scores and the baselines see only this interface.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "common/core/result.h"

namespace wtex::encoder {

struct ResidualContext;

struct CachedSample {
  uint32_t texel = 0;  // y·m + x
  uint32_t grid = 0;   // grid point
  glm::vec3 diffuse{0.0f};
  glm::vec3 specular{0.0f};
  bool shadow_free = true;  // no light that is on is blocked (kSampleShadowFree)
  glm::vec3 total() const { return diffuse + specular; }
};

using SampleVisitor = std::function<void(const CachedSample&)>;

// The colour-channel blocks a scatter fills: a null entry is skipped.
using ChannelBlocks = std::array<std::vector<float>*, 3>;

class SampleStore {
 public:
  virtual ~SampleStore() = default;
  virtual size_t face_count() const = 0;
  // False for a face no grid point measured (flagged in the atlas).
  virtual bool face_observed(size_t face) const = 0;
  virtual uint64_t valid_samples() const = 0;
  // Calls `visit` for every valid sample of `face`, in a fixed order.
  virtual Status visit(size_t face, const SampleVisitor& visit) const = 0;
  // Writes each valid sample's value (BlockContent::Input) or value − model
  // (Residual) into the selected channel blocks at [x][y][grid] and marks it
  // in `present`; the blocks and the mask arrive sized and zeroed.
  virtual Status scatter(const ResidualContext& ctx, size_t face, const ChannelBlocks& blocks,
                         std::vector<uint8_t>& present) const = 0;
  // True when visiting a face reads it from a file: callers then build one
  // colour channel per visit and parallelize inside the face.
  virtual bool streams() const { return false; }
  // False for a store that keeps its samples in a file (the disk store).
  virtual bool in_memory() const { return true; }
};

}  // namespace wtex::encoder
