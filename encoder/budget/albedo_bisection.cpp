#include "encoder/budget/albedo_bisection.h"

#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace wtex::encoder {

Result<ContainerParts> bisect_albedo_step(const AlbedoBisection& p, int& iterations) {
  double lo = -14, hi = 0;  // log2 of the steps 2^-14 .. 1
  std::optional<ContainerParts> best;
  double best_miss = std::numeric_limits<double>::infinity();
  for (int it = 0; it < 16; ++it) {
    // The coarsest step first (is the budget reachable at all?), then the
    // finest (is it below the budget anyway?), then halving.
    const double mid = it == 0 ? hi : it == 1 ? lo : 0.5 * (lo + hi);
    auto cand = p.code_parameters(static_cast<float>(std::exp2(mid)));
    if (!cand.ok()) return cand.error();
    const double rel = static_cast<double>(cand->fixed_bytes_without_entries) / p.target_bytes - 1.0;  // target > 0
    ++iterations;
    if (it == 0 && rel > 0)
      return make_error(ErrorCode::InvalidArgument,
                        "impossible budget: ratio " + std::to_string(p.ratio) + ":1 allows " +
                            std::to_string(static_cast<uint64_t>(p.target_bytes)) + " bytes, but the coarsest albedo " +
                            "and the fixed sections take " + std::to_string(cand->fixed_bytes_without_entries));
    if (std::fabs(rel) < best_miss) {
      best_miss = std::fabs(rel);
      best = std::move(cand.value());
    }
    if (it == 1 && rel < 0) break;  // even the finest step is below the budget
    if (best_miss <= p.size_tolerance / 2) break;
    if (it >= 2) (rel > 0 ? lo : hi) = mid;
  }
  return std::move(*best);
}

}  // namespace wtex::encoder
