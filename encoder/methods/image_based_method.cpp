#include "encoder/methods/image_based_method.h"

#include "encoder/methods/residual_selection.h"

namespace wtex::encoder {

Status ImageBasedMethod::check(const EncodeOptions&) { return ok_status(); }

std::unique_ptr<Method> ImageBasedMethod::create(const EncodeOptions& options) {
  return std::unique_ptr<Method>(new ImageBasedMethod(options));
}

Result<FittedModel> ImageBasedMethod::fit(const StageContext& ctx) { return empty_model(ctx.session); }

Result<ContainerParts> ImageBasedMethod::code_parameters(const StageContext& ctx, const FittedModel& model) {
  auto t = PatchTransforms::make(ctx.session.geometry.atlas, ctx.session.grid, options_.transform);
  if (!t.ok()) return t.error();
  transform_ = std::move(t.value());
  StageClock clock(ctx.report, "code parameters");
  const ProgressStep step(ctx.observer, "code parameters");
  return ParameterCoder(ctx.session, options_, false, &transform_->section()).code(model, options_.search.albedo_step);
}

Result<BuiltContainer> ImageBasedMethod::select_residual(const StageContext& ctx, const FittedModel&,
                                                         ContainerParts parts) {
  ResidualJob job;
  job.options = &options_;
  job.transforms = &*transform_;
  job.content = BlockContent::Input;
  job.has_albedo = false;
  job.fixed_sections = "block table";
  // Nothing to re-code: the one candidate of the byte split is these parts.
  job.code_parameters = [coded = parts](float) -> Result<ContainerParts> { return coded; };
  return select_residual_coefficients(ctx, job, std::move(parts));
}

}  // namespace wtex::encoder
