// What an encode reports: per-stage seconds, the session's figures, the fit,
// the budget reached (wtex-encode prints it; --timings writes to_json()).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "encoder/core/specular_fit.h"

namespace wtex::encoder {

struct StageTiming {
  std::string stage;
  double seconds = 0;
};

struct EncodeReport {
  std::string method, storage;
  std::vector<StageTiming> stages;
  size_t faces = 0, grid_points = 0;
  // Where the valid samples waited between the passes: memory, disk (with
  // the temporary file's bytes) or texel tensor.
  std::string sample_store;
  uint64_t sample_file_bytes = 0;
  uint64_t valid_samples = 0;     // texel samples that were seen
  uint64_t raw_bytes = 0;         // valid samples × 3 channels × 1 byte
  uint64_t container_bytes = 0;   // file bytes excluding the mesh section
  uint64_t file_bytes = 0;
  double ratio = 0;               // raw_bytes / container_bytes
  uint64_t coefficients_kept = 0, coefficients_total = 0;
  double dropped_energy = 0;
  double psnr_texel_db = 0;       // over valid samples, MAX = 255 on 8-bit-scaled values
  SpecularFit specular;
  size_t albedo_texels_filled = 0;
  uint64_t shadow_rays = 0, saturated_samples = 0;
  uint64_t depth_rays = 0, depth_edge_samples = 0;
  uint64_t masked_samples = 0;  // texel sessions: non-finite samples, not measured
  int budget_iterations = 0;
  // Set when the file differs from what the budget asked for (an eigen-texture
  // file that holds every eigen-vector and is still below the target size).
  std::string budget_note;
  nlohmann::json to_json() const;
};

// Adds the seconds from its construction to its destruction to the report
// as one stage.
class StageClock {
 public:
  StageClock(EncodeReport& report, std::string stage);
  ~StageClock();
  StageClock(const StageClock&) = delete;
  StageClock& operator=(const StageClock&) = delete;

 private:
  EncodeReport& report_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

// Progress of a long stage (called from the calling thread only).
using ProgressFn = std::function<void(const std::string& stage, size_t done, size_t total)>;
// One line per step of a budget search (wtex-encode --verbose prints them).
using TraceFn = std::function<void(const std::string& line)>;

// Who is told what while an encode runs; either may be empty.
struct EncodeObserver {
  ProgressFn progress;
  TraceFn trace;
  void report_progress(const std::string& stage, size_t done, size_t total) const {
    if (progress) progress(stage, done, total);
  }
  void report_trace(const std::string& line) const {
    if (trace) trace(line);
  }
};

// A stage with no finer progress, shown as one step: (0, 1) when it starts
// and (1, 1) when it ends, so that its line says it runs and what it took.
class ProgressStep {
 public:
  ProgressStep(const EncodeObserver& observer, std::string stage) : observer_(observer), stage_(std::move(stage)) {
    observer_.report_progress(stage_, 0, 1);
  }
  ~ProgressStep() { observer_.report_progress(stage_, 1, 1); }
  ProgressStep(const ProgressStep&) = delete;
  ProgressStep& operator=(const ProgressStep&) = delete;

 private:
  const EncodeObserver& observer_;
  std::string stage_;
};

}  // namespace wtex::encoder
