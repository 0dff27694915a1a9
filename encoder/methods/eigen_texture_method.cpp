#include "encoder/methods/eigen_texture_method.h"

#include <cmath>
#include <limits>
#include <map>

#include "encoder/methods/baseline_common.h"

namespace wtex::encoder {

namespace {

// --coefficients N: the step at which the N eigen-vectors are stored, a
// quarter of an 8-bit level (linear 1.0 = 255).
constexpr float kFixedStep = 0.25f / 255.0f;

// The (step, mean factor) grid of --ratio: steps 2^i/255 for i in [-3, 7]
// (1/8 .. 128 8-bit levels), mean factors 2^j for j in [-2, 2]. Each point
// is coded once and remembered.
class StepGrid {
 public:
  static constexpr int kStepLo = -3, kStepHi = 7, kMeanLo = -2, kMeanHi = 2;
  using Key = std::pair<int, int>;  // (i, j)

  StepGrid(EigenTextureCoder& coder, const EigenSizeSearch& size, const StageContext& ctx)
      : coder_(coder), size_(size), ctx_(ctx) {}

  Result<const StepResult*> at(Key key) {
    auto it = tried_.find(key);
    if (it == tried_.end()) {
      auto r = coder_.run_to_size(std::exp2(static_cast<double>(key.first)) / 255.0,
                                  std::exp2(static_cast<double>(key.second)), size_, ctx_.report.budget_iterations);
      if (!r.ok()) return r.error();
      it = tried_.emplace(key, std::move(r.value())).first;
      ++runs_;
      ctx_.observer.report_progress("eigen-texture steps", runs_, runs_ + 1);
      if (it->second.status != StepResult::Status::Ok) why_ = it->second.note;
    }
    return &it->second;
  }

  double psnr(Key key) const {
    auto it = tried_.find(key);
    return it != tried_.end() && it->second.status == StepResult::Status::Ok ? it->second.psnr_db
                                                                            : -std::numeric_limits<double>::infinity();
  }

  // A point that lands on the budget: a too-large mean wants a coarser step
  // (and past the coarsest, a coarser mean), a budget the components cannot
  // fill a finer one. Starts at 8 levels, mean factor 1.
  Result<Key> find_feasible() {
    Key k{3, 0};
    for (int guard = 0; guard <= (kStepHi - kStepLo) + (kMeanHi - kMeanLo); ++guard) {
      auto r = at(k);
      if (!r.ok()) return r.error();
      if (r.value()->status == StepResult::Status::Ok) return k;
      Key next = k;
      if (r.value()->status == StepResult::Status::MeanTooLarge) (k.first < kStepHi ? next.first : next.second) += 1;
      else next.first -= 1;
      if (next.first < kStepLo || next.second > kMeanHi || tried_.count(next)) break;
      k = next;
    }
    return make_error(ErrorCode::NotFound, why_);
  }

  // When the finest step cannot fill the budget with every eigen-vector in
  // (data of low rank: a noise-free Oren–Nayar patch is albedo × shading,
  // rank 1 per channel), the method has nothing left to spend bytes on: that
  // file, below the target, is its encode at this budget.
  Result<std::optional<Key>> saturated() {
    const Key finest{kStepLo, 0};
    auto r = at(finest);
    if (!r.ok()) return r.error();
    if (r.value()->status != StepResult::Status::CannotFill || !r.value()->holds_everything) return std::optional<Key>{};
    EigenSizeSearch short_ok = size_;
    short_ok.accept_short = true;
    auto full = coder_.run_to_size(std::exp2(static_cast<double>(kStepLo)) / 255.0, 1.0, short_ok,
                                   ctx_.report.budget_iterations);
    if (!full.ok()) return full.error();
    if (full->status != StepResult::Status::Ok) return std::optional<Key>{};
    tried_[finest] = std::move(full.value());
    return std::optional<Key>{finest};
  }

  // PSNR taken as unimodal along one parameter: from `from`, step the
  // parameter `along` (0: step, 1: mean factor) towards the better side.
  Result<Key> walk(Key from, int along) {
    const int low = along == 0 ? kStepLo : kMeanLo, high = along == 0 ? kStepHi : kMeanHi;
    auto moved = [&](Key k, int d) { return along == 0 ? Key{k.first + d, k.second} : Key{k.first, k.second + d}; };
    auto coord = [&](Key k) { return along == 0 ? k.first : k.second; };
    for (int dir : {+1, -1}) {
      Key k = from;
      while (coord(k) + dir >= low && coord(k) + dir <= high) {
        auto r = at(moved(k, dir));
        if (!r.ok()) return r.error();
        if (!(psnr(moved(k, dir)) > psnr(k))) break;
        k = moved(k, dir);
      }
      if (k != from) return k;  // improved in this direction: the other side is worse
    }
    return from;
  }

  // The best measured PSNR over every point tried.
  StepResult take_best() {
    std::optional<StepResult> best;
    for (auto& [key, t] : tried_)
      if (t.status == StepResult::Status::Ok && (!best || t.psnr_db > best->psnr_db)) best = std::move(t);
    return std::move(*best);  // find_feasible() found at least one
  }

 private:
  EigenTextureCoder& coder_;
  EigenSizeSearch size_;
  const StageContext& ctx_;
  std::map<Key, StepResult> tried_;
  std::string why_;
  size_t runs_ = 0;
};

}  // namespace

Status EigenTextureMethod::check(const EncodeOptions& o) {
  WTEX_TRY(check_baseline_storage(o));
  if (o.budget.kind == Budget::Kind::Psnr)
    return make_error(ErrorCode::InvalidArgument, "eigen-texture takes its budget as --ratio or --coefficients "
                                                  "(eigen-vectors to keep); --psnr is not supported for it");
  return ok_status();
}

std::unique_ptr<Method> EigenTextureMethod::create(const EncodeOptions& options) {
  return std::unique_ptr<Method>(new EigenTextureMethod(options));
}

Result<FittedModel> EigenTextureMethod::fit(const StageContext& ctx) { return empty_model(ctx.session); }

Result<ContainerParts> EigenTextureMethod::code_parameters(const StageContext& ctx, const FittedModel&) {
  StageClock clock(ctx.report, "means");
  ContainerParts base;
  WTEX_TRY(baseline_base_parts(ctx.session, options_, base));
  coder_.emplace(ctx.session, base, options_.threads, ctx.observer.trace);
  WTEX_TRY(coder_->compute_means());
  return base;
}

Result<StepResult> EigenTextureMethod::search_steps(const StageContext& ctx) {
  const EigenSizeSearch size{static_cast<double>(ctx.report.raw_bytes) / options_.budget.value,
                             options_.search.size_tolerance};
  StepGrid grid(*coder_, size, ctx);
  auto start = grid.find_feasible();
  if (!start.ok()) {
    auto full = grid.saturated();
    if (!full.ok()) return full.error();
    if (!full.value())
      return impossible_budget(options_, size.target_bytes,
                               "and no quantization step from 1/8 to 128 levels meets it (" + start.error().detail() + ")");
    StepResult best = grid.take_best();
    ctx.report.budget_note = "eigen-texture holds every eigen-vector at the finest step (1/8 level) in " +
                             std::to_string(best.file->container_bytes()) + " bytes, below the target of " +
                             std::to_string(static_cast<uint64_t>(size.target_bytes)) + ": the file is smaller";
    return best;
  }
  auto at_step = grid.walk(start.value(), 0);
  if (!at_step.ok()) return at_step.error();
  auto at_mean = grid.walk(at_step.value(), 1);
  if (!at_mean.ok()) return at_mean.error();
  return grid.take_best();
}

Result<BuiltContainer> EigenTextureMethod::select_residual(const StageContext& ctx, const FittedModel&,
                                                           ContainerParts) {
  StageClock clock(ctx.report, "pca+select+quantize");
  auto best = options_.budget.kind == Budget::Kind::Coefficients
                  ? coder_->run_count(kFixedStep, static_cast<uint64_t>(std::max(0.0, options_.budget.value)),
                                      ctx.report.budget_iterations)
                  : search_steps(ctx);
  if (!best.ok()) return best.error();
  ctx.report.coefficients_kept = best->components;
  ctx.report.psnr_texel_db = best->psnr_db;
  return std::move(*best->file);
}

}  // namespace wtex::encoder
