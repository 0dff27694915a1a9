#include "encoder/core/model_terms.h"

#include "common/core/parallel.h"
#include "encoder/core/residual_blocks.h"
#include "encoder/core/sample_store.h"

namespace wtex::encoder {

Result<ModelTerms> ModelTerms::build(const ResidualContext& ctx, const SampleStore& samples, FaceShare share,
                                     int threads) {
  ModelTerms out;
  if (ctx.content != BlockContent::Residual || !samples.in_memory() || samples.streams()) return out;
  // The share's samples: the stores count only all faces, so count here.
  uint64_t count = 0;
  std::vector<uint64_t> per_face(share.count(), 0);
  for (size_t f = share.first; f < share.last; ++f) {
    WTEX_TRY(samples.visit(f, [&](const CachedSample&) { ++per_face[f - share.first]; }));
    count += per_face[f - share.first];
  }
  const uint64_t bytes = count * sizeof(SampleTerms);
  if (count == 0 || bytes > kModelTermsMaxBytes) return out;
  out.faces_.resize(samples.face_count());
  WTEX_TRY(parallel_for_status(
      share.count(),
      [&](size_t begin, size_t end) -> Status {
        ObservationGeometry geo;
        for (size_t f = share.first + begin; f < share.first + end; ++f) {
          std::vector<SampleTerms>& slot = out.faces_[f];
          slot.reserve(per_face[f - share.first]);
          WTEX_TRY(samples.visit(f, [&](const CachedSample& s) { slot.push_back(sample_terms_at(ctx, f, s, geo)); }));
        }
        return ok_status();
      },
      threads));
  out.bytes_ = bytes;
  return out;
}

}  // namespace wtex::encoder
