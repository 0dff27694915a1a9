#include "encoder/core/sample_cache.h"

#include "encoder/core/residual_blocks.h"

namespace wtex::encoder {

uint64_t SampleCache::valid_samples() const {
  uint64_t n = 0;
  for (const auto& f : faces) n += f.size();
  return n;
}

Status SampleCache::visit(size_t face, const SampleVisitor& visit) const {
  for (const CachedSample& s : faces[face]) visit(s);
  return ok_status();
}

Status SampleCache::scatter(const ResidualContext& ctx, size_t face, const ChannelBlocks& blocks,
                            std::vector<uint8_t>& present) const {
  scatter_samples(ctx, face, faces[face], blocks, present);
  return ok_status();
}

void cache_face_samples(const FaceSamples& s, std::vector<CachedSample>& slot) {
  slot.clear();
  const size_t texels = static_cast<size_t>(s.m) * s.m;
  // Sized exactly: growth by doubling would leave up to half of each face's
  // slot unused, which for the whole cache is hundreds of MB.
  size_t valid = 0;
  for (size_t i = 0; i < texels * s.grid; ++i) valid += (s.flags[i] & kSampleValid) ? 1 : 0;
  slot.reserve(valid);
  for (size_t t = 0; t < texels; ++t)
    for (size_t g = 0; g < s.grid; ++g) {
      const size_t i = s.at(t, g);
      if (!(s.flags[i] & kSampleValid)) continue;
      slot.push_back({static_cast<uint32_t>(t), static_cast<uint32_t>(g), s.diffuse[i], s.specular[i],
                      (s.flags[i] & kSampleShadowFree) != 0});
    }
}

}  // namespace wtex::encoder
