// --method wavelet-texture (the paper's method): per-texel Lambert albedo and
// a global lobe, and the residual (input − model, eq. 1) of every patch as
// sparse n-D wavelet coefficients under the global budget.
#pragma once

#include <memory>
#include <optional>

#include "encoder/core/block_transform.h"
#include "encoder/core/method.h"

namespace wtex::encoder {

class WaveletTextureMethod final : public Method {
 public:
  static Status check(const EncodeOptions& options);
  static std::unique_ptr<Method> create(const EncodeOptions& options);

  bool fits_model() const override { return true; }
  Result<FittedModel> fit(const StageContext& ctx) override;
  Result<ContainerParts> code_parameters(const StageContext& ctx, const FittedModel& model) override;
  Result<BuiltContainer> select_residual(const StageContext& ctx, const FittedModel& model,
                                         ContainerParts parts) override;

 private:
  explicit WaveletTextureMethod(const EncodeOptions& options) : options_(options) {}

  EncodeOptions options_;
  std::optional<PatchTransforms> transform_;
  std::optional<ParameterCoder> coder_;
};

}  // namespace wtex::encoder
