// Where a requested view lies on the container's sampling axes, and which
// captured view a --view-index names. Vulkan-free: the runtime and wtex-eval
// both use it.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/container/metadata_section.h"
#include "common/core/result.h"

namespace wtex::decode {

// One grid sample and its share of a blended view.
struct GridWeight {
  uint32_t flat_index = 0;  // row-major over the sampling axes (last axis fastest)
  float weight = 0;
};

// The two nearest samples of one axis around `position` and the linear weight
// of the upper one. Periodic axes wrap by their period (the span of the
// values plus one step); non-periodic axes clamp to the ends. Values must be
// strictly increasing (InvalidArgument otherwise).
struct AxisBracket {
  uint32_t lower = 0, upper = 0;
  float upper_weight = 0;
};
Result<AxisBracket> bracket_on_axis(const container::SamplingAxis& axis, double position);

// Multilinear weights over all sampling axes (one position per axis).
// Entries with zero weight are dropped; the weights sum to 1.
Result<std::vector<GridWeight>> interpolation_weights(const std::vector<container::SamplingAxis>& axes,
                                                       const std::vector<double>& positions);

// The camera the session recorded, from metadata.extra.camera.
struct CapturedCamera {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  uint32_t width = 0, height = 0;
  std::vector<std::array<double, 16>> poses;  // row-major object→camera (OpenCV axes)
};
// InvalidData naming what is missing when extra.camera is absent or malformed.
Result<CapturedCamera> captured_camera(const nlohmann::json& extra);

// A light of extra.lights: frame "camera" lights move with the camera.
struct RigLight {
  std::array<double, 3> position{};
  bool camera_frame = false;
  std::array<double, 3> intensity{};
};
Result<std::vector<RigLight>> rig_lights(const nlohmann::json& extra);

// What --view-index N renders: the pose of view N, the grid point that was
// captured from view N (the first one, when several lighting conditions share
// the view) and the lights that were on there.
struct CapturedView {
  std::array<double, 16> pose{};
  uint32_t grid_index = 0;
  std::vector<uint32_t> lights;
};
// NotFound when no grid point was captured from view N; OutOfBounds when N is
// not a recorded view.
Result<CapturedView> captured_view(const nlohmann::json& extra, uint32_t view_index);

}  // namespace wtex::decode
