// The coefficient passes of a texel session without re-reading its tensor.
// Every texel of the patch shares one point and normal (texel_session.h),
// so the model is an outer product per colour channel,
//   M(x, y, g) = K_d(x, y) · S(g) + K_s · P(g),
// with S the diffuse shading and P the unit lobe at grid point g. The
// separable transform is a tensor product of the patch's 2-D transform T2
// and the sampling axes' transforms Ts, so
//   T(input − M) = T(input) − T2(K_d) ⊗ Ts(S) − T2(K_s) ⊗ Ts(P).
// The input's transform is computed once, one channel at a time from the
// streamed tensor; each pass then derives the residual's coefficients from
// it in O(coefficients), for any albedo and lobe (the byte split's many
// candidates). It applies when every sample is measured (no masked sample,
// so no fill) and no axis is padded (then the transform is orthonormal on
// the samples themselves and a pass's error follows from Parseval).
#pragma once

#include <array>

#include "common/core/result.h"
#include "common/tensor/tensor.h"
#include "encoder/core/block_transform.h"
#include "encoder/core/residual_blocks.h"
#include "encoder/core/session_sampling.h"

namespace wtex::encoder {

class TexelCoefficients {
 public:
  // Whether the session and the transform allow it (see above).
  static bool applies(const SampledSession& session, const BlockTransform& transform);
  // Transforms the input, channel by channel (three blocks held: for the
  // paper's 32×16×32×16 grid of 16×16 texels, 805 MB).
  static Result<TexelCoefficients> build(const SampledSession& session, const BlockTransform& transform, int threads);

  // The coefficients of channel c of the block the context describes: the
  // input's (BlockContent::Input) or the residual's against ctx's albedo and lobe.
  Result<Tensor<float>> coefficients(uint32_t channel, const ResidualContext& ctx) const;

 private:
  const SampledSession* session_ = nullptr;
  const BlockTransform* transform_ = nullptr;
  int threads_ = 0;
  std::array<Tensor<float>, 3> input_;
};

}  // namespace wtex::encoder
