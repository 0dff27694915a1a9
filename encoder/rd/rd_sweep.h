// Rate–distortion sweep: every method at every target ratio, on one
// sampling of the session, so the methods see exactly the same samples.
// With image_space, each container is also scored as wtex-eval scores it
// in image space (it samples the session again per point: slower).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "encoder/pipeline/encoder.h"

namespace wtex::encoder {

struct RdPoint {
  std::string method;
  double target_ratio = 0;  // 0 for paper-storage model-only, which has one fixed size
  bool reached = false;     // false: the budget is below what the method's fixed parts need
  double ratio = 0;
  uint64_t bytes = 0;
  double psnr_db = 0;
  std::optional<double> psnr_image_db;  // with image_space: wtex-eval's image-space PSNR
  double encode_seconds = 0;
  std::string note;  // unreachable: why; reached: set when the file is not at the target size
};

struct RdSweep {
  std::string session;
  std::string storage;
  uint64_t raw_bytes = 0;
  std::vector<RdPoint> points;
  std::vector<RdPoint> skipped;  // methods that do not apply to the session, with why
  nlohmann::json to_json() const;
};

Result<RdSweep> run_rd_sweep(const std::filesystem::path& session, const std::vector<MethodId>& methods,
                             const std::vector<double>& ratios, const EncodeOptions& base,
                             const std::filesystem::path& scratch_dir, const ProgressFn& progress = {},
                             bool image_space = false);

}  // namespace wtex::encoder
