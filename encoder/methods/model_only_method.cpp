#include "encoder/methods/model_only_method.h"

#include "common/wavelet/sparse_selection.h"
#include "encoder/budget/albedo_bisection.h"
#include "encoder/core/residual_blocks.h"

namespace wtex::encoder {

Status ModelOnlyMethod::check(const EncodeOptions& o) {
  // The model has no residual whose size a PSNR or a coefficient count
  // could set; only the compact albedo step has a size to choose.
  if (o.budget.kind != Budget::Kind::Ratio)
    return make_error(ErrorCode::InvalidArgument,
                      "model-only stores no coefficients: --psnr and --coefficients do not apply (with compact "
                      "storage --ratio sets the albedo step; paper storage has one size)");
  return ok_status();
}

std::unique_ptr<Method> ModelOnlyMethod::create(const EncodeOptions& options) {
  return std::unique_ptr<Method>(new ModelOnlyMethod(options));
}

Result<FittedModel> ModelOnlyMethod::fit(const StageContext& ctx) {
  StageClock clock(ctx.report, "fit");
  return fit_reflection_model(ctx.session, options_.fit, options_.threads, ctx.report, ctx.observer.progress);
}

Result<ContainerParts> ModelOnlyMethod::code_parameters(const StageContext& ctx, const FittedModel& model) {
  StageClock clock(ctx.report, "code parameters");
  const ProgressStep step(ctx.observer, "code parameters");
  const ParameterCoder coder(ctx.session, options_, true, nullptr);
  const bool size_by_step =
      options_.storage == Storage::Compact && options_.budget.kind == Budget::Kind::Ratio && !(options_.search.albedo_step > 0);
  if (!size_by_step) return coder.code(model, options_.search.albedo_step);
  AlbedoBisection p;
  p.target_bytes = static_cast<double>(ctx.report.raw_bytes) / options_.budget.value;
  p.ratio = options_.budget.value;
  p.size_tolerance = options_.search.size_tolerance;
  p.code_parameters = [&](float step) { return coder.code(model, step); };
  return bisect_albedo_step(p, ctx.report.budget_iterations);
}

Result<BuiltContainer> ModelOnlyMethod::select_residual(const StageContext& ctx, const FittedModel&,
                                                        ContainerParts parts) {
  StageClock clock(ctx.report, "score model");
  // The error is the residual energy at the measured samples, against the
  // model as decoded.
  ResidualContext rctx;
  rctx.setup = &ctx.session.setup;
  rctx.albedo = &parts.decoded_albedo;
  rctx.lobe = parts.decoded_lobe;
  double err = 0;
  uint64_t n = 0;
  ObservationGeometry geo;
  const SampleStore& samples = ctx.session.samples();
  for (size_t f = 0; f < samples.face_count(); ++f)
    WTEX_TRY(samples.visit(f, [&](const CachedSample& s) {
      const glm::vec3 d = s.total() - model_at(rctx, f, s, geo);
      err += glm::dot(glm::dvec3(d), glm::dvec3(d));
      n += 3;
    }));
  ctx.report.psnr_texel_db = wavelet::psnr_db(err, 1.0, n);
  return build_container_bytes(parts);
}

}  // namespace wtex::encoder
