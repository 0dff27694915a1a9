#include "encoder/budget/coefficient_count.h"

namespace wtex::encoder {

Result<uint64_t> paper_coefficients_for_ratio(uint64_t raw_bytes, double ratio, uint64_t fixed_bytes,
                                              const std::string& fixed_what) {
  const double target_bytes = static_cast<double>(raw_bytes) / ratio;  // ratio > 0 (validate())
  const double fixed = static_cast<double>(fixed_bytes);
  if (target_bytes < fixed)
    return make_error(ErrorCode::InvalidArgument,
                      "impossible budget: ratio " + std::to_string(ratio) + ":1 allows " +
                          std::to_string(static_cast<uint64_t>(target_bytes)) + " bytes, but the " + fixed_what +
                          " alone take " + std::to_string(fixed_bytes) + " bytes (highest reachable ratio " +
                          std::to_string(static_cast<double>(raw_bytes) / fixed) + ":1)");  // fixed > target >= 0
  return static_cast<uint64_t>((target_bytes - fixed) / static_cast<double>(kPaperEntryBytes));
}

Result<ApplyResult> solve_coefficient_count(const PassContext& passes, const wavelet::MagnitudeHistogram& histogram,
                                            uint64_t keep, const CoefficientCoding& coding) {
  auto threshold = exact_threshold(passes, wavelet::boundary_for_keep_count(histogram, keep), ThresholdRule::KeepCount);
  if (!threshold.ok()) return threshold.error();
  return apply_threshold(passes, threshold.value(), coding);
}

}  // namespace wtex::encoder
