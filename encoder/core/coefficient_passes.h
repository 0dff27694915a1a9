// The passes over all faces that turn cached samples into selected wavelet
// coefficients. Each pass rebuilds a face's blocks from the sample cache and
// transforms them, so only one face's blocks per thread exist at a time; the
// global budget is a reduce over per-block statistics (sparse_selection.h),
// which is also how a sharded encode would combine machines.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "common/container/coefficients_section.h"
#include "common/wavelet/sparse_selection.h"
#include "encoder/core/block_transform.h"
#include "encoder/core/cluster.h"
#include "encoder/core/residual_blocks.h"

namespace wtex::encoder {

class TexelCoefficients;  // texel_coefficients.h

struct PassContext {
  const ResidualContext* residual = nullptr;
  const SampleStore* samples = nullptr;
  // When set (a texel session it applies to), the passes take each channel's
  // coefficients from it instead of building and transforming the blocks,
  // and the apply pass's error follows from Parseval.
  const TexelCoefficients* direct = nullptr;
  const PatchTransforms* transforms = nullptr;  // one per patch side
  // With several processes (cluster.h): each passes over its share of the
  // faces and the per-face results are gathered to every process.
  const Cluster* cluster = nullptr;
  FaceShare share;
  int threads = 0;
  std::function<void(size_t done, size_t total)> progress;  // from any thread, one call at a time
};

// Pass 1: magnitude histogram of every coefficient of every block.
Result<wavelet::MagnitudeHistogram> histogram_pass(const PassContext& ctx);
// Pass 2: the magnitudes that fall into one histogram bin.
Result<std::vector<double>> collect_bin_pass(const PassContext& ctx, int bin);

enum class Quantization {
  Float32,  // values kept as they are
  Int32,    // the paper's 4-byte integers with a per-block scale
  Compact,  // integers of one uniform step (EntryEncoding::Compact); zeros dropped
};

struct ApplyResult {
  std::vector<container::CoefficientBlock> blocks;  // 3 per face, face-major
  wavelet::SelectionStats stats;                    // over the whole (padded) tensor
  double valid_squared_error = 0;                   // over measured samples only, after quantization
  uint64_t valid_values = 0;                        // measured samples × 3 channels
  double valid_energy = 0;                          // Σ block² over measured samples
};

// Pass 3: keeps |c| >= threshold (c != 0), quantizes, and measures the exact
// error at the measured samples by inverse-transforming what was kept.
// `step` is the Compact quantization step (> 0); the other modes ignore it.
Result<ApplyResult> apply_pass(const PassContext& ctx, double threshold, Quantization q, double step = 0);

}  // namespace wtex::encoder
