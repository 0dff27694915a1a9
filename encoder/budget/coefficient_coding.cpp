#include "encoder/budget/coefficient_coding.h"

#include <limits>

namespace wtex::encoder {

Result<double> exact_threshold(const PassContext& passes, const wavelet::BoundaryBin& boundary, ThresholdRule rule) {
  if (boundary.bin < 0) return boundary.keep_all ? 0.0 : std::numeric_limits<double>::infinity();
  auto bin = collect_bin_pass(passes, boundary.bin);
  if (!bin.ok()) return bin.error();
  return rule == ThresholdRule::MaxError ? wavelet::threshold_for_max_error(boundary, std::move(bin.value()))
                                         : wavelet::threshold_for_keep_count(boundary, std::move(bin.value()));
}

Result<ApplyResult> apply_threshold(const PassContext& passes, double threshold, const CoefficientCoding& coding) {
  return apply_pass(passes, threshold, coding.quantization, coding.step_for(threshold));
}

}  // namespace wtex::encoder
