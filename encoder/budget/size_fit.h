// Compact storage under a byte budget (--ratio): the residual threshold that
// makes the serialized container land on raw / R. zstd sizes are not
// predictable, so the size is measured on the real file bytes and the
// request corrected until it is within the tolerance.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "common/wavelet/sparse_selection.h"
#include "encoder/budget/coefficient_coding.h"
#include "encoder/core/coefficient_passes.h"
#include "encoder/core/container_assembly.h"
#include "encoder/core/encode_report.h"

namespace wtex::encoder {

struct CompactFit {
  ContainerParts parts;                // with the chosen coefficients attached
  std::optional<ApplyResult> applied;  // empty until a fit succeeded; its blocks are in `parts`
  double psnr_db = 0;                  // measured after quantization (estimated when `outranked`)
  uint64_t container_bytes = 0;        // serialized, mesh excluded (at the zstd level of `parts`)
  // dPSNR / d ln(coefficient bytes) between the search's last two builds; 0
  // when it built once (or the PSNR did not grow with the bytes).
  double psnr_per_log_bytes = 0;
  // The search stopped early because a rival (SizeRival) was estimated to be
  // better: no fit, `psnr_db` is the estimate at the rival's bytes.
  bool outranked = false;
  // The winning build's bytes, kept when they are already the file's: a
  // context-coded section does not depend on the zstd level, so the file
  // level would build the same bytes again (finish_at_file_level).
  std::optional<BuiltContainer> built;
};

// A fit already made at another albedo step, which a new search has to beat.
// After each build outside the tolerance the search estimates its PSNR at
// the rival's bytes along the rival's slope; when that is below the rival by
// more than kRivalMarginDb, the search stops (CompactFit::outranked) instead
// of spending more passes on a step that would lose.
struct SizeRival {
  double psnr_db = 0;
  double container_bytes = 0;
  double psnr_per_log_bytes = 0;  // > 0
};
// The estimate's allowance: below the rival by less than this, the search
// goes on and measures.
inline constexpr double kRivalMarginDb = 0.05;

// zstd level of the size search. A build at the file's level
// (CoefficientSet::zstd_level, 15) takes about 0.7 s on fish at 20:1 and one
// at level 6 0.15-0.2 s, while their sizes differ by a nearly constant factor.
// The search therefore builds at this level against a target scaled by that
// factor, measured on the first build; only the winner is rebuilt at the
// file's level (finish_at_file_level).
inline constexpr int kSearchZstdLevel = 6;

struct SizeSearchCalibration {
  double file_over_search = 0;  // file-level bytes / search-level bytes of the coefficient section; 0 = not measured
  int file_level = 15;
};

// The size search's first guess of a kept coefficient's bytes in a section
// of `encoding`, before any build has measured one.
double typical_bytes_per_coefficient(container::EntryEncoding encoding);

// Threshold that keeps about `keep` coefficients according to the histogram,
// interpolated inside the boundary bin (no pass over the data).
double threshold_from_histogram(const wavelet::MagnitudeHistogram& hist, uint64_t keep);

// Iterates apply_pass (Quantization::Compact, step = coding.step_for(threshold))
// until container bytes are within `size_tolerance` of target_bytes and not
// below half of it, and returns the best-PSNR build inside the tolerance.
// `hist` only seeds the requests, so a histogram of a slightly different
// residual (another albedo step) still converges. LimitExceeded when it does
// not land in the tolerance; with a `rival` it may instead stop early
// (CompactFit::outranked, see SizeRival). Adds the passes it ran to `iterations`.
// `bytes_per_coefficient`, when given and > 0, seeds the first request and
// receives the cost measured on the last try that corrected the request
// (for the next albedo step).
// `trace` gets one line per build; `progress` sees each build as one step
// ("container build (zstd N)"): a build at the file's level takes seconds.
struct SizeSearch {
  double target_bytes = 0;
  double size_tolerance = 0.03;
  CoefficientCoding coding;
  TraceFn trace;
  ProgressFn progress;
};
Result<CompactFit> fit_to_size(const PassContext& ctx, const wavelet::MagnitudeHistogram& hist, ContainerParts parts,
                               const SizeSearch& search, int& iterations, double* bytes_per_coefficient = nullptr,
                               SizeSearchCalibration* calibration = nullptr, const SizeRival* rival = nullptr);

// Rebuilds a fit made at kSearchZstdLevel at the file's zstd level. When the
// file-level size misses the tolerance (the calibration was off), it refines
// the calibration and searches again at the same albedo step, up to 3 times.
// `file` receives the serialized container (the caller writes these bytes).
Result<CompactFit> finish_at_file_level(const PassContext& ctx, const wavelet::MagnitudeHistogram& hist,
                                        CompactFit fit, const SizeSearch& search, int& iterations,
                                        SizeSearchCalibration& calibration, BuiltContainer& file);

}  // namespace wtex::encoder
