#include "encoder/methods/wavelet_texture_method.h"

#include "encoder/methods/residual_selection.h"

namespace wtex::encoder {

Status WaveletTextureMethod::check(const EncodeOptions&) { return ok_status(); }

std::unique_ptr<Method> WaveletTextureMethod::create(const EncodeOptions& options) {
  return std::unique_ptr<Method>(new WaveletTextureMethod(options));
}

Result<FittedModel> WaveletTextureMethod::fit(const StageContext& ctx) {
  StageClock clock(ctx.report, "fit");
  return fit_reflection_model(ctx.session, options_.fit, options_.threads, ctx.report, ctx.observer.progress);
}

Result<ContainerParts> WaveletTextureMethod::code_parameters(const StageContext& ctx, const FittedModel& model) {
  auto t = PatchTransforms::make(ctx.session.geometry.atlas, ctx.session.grid, options_.transform);
  if (!t.ok()) return t.error();
  transform_ = std::move(t.value());
  StageClock clock(ctx.report, "code parameters");
  const ProgressStep step(ctx.observer, "code parameters");
  coder_.emplace(ctx.session, options_, true, &transform_->section());
  return coder_->code(model, options_.search.albedo_step);
}

Result<BuiltContainer> WaveletTextureMethod::select_residual(const StageContext& ctx, const FittedModel& model,
                                                             ContainerParts parts) {
  ResidualJob job;
  job.options = &options_;
  job.transforms = &*transform_;
  job.content = BlockContent::Residual;
  job.has_albedo = true;
  job.fixed_sections = "reflection parameters and block table";
  // The byte split re-codes the model as fitted, not as already coded.
  job.code_parameters = [this, &model](float step) { return coder_->code(model, step); };
  return select_residual_coefficients(ctx, job, std::move(parts));
}

}  // namespace wtex::encoder
