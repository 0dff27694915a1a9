// wtex-eval --at NAME=VALUE[,NAME=VALUE…]: the container decoded at one point
// of its sampling grid, on a grid point or between grid points, with the
// CPU reference decoder (common/decode/point_decoder.h for separable
// blocks: O(entries) per face). On a grid point the model + residual is
// scored against the session's samples there; images of the decoded atlas
// (a texel session: its one patch) can be written for every point.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/core/result.h"
#include "common/decode/axis_positions.h"

namespace wtex::encoder {

// "light_azimuth=45,view_zenith=30" (common/decode/axis_positions.h).
using decode::AxisPositions;
using decode::parse_axis_positions;

struct PointRequest {
  AxisPositions at;     // axes not named stay at their first value
  double budget = 1.0;  // share of each block's entries decoded (a prefix)
  // When set: decoded.{exr,png}, model.{exr,png} (where evaluated),
  // residual.exr and, on a grid point, input.{exr,png} (the session's
  // samples there, unseen texels black): linear EXR, sRGB PNG.
  std::filesystem::path images_dir;
  int threads = 0;
};

struct PointEvaluation {
  std::vector<std::string> axes;
  std::vector<double> positions;  // one per container axis
  bool on_grid = false;
  size_t grid_index = 0;           // on_grid only
  bool model_evaluated = false;    // image sessions between grid points: residual only
  uint64_t values = 0;             // scored values (on_grid: valid samples × 3)
  double psnr_db = 0;              // on_grid only, texel space (MAX 255 on 8-bit-scaled values)
  nlohmann::json to_json() const;
};

Result<PointEvaluation> evaluate_at_point(const std::filesystem::path& container, const std::filesystem::path& session,
                                          const PointRequest& request);

}  // namespace wtex::encoder
