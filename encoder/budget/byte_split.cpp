#include "encoder/budget/byte_split.h"

#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace wtex::encoder {

namespace {

// Where one albedo step's search landed: its measured PSNR at its bytes, or
// (outranked, or no fit: −inf) a PSNR already at the target's bytes.
struct Landing {
  double psnr_db = 0;
  double coef_bytes = 0;  // 0: psnr_db is already at the target's bytes
  double room = 0;        // the target's bytes less this step's fixed part
};

// The walk's state: where each step tried landed, the best fit so far and
// why the others failed. Steps are compared by their PSNR moved along one
// measured slope to the target's bytes (psnr_at_target).
class StepWalk {
 public:
  StepWalk(const ByteSplitProblem& p, int& iterations)
      : p_(p), iterations_(iterations), landed_(p.albedo_steps.size()) {}

  Status try_step(size_t i) {
    if (landed_[i]) return ok_status();
    auto cand = p_.code_parameters(p_.albedo_steps[i]);
    if (!cand.ok()) return cand.error();
    if (static_cast<double>(cand->fixed_bytes_without_entries) >= p_.size.target_bytes) {
      landed_[i] = Landing{-std::numeric_limits<double>::infinity()};
      why_none_ = std::string(p_.has_albedo ? "the coded albedo" : "the fixed sections") + " alone takes " +
                  std::to_string(cand->fixed_bytes_without_entries) + " bytes";
      return ok_status();
    }
    // The residual is taken against this candidate's decoded albedo.
    *p_.residual_albedo = cand->decoded_albedo;
    // The histogram of the first albedo step only seeds the size search,
    // which measures and corrects: no new pass per step.
    // A step after the first has the best fit so far to beat, at the
    // target's bytes: when it is clearly estimated to lose, its search
    // stops after one build.
    std::optional<SizeRival> rival;
    if (best_step_ && slope_ > 0) rival = SizeRival{score(*best_step_), p_.size.target_bytes, slope_};
    auto f = fit_to_size(*p_.passes, *p_.histogram, std::move(cand.value()), p_.size, iterations_,
                         &bytes_per_coefficient_, &calibration_, rival ? &*rival : nullptr);
    if (!f.ok()) {
      // A step that cannot meet the size is just not a candidate.
      if (f.error().code() != ErrorCode::LimitExceeded) return f.error();
      landed_[i] = Landing{-std::numeric_limits<double>::infinity()};
      why_none_ = f.error().message();
      return ok_status();
    }
    // One slope for the whole walk, the first measured: the scores of steps
    // already tried stay comparable with the next ones.
    if (!(slope_ > 0) && f->psnr_per_log_bytes > 0) slope_ = f->psnr_per_log_bytes;
    if (f->outranked) {
      landed_[i] = Landing{f->psnr_db};  // the estimate at the rival's (the target's) bytes
      return ok_status();
    }
    const double fixed = static_cast<double>(f->parts.fixed_bytes_without_entries);
    landed_[i] = Landing{f->psnr_db, static_cast<double>(f->container_bytes) - fixed, p_.size.target_bytes - fixed};
    if (!best_step_ || score(i) > score(*best_step_)) {
      best_ = std::move(f.value());
      best_step_ = i;
    }
    return ok_status();
  }

  double score(const Landing& l) const {
    if (!(l.coef_bytes > 0)) return l.psnr_db;
    return psnr_at_target(l.psnr_db, l.coef_bytes, l.room, slope_);
  }
  double score(size_t i) const { return score(*landed_[i]); }

  // Steps from `at` towards the better neighbour while the PSNR improves;
  // when going up improved, going down is not tried.
  Status walk_from(size_t at) {
    WTEX_TRY(try_step(at));
    const size_t n = landed_.size();
    for (int dir : {+1, -1}) {
      size_t i = at;
      while (dir > 0 ? i + 1 < n : i > 0) {
        const size_t next = dir > 0 ? i + 1 : i - 1;
        WTEX_TRY(try_step(next));
        if (!(score(next) > score(i))) break;
        i = next;
      }
      if (dir > 0 && at + 1 < n && score(at + 1) > score(at)) break;
    }
    return ok_status();
  }

  bool found() const { return best_.applied.has_value(); }
  double slope() const { return slope_; }
  CompactFit take_best() { return std::move(best_); }
  const std::string& why_none() const { return why_none_; }
  SizeSearchCalibration& calibration() { return calibration_; }

 private:
  const ByteSplitProblem& p_;
  int& iterations_;
  std::vector<std::optional<Landing>> landed_;
  CompactFit best_;
  std::optional<size_t> best_step_;  // where best_ landed: landed_[*best_step_]
  double slope_ = 0;  // the first measured dPSNR / d ln(coefficient bytes); 0 until one
  std::string why_none_;
  double bytes_per_coefficient_ = 0;   // measured by one albedo step, seeds the next
  SizeSearchCalibration calibration_;  // fast-level size search (size_fit.h)
};

}  // namespace

// When even the finest albedo takes a negligible share of the budget, a
// coarser one cannot buy the residual anything measurable: the finest step
// is the split, and the walk (several full size searches) is skipped. A
// texel session's one patch is such a case.
constexpr double kNegligibleAlbedoShare = 0.01;

Result<std::optional<size_t>> negligible_albedo_step(const ByteSplitProblem& p) {
  if (!p.has_albedo || p.albedo_steps.size() < 2) return std::optional<size_t>();
  uint64_t albedo_bytes = p.finest_albedo_bytes;
  if (albedo_bytes == 0) {
    auto finest = p.code_parameters(p.albedo_steps.front());
    if (!finest.ok()) return finest.error();
    albedo_bytes = finest->albedo_bytes;
  }
  if (static_cast<double>(albedo_bytes) > kNegligibleAlbedoShare * p.size.target_bytes)
    return std::optional<size_t>();
  return std::optional<size_t>(0);
}

Result<ByteSplit> solve_byte_split(const ByteSplitProblem& p, int& iterations) {
  auto negligible = negligible_albedo_step(p);
  if (!negligible.ok()) return negligible.error();
  StepWalk walk(p, iterations);
  if (negligible.value()) WTEX_TRY(walk.try_step(*negligible.value()));
  else WTEX_TRY(walk.walk_from(p.first_step));
  if (!walk.found())
    return make_error(ErrorCode::InvalidArgument,
                      "impossible budget: ratio " + std::to_string(p.ratio) + ":1 allows " +
                          std::to_string(static_cast<uint64_t>(p.size.target_bytes)) + " bytes, and no " +
                          (p.has_albedo ? "albedo step" : "coefficient count") + " fits (" + walk.why_none() + ")");
  const double slope = walk.slope();
  CompactFit best = walk.take_best();
  // The winner at the file's zstd level; its bytes are what gets written. A
  // re-search there needs the winner's residual.
  *p.residual_albedo = best.parts.decoded_albedo;
  ByteSplit split;
  auto done = finish_at_file_level(*p.passes, *p.histogram, std::move(best), p.size, iterations, walk.calibration(),
                                   split.file);
  if (!done.ok()) return done.error();
  split.fit = std::move(done.value());
  split.psnr_per_log_bytes = slope;
  *p.residual_albedo = split.fit.parts.decoded_albedo;
  return split;
}

double psnr_at_target(double psnr_db, double coef_bytes, double room, double psnr_per_log_bytes) {
  if (!(psnr_per_log_bytes > 0) || !(room > 0) || !(coef_bytes > 0)) return psnr_db;  // nothing to move along
  return psnr_db + psnr_per_log_bytes * std::log(room / coef_bytes);                  // both > 0
}

std::vector<float> albedo_step_candidates(float fixed_step) {
  if (fixed_step > 0) return {fixed_step};
  std::vector<float> steps;
  // Up to about 2 (512/255): at a tight budget a noisy albedo (interreflection,
  // Monte Carlo noise) still took more than the whole file at 128/255, where
  // model-only's bisection (steps up to 1) fitted.
  for (float s : {1.f, 2.f, 4.f, 8.f, 16.f, 32.f, 64.f, 128.f, 256.f, 512.f}) steps.push_back(s / 255.0f);
  return steps;
}

}  // namespace wtex::encoder
