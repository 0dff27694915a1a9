// How kept wavelet coefficients are quantized, and the exact threshold that
// a histogram boundary bin resolves to (sparse_selection.h, step 2).
#pragma once

#include <cmath>

#include "common/wavelet/sparse_selection.h"
#include "encoder/core/coefficient_passes.h"

namespace wtex::encoder {

struct CoefficientCoding {
  Quantization quantization = Quantization::Compact;
  double step_factor = 1.5;  // compact step = factor × selection threshold (BudgetSearchOptions)

  // A fixed multiple of the threshold, so that a kept coefficient never
  // rounds to zero for factors <= 2. A zero threshold (keep all) or an
  // infinite one (keep none) gets a step that only has to be positive.
  double step_for(double threshold) const {
    return threshold > 0 && std::isfinite(threshold) ? step_factor * threshold : 1e-7;
  }
};

enum class ThresholdRule {
  KeepCount,  // keep the boundary's count of largest magnitudes
  MaxError,   // drop while the dropped energy stays within the boundary's budget
};

// The exact threshold inside `boundary`'s bin: one pass collects that bin's
// magnitudes. 0 keeps every nonzero coefficient, +inf keeps none.
Result<double> exact_threshold(const PassContext& passes, const wavelet::BoundaryBin& boundary, ThresholdRule rule);

// Keeps |c| >= threshold and quantizes with `coding` (apply_pass).
Result<ApplyResult> apply_threshold(const PassContext& passes, double threshold, const CoefficientCoding& coding);

}  // namespace wtex::encoder
