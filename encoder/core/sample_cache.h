// The valid samples of every face of an image session, kept after sampling
// so that the later passes (statistics, selection, writing) rebuild each
// face's residual blocks without tracing rays or reading images again. Only
// valid samples are stored (about half of a turntable grid is unseen), so the
// cache is about the size of the 8-bit input times 9, never the size of the
// dense residual tensor.
#pragma once

#include <cstdint>
#include <vector>

#include "encoder/core/sample_store.h"
#include "encoder/core/texel_sampler.h"

namespace wtex::encoder {

class SampleCache final : public SampleStore {
 public:
  std::vector<std::vector<CachedSample>> faces;

  size_t face_count() const override { return faces.size(); }
  bool face_observed(size_t face) const override { return !faces[face].empty(); }
  uint64_t valid_samples() const override;
  Status visit(size_t face, const SampleVisitor& visit) const override;
  Status scatter(const ResidualContext& ctx, size_t face, const ChannelBlocks& blocks,
                 std::vector<uint8_t>& present) const override;
};

// Appends the valid samples of `s` (face s.face) to the cache slot.
void cache_face_samples(const FaceSamples& s, std::vector<CachedSample>& slot);

}  // namespace wtex::encoder
