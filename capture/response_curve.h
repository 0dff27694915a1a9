// Linearization of gamma-encoded R'G'B' camera values: the sRGB transfer
// function (IEC 61966-2-1) by default, or a measured response curve read
// from --response FILE (format in docs/capture.md):
//
//   { "schema": { "name": "wavetex-response", "version": 1 },
//     "linear": [ v0, v1, ..., vN-1 ]            one curve for R, G and B
//     -- or --  [ [r...], [g...], [b...] ]        one curve per channel
//     "source": any JSON (optional provenance) }
//
// Sample k is the linear value at encoded value k / (N - 1); values between
// samples are interpolated linearly. N is 2..65536, values finite and
// non-decreasing.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/core/result.h"
#include "common/image/image.h"

namespace wtex::capture {

class ResponseCurve {
 public:
  static ResponseCurve srgb();
  static Result<ResponseCurve> load(const std::filesystem::path& path);
  static Result<ResponseCurve> from_json(const nlohmann::json& j, const std::string& what);

  // Linear value of one encoded value of channel c (0..2). Encoded values
  // are clamped to [0, 1] first: the camera cannot report beyond its range.
  float to_linear(int c, float encoded) const;
  // Linearizes an R'G'B' image in place; returns how many pixels had a
  // channel at or above the top code (clipped highlights).
  size_t linearize(ImageF* image) const;

  // What was applied, for the session record.
  nlohmann::json describe() const;

 private:
  bool srgb_ = true;
  std::array<std::vector<float>, 3> samples_;
  std::string file_;
};

}  // namespace wtex::capture
