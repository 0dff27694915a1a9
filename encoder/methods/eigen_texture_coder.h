// The eigen-texture baseline's coder (Nishino et al.'s per-triangle PCA):
// for each face, the matrix with one row per sampling grid point and one
// column per used texel and channel (the filled input of residual_fill.h) is
// stored as its mean over the views, coded like the compact albedo
// (albedo_codec.h) at step Δ·f/√views, and k_f eigen-vectors of
// (input − decoded mean), quantized at Δ (eigen_texture_codec.h). One run
// codes one (Δ, f); eigen_texture_method.cpp searches over them.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "encoder/core/container_assembly.h"
#include "encoder/core/encode_report.h"
#include "encoder/core/session_sampling.h"

namespace wtex::encoder {

// One quantization step's encode: the file that lands on the budget.
struct StepResult {
  enum class Status { Ok, MeanTooLarge, CannotFill } status = Status::Ok;
  std::optional<BuiltContainer> file;
  double psnr_db = -std::numeric_limits<double>::infinity();
  uint64_t components = 0;
  bool holds_everything = false;  // every useful eigen-vector of every face is in the file
  std::string note;
};

struct EigenSizeSearch {
  double target_bytes = 0;       // raw / R
  double size_tolerance = 0.03;  // accepted relative miss
  // Accept a file below the target when it already holds every eigen-vector
  // (nothing more to spend the bytes on at this step).
  bool accept_short = false;
};

class EigenTextureCoder {
 public:
  // `base`: the metadata, mesh and atlas sections (baseline_base_parts).
  EigenTextureCoder(const SampledSession& session, ContainerParts base, int threads, TraceFn trace);

  // The mean of every face over the views, before any coding.
  Status compute_means();

  // --coefficients N: the N first-ranked eigen-vectors at step Δ.
  Result<StepResult> run_count(double step, uint64_t count, int& iterations);
  // --ratio: the eigen-vectors at step Δ (mean at Δ·mean_factor/√views)
  // whose file lands within the tolerance of the target.
  Result<StepResult> run_to_size(double step, double mean_factor, const EigenSizeSearch& size, int& iterations);

 private:
  struct Prepared;
  Result<Prepared> prepare_step(double step, double mean_factor);
  Result<BuiltContainer> build(Prepared& p, const std::vector<uint32_t>& counts, uint64_t& components) const;
  Status score(StepResult& res) const;
  Status code_mean(double mean_step, std::vector<float>& mean_hat, Prepared& p) const;

  const SampledSession& in_;
  ContainerParts base_;
  int threads_;
  TraceFn trace_;
  std::vector<float> means_;  // faces × values per view
};

}  // namespace wtex::encoder
