// --method image-based (paper §3.3): the same n-D wavelet and budget as
// wavelet-texture, on the filled input itself, with no reflection model.
#pragma once

#include <memory>
#include <optional>

#include "encoder/core/block_transform.h"
#include "encoder/core/method.h"

namespace wtex::encoder {

class ImageBasedMethod final : public Method {
 public:
  static Status check(const EncodeOptions& options);
  static std::unique_ptr<Method> create(const EncodeOptions& options);

  bool fits_model() const override { return false; }
  Result<FittedModel> fit(const StageContext& ctx) override;
  Result<ContainerParts> code_parameters(const StageContext& ctx, const FittedModel& model) override;
  Result<BuiltContainer> select_residual(const StageContext& ctx, const FittedModel& model,
                                         ContainerParts parts) override;

 private:
  explicit ImageBasedMethod(const EncodeOptions& options) : options_(options) {}

  EncodeOptions options_;
  std::optional<PatchTransforms> transform_;
};

}  // namespace wtex::encoder
