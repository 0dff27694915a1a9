// What the coefficient passes (coefficient_passes.h) gather from every
// process of a cluster (cluster.h): per-group histograms and, for an apply
// pass, each face's error sums and kept entries, in face order.
#pragma once

#include <vector>

#include "common/container/coefficients_section.h"
#include "common/wavelet/sparse_selection.h"
#include "encoder/core/cluster.h"

namespace wtex::encoder {

// Per-face sums of one apply pass, merged in face order at the end.
struct FaceErrors {
  wavelet::SelectionStats stats;
  double squared_error = 0, energy = 0;
  uint64_t values = 0;
};

// Every process's group histograms, in group order.
Result<std::vector<wavelet::MagnitudeHistogram>> gather_histograms(const Cluster& cluster,
                                                                   const std::vector<wavelet::MagnitudeHistogram>& mine);

// Fills `per_face` and `blocks` (3 per face) of every face outside `share`
// from the process that owns it.
Status gather_applied(const Cluster& cluster, const FaceShare& share, std::vector<FaceErrors>& per_face,
                      std::vector<container::CoefficientBlock>& blocks);

}  // namespace wtex::encoder
