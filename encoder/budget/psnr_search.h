// --psnr D: the threshold whose texel-space PSNR over the measured samples
// lands in [D, D + tolerance] (docs/encoder.md, "Budgets").
#pragma once

#include <cstdint>

#include "encoder/budget/coefficient_coding.h"
#include "encoder/core/encode_report.h"

namespace wtex::encoder {

struct PsnrTarget {
  double db = 0;              // D
  double tolerance_db = 0.3;  // the band's width above D
  uint64_t valid_values = 0;  // measured samples × 3 channels
};

// The transform is orthonormal, so the dropped energy is the squared error
// over the whole tensor; only a share of it lands on measured samples (the
// rest on filled ones). The error budget is rescaled by the measured share
// until the PSNR over the measured samples is in the band (2–4 passes in
// practice; at most 12). When the model alone already beats D, nothing is
// kept. `iterations` receives the passes run; `trace` gets one line each.
Result<ApplyResult> solve_psnr(const PassContext& passes, const wavelet::MagnitudeHistogram& histogram,
                               const PsnrTarget& target, const CoefficientCoding& coding, int& iterations,
                               const TraceFn& trace = {});

}  // namespace wtex::encoder
