// Scoring a container against the session it came from (wtex-eval): the
// container is decoded with the CPU reference decoder (common/decode), the
// session is re-sampled exactly as the encoder sampled it, and every valid
// texel sample is compared with model + residual (docs/results.md,
// "Definitions").
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/core/result.h"
#include "encoder/core/holdout.h"
#include "encoder/core/model_split_score.h"
#include "encoder/core/session_sampling.h"

namespace wtex::encoder {

struct GridScore {
  size_t grid = 0;
  size_t view = 0;
  uint64_t values = 0;      // valid samples × 3
  double squared_error = 0;
  double psnr_db = 0;
  uint64_t image_values = 0;  // covered pixels × 3
  double psnr_image_db = 0;
};

struct EvaluationReport {
  std::string method;
  double ratio = 0;
  uint64_t raw_bytes = 0;
  uint64_t bytes = 0;        // container bytes without the mesh section
  uint64_t file_bytes = 0;
  nlohmann::json section_bytes = nlohmann::json::object();
  double psnr_db = 0;        // texel space, all valid samples, MAX = 255 on 8-bit-scaled values
  double psnr_image_db = 0;  // image space, covered pixels of the re-rendered input views
  bool image_scored = false;  // false: no image space (texel sessions, --no-image-space)
  uint64_t valid_samples = 0;
  std::vector<GridScore> views;
  // Against the session's ground truth, when it has one (simulated sessions):
  // the decoded albedo against the true albedo map sampled at the texel's
  // texture coordinate (MAX = 1; albedo_score.h): over every seen texel, over
  // the measured ones (a lit sample the fit could use) and over the seen but
  // never-lit ones (filled, not recoverable); and the lobe.
  std::optional<double> albedo_psnr_db;
  std::optional<double> albedo_measured_psnr_db;
  std::optional<double> albedo_unmeasured_psnr_db;
  uint64_t albedo_measured_texels = 0;
  uint64_t albedo_unmeasured_texels = 0;
  int holdout_every = 0;  // 0: every sample scored; K: only the held-out ones
  // Containers with a model (wavelet-texture, model-only): the model's error
  // by part, over every valid sample (model_split_score.h).
  std::optional<ModelSplit> model_split;
  nlohmann::json ground_truth = nlohmann::json::object();
  nlohmann::json to_json() const;
};

struct EvaluationOptions {
  double budget = 1.0;  // share of each block's entries decoded (a prefix)
  bool image_space = true;
  std::filesystem::path render_dir;  // write the re-rendered views here (EXR), when set
  int threads = 0;
  // --holdout every=K: score only the axis-0 samples a held-out encode left
  // out, which the decoder reaches by interpolating the residual (holdout.h).
  HoldoutSpec holdout;
  // Per-texel albedo diagnostics (albedo_score.h), when set and the session
  // has a true albedo map.
  std::filesystem::path albedo_csv;
};

Result<EvaluationReport> evaluate_container(const std::filesystem::path& container, const std::filesystem::path& session,
                                            const EvaluationOptions& options, const StageProgress& progress = {});

}  // namespace wtex::encoder
