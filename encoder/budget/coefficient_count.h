// --coefficients N, and paper storage's --ratio R (a fixed 8 bytes per kept
// coefficient, so a ratio is a count): keep the N largest magnitudes.
#pragma once

#include <cstdint>
#include <string>

#include "encoder/budget/coefficient_coding.h"

namespace wtex::encoder {

// Bytes of one paper-storage entry: uint32 index + int32 value.
inline constexpr uint64_t kPaperEntryBytes = 8;

// The count that fills raw / ratio after `fixed_bytes` (the sections other
// than the entries). "impossible budget" (InvalidArgument) naming
// `fixed_what` and the highest reachable ratio when the fixed bytes alone
// exceed the budget.
Result<uint64_t> paper_coefficients_for_ratio(uint64_t raw_bytes, double ratio, uint64_t fixed_bytes,
                                              const std::string& fixed_what);

// One selection pass: the threshold that keeps `keep` coefficients, applied.
Result<ApplyResult> solve_coefficient_count(const PassContext& passes, const wavelet::MagnitudeHistogram& histogram,
                                            uint64_t keep, const CoefficientCoding& coding);

}  // namespace wtex::encoder
