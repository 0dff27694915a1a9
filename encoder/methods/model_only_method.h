// --method model-only (paper §3.2): the albedo and the lobe, no residual.
// Under compact storage and --ratio the albedo step alone meets the budget.
#pragma once

#include <memory>

#include "encoder/core/method.h"

namespace wtex::encoder {

class ModelOnlyMethod final : public Method {
 public:
  static Status check(const EncodeOptions& options);
  static std::unique_ptr<Method> create(const EncodeOptions& options);

  bool fits_model() const override { return true; }
  Result<FittedModel> fit(const StageContext& ctx) override;
  Result<ContainerParts> code_parameters(const StageContext& ctx, const FittedModel& model) override;
  // Scores the coded model at every measured sample (stage "score model").
  Result<BuiltContainer> select_residual(const StageContext& ctx, const FittedModel& model,
                                         ContainerParts parts) override;

 private:
  explicit ModelOnlyMethod(const EncodeOptions& options) : options_(options) {}

  EncodeOptions options_;
};

}  // namespace wtex::encoder
