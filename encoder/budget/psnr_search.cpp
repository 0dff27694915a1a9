#include "encoder/budget/psnr_search.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

namespace wtex::encoder {

namespace {

std::string trace_line(int it, double budget, double threshold, const ApplyResult& a, double psnr) {
  char line[256];
  std::snprintf(line, sizeof line,
                "psnr search %d: budget %.6g threshold %.6g kept %llu psnr %.3f dB dropped %.6g measured %.6g", it,
                budget, threshold, static_cast<unsigned long long>(a.stats.kept), psnr, a.stats.dropped_energy,
                a.valid_squared_error);
  return line;
}

}  // namespace

Result<ApplyResult> solve_psnr(const PassContext& passes, const wavelet::MagnitudeHistogram& histogram,
                               const PsnrTarget& target, const CoefficientCoding& coding, int& iterations,
                               const TraceFn& trace) {
  double budget = wavelet::squared_error_for_psnr(target.db, 1.0, target.valid_values);
  // Aim at the middle of the tolerance band.
  const double aim = wavelet::squared_error_for_psnr(target.db + 0.5 * target.tolerance_db, 1.0, target.valid_values);
  double lo = 0, hi = std::numeric_limits<double>::infinity();  // budgets known too small / too large
  std::optional<ApplyResult> applied;
  for (int it = 0; it < 12; ++it) {
    iterations = it + 1;
    auto threshold =
        exact_threshold(passes, wavelet::boundary_for_max_error(histogram, budget), ThresholdRule::MaxError);
    if (!threshold.ok()) return threshold.error();
    auto ap = apply_threshold(passes, threshold.value(), coding);
    if (!ap.ok()) return ap.error();
    const double psnr = wavelet::psnr_db(ap->valid_squared_error, 1.0, ap->valid_values);
    applied = std::move(ap.value());
    if (trace) trace(trace_line(it, budget, threshold.value(), *applied, psnr));
    if (psnr >= target.db && psnr <= target.db + target.tolerance_db) break;
    // The model alone already beats the target: nothing left to drop.
    if (psnr > target.db && applied->stats.kept == 0) break;
    if (psnr < target.db) hi = budget;
    else lo = budget;
    // Share of the dropped energy that lands on measured samples.
    const double dropped = applied->stats.dropped_energy;
    const double share = dropped > 0 ? applied->valid_squared_error / dropped : 1.0;
    double next = share > 0 ? aim / share : budget * 2;  // share = 0: nothing measured was lost yet
    if (!(next > lo && next < hi)) next = std::isfinite(hi) ? 0.5 * (lo + hi) : budget * 4;
    budget = next;
  }
  return std::move(*applied);
}

}  // namespace wtex::encoder
