// --method eigen-texture: the per-triangle PCA baseline (eigen_texture_coder.h).
// --ratio: a global greedy choice of eigen-vectors by energy gained per
// estimated byte fills raw / R (measured on the real file, corrected until
// within the size tolerance) for each (step Δ, mean factor f) of a short
// walk; the best measured PSNR wins. --coefficients N keeps the N
// first-ranked eigen-vectors at Δ = 0.25/255.
#pragma once

#include <memory>
#include <optional>

#include "encoder/core/method.h"
#include "encoder/methods/eigen_texture_coder.h"

namespace wtex::encoder {

class EigenTextureMethod final : public Method {
 public:
  static Status check(const EncodeOptions& options);
  static std::unique_ptr<Method> create(const EncodeOptions& options);

  bool fits_model() const override { return false; }
  Result<FittedModel> fit(const StageContext& ctx) override;
  // Stage "means": the metadata, mesh and atlas, and every face's mean.
  Result<ContainerParts> code_parameters(const StageContext& ctx, const FittedModel& model) override;
  // Stage "pca+select+quantize".
  Result<BuiltContainer> select_residual(const StageContext& ctx, const FittedModel& model,
                                         ContainerParts parts) override;

 private:
  explicit EigenTextureMethod(const EncodeOptions& options) : options_(options) {}
  Result<StepResult> search_steps(const StageContext& ctx);

  EncodeOptions options_;
  std::optional<EigenTextureCoder> coder_;
};

}  // namespace wtex::encoder
