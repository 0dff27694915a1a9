#include "encoder/methods/residual_selection.h"

#include <algorithm>
#include <optional>

#include "encoder/budget/byte_split.h"
#include "encoder/budget/coefficient_count.h"
#include "encoder/budget/psnr_search.h"
#include "encoder/core/texel_coefficients.h"

namespace wtex::encoder {

namespace {

struct Selected {
  ApplyResult applied;
  std::optional<BuiltContainer> file;  // when the budget search built the final bytes
};

Result<Selected> solve_budget(const StageContext& ctx, const ResidualJob& job, const PassContext& passes,
                              std::vector<glm::vec3>& residual_albedo, const wavelet::MagnitudeHistogram& hist,
                              ContainerParts& parts) {
  const EncodeOptions& o = *job.options;
  EncodeReport& report = ctx.report;
  const bool compact = o.storage == Storage::Compact;
  CoefficientCoding coding;
  coding.quantization = compact ? Quantization::Compact : Quantization::Int32;
  coding.step_factor = o.search.compact_step_factor;
  Selected out;
  if (o.budget.kind == Budget::Kind::Psnr) {
    const PsnrTarget target{o.budget.value, o.search.psnr_tolerance_db, report.valid_samples * 3};
    auto ap = solve_psnr(passes, hist, target, coding, report.budget_iterations, ctx.observer.trace);
    if (!ap.ok()) return ap.error();
    out.applied = std::move(ap.value());
  } else if (compact && o.budget.kind == Budget::Kind::Ratio) {
    ByteSplitProblem p;
    p.passes = &passes;
    p.residual_albedo = &residual_albedo;
    p.histogram = &hist;
    p.ratio = o.budget.value;
    p.size = {static_cast<double>(report.raw_bytes) / o.budget.value, o.search.size_tolerance, coding,
              ctx.observer.trace, ctx.observer.progress};
    p.albedo_steps = job.has_albedo ? albedo_step_candidates(o.search.albedo_step) : std::vector<float>{0.0f};
    p.first_step = first_albedo_step(p.albedo_steps);
    p.has_albedo = job.has_albedo;
    p.code_parameters = job.code_parameters;
    // `parts` were coded at --albedo-step or, without one, at the finest step.
    if (job.has_albedo && !(o.search.albedo_step > 0) && p.albedo_steps.front() == kDefaultAlbedoStep)
      p.finest_albedo_bytes = parts.albedo_bytes;
    auto split = solve_byte_split(p, report.budget_iterations);
    if (!split.ok()) return split.error();
    parts = std::move(split->fit.parts);
    out.applied = std::move(*split->fit.applied);
    out.file = std::move(split->file);
  } else {
    uint64_t keep = 0;
    if (o.budget.kind == Budget::Kind::Coefficients) {
      keep = static_cast<uint64_t>(std::max(0.0, o.budget.value));
    } else {
      auto n = paper_coefficients_for_ratio(report.raw_bytes, o.budget.value, parts.fixed_bytes_without_entries,
                                            job.fixed_sections);
      if (!n.ok()) return n.error();
      keep = n.value();
    }
    auto ap = solve_coefficient_count(passes, hist, keep, coding);
    if (!ap.ok()) return ap.error();
    out.applied = std::move(ap.value());
    report.budget_iterations = 1;
  }
  return out;
}

}  // namespace

Result<BuiltContainer> select_residual_coefficients(const StageContext& ctx, const ResidualJob& job,
                                                    ContainerParts parts) {
  const SampledSession& in = ctx.session;
  EncodeReport& report = ctx.report;
  // The residual is taken against the parameters as decoded; the byte split
  // changes this albedo for each candidate. Moved, not copied: only the
  // residual reads it from here on (12 B per texel).
  std::vector<glm::vec3> albedo = std::move(parts.decoded_albedo);
  ResidualContext rctx;
  rctx.setup = &in.setup;
  rctx.albedo = &albedo;
  rctx.lobe = parts.decoded_lobe;
  rctx.content = job.content;
  PassContext passes;
  passes.residual = &rctx;
  passes.samples = &in.samples();
  passes.transforms = job.transforms;
  passes.cluster = in.cluster;
  passes.share = in.own_faces();
  passes.threads = job.options->threads;
  // Each pass over the faces is one progress line, named by the stage it
  // serves; the budget search of select+quantize runs several, numbered.
  std::string phase = "dwt statistics";
  int pass = 0;
  passes.progress = [&](size_t d, size_t t) {
    if (d == 0) ++pass;  // ProgressCounter reports (0, total) first
    const std::string label = phase == "select+quantize" ? phase + " pass " + std::to_string(pass) : phase;
    ctx.observer.report_progress(label, d, t);
  };
  std::optional<TexelCoefficients> direct;
  std::optional<wavelet::MagnitudeHistogram> hist;
  ModelTerms terms;
  {
    StageClock clock(report, "residual+dwt statistics");
    if (TexelCoefficients::applies(in, job.transforms->section())) {
      auto built = TexelCoefficients::build(in, job.transforms->section(), job.options->threads);
      if (!built.ok()) return built.error();
      direct = std::move(built.value());
      passes.direct = &*direct;
    } else {
      // Every pass below rebuilds the residual under this one lobe.
      auto t = ModelTerms::build(rctx, in.samples(), passes.share, job.options->threads);
      if (!t.ok()) return t.error();
      terms = std::move(t.value());
      rctx.terms = &terms;
      if (ctx.observer.trace)
        ctx.observer.trace(terms.held() ? "model terms held: " + std::to_string(terms.bytes() >> 20) + " MiB"
                                        : std::string("model terms not held: evaluated in every pass"));
    }
    auto h = histogram_pass(passes);
    if (!h.ok()) return h.error();
    hist = std::move(h.value());
  }
  report.coefficients_total = hist->total_count();
  std::optional<Selected> selected;
  {
    StageClock clock(report, "select+quantize");
    phase = "select+quantize";
    pass = 0;
    auto s = solve_budget(ctx, job, passes, albedo, *hist, parts);
    if (!s.ok()) return s.error();
    selected = std::move(s.value());
  }
  const ApplyResult& applied = selected->applied;
  report.coefficients_kept = applied.stats.kept;
  report.dropped_energy = applied.stats.dropped_energy;
  report.psnr_texel_db = wavelet::psnr_db(applied.valid_squared_error, 1.0, applied.valid_values);
  if (selected->file) return std::move(*selected->file);
  WTEX_TRY(attach_coefficients(job.transforms->section(), std::move(selected->applied.blocks), parts));
  return build_container_bytes(parts);
}

}  // namespace wtex::encoder
