// --method jpeg2000: every sampling grid point's texel atlas (the filled raw
// input, unused half-patches mirrored) as one OpenJPEG codestream, 3
// components of 12-bit samples, irreversible 9/7 wavelet with the colour
// transform. Rate control: OpenJPEG's rate (tcp_rates) and byte cap
// (max_cs_size) at an equal share of the budget per view, then the share is
// corrected on the measured file until it is within the size tolerance.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "common/baselines/jpeg2000_codec.h"
#include "encoder/core/method.h"

namespace wtex::encoder {

// The atlas of every view, planar 12-bit samples.
struct ViewAtlases {
  uint32_t width = 0, height = 0;
  float scale = 0;  // linear value = sample × scale
  std::vector<baselines::J2kImage> views;
};

class Jpeg2000Method final : public Method {
 public:
  static Status check(const EncodeOptions& options);
  static std::unique_ptr<Method> create(const EncodeOptions& options);

  bool fits_model() const override { return false; }
  Result<FittedModel> fit(const StageContext& ctx) override;
  // Stage "view atlases": metadata, mesh, atlas and every view's texel atlas.
  Result<ContainerParts> code_parameters(const StageContext& ctx, const FittedModel& model) override;
  // Stages "openjpeg rate search" and "decode+score".
  Result<BuiltContainer> select_residual(const StageContext& ctx, const FittedModel& model,
                                         ContainerParts parts) override;

 private:
  explicit Jpeg2000Method(const EncodeOptions& options) : options_(options) {}
  Result<BuiltContainer> search_rate(const StageContext& ctx, ContainerParts& parts);
  Result<std::vector<std::vector<uint8_t>>> encode_views(uint64_t cap_bytes) const;

  EncodeOptions options_;
  ViewAtlases atlases_;
};

}  // namespace wtex::encoder
