// wtex-encode's pipeline: session → atlas → sampling → separation → fitting
// → residual → n-D wavelet → global budget → .wtex (docs/encoder.md).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/core/result.h"
#include "encoder/core/encode_options.h"
#include "encoder/core/session_sampling.h"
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
  int budget_iterations = 0;
  nlohmann::json to_json() const;
};

using ProgressFn = std::function<void(const std::string& stage, size_t done, size_t total)>;

// The sampler settings an encode with these options uses.
SamplingOptions sampling_options(const EncodeOptions& options);

// Encodes an already sampled session (wtex-rd samples once and encodes many
// times). Its patch size must equal options.patch_size.
Result<EncodeReport> encode_sampled(const SampledSession& session, const std::filesystem::path& output,
                                    const EncodeOptions& options, const ProgressFn& progress = {});

// Encodes the session folder into `output` (written atomically: on any error
// no file is left at `output`, and an existing file there is kept).
Result<EncodeReport> encode_session(const std::filesystem::path& session_dir, const std::filesystem::path& output,
                                    const EncodeOptions& options, const ProgressFn& progress = {});

}  // namespace wtex::encoder
