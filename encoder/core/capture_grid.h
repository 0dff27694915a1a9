// The measurement grid of an image session: the images grouped by grid
// point (one point = one combination of sampling-axis indices), each point
// with its camera view, the lights that are on and its polarizer stack.
#pragma once

#include <cstddef>
#include <vector>

#include "common/core/result.h"
#include "common/session/session.h"
#include "encoder/core/separation.h"

namespace wtex::encoder {

struct GridPoint {
  size_t view = 0;
  std::vector<int> lights;             // indices into Session::lights
  std::vector<size_t> images;          // Session::images entries, one per polarizer angle
  std::vector<double> polarizer_deg;   // same order as images
  // Pixel values at or above this are saturated (PNG inputs: full scale
  // divided by the exposure); +inf for float EXR inputs.
  float saturation = 0;
};

struct CaptureGrid {
  std::vector<size_t> axis_sizes;  // Session::axes sizes, in order
  std::vector<bool> periodic;
  std::vector<GridPoint> points;   // row-major over the axes (last axis fastest)
  std::vector<PolarizerSeparator> separators;  // one per point

  size_t size() const { return points.size(); }
};

// Groups a validated image session's images. InvalidData (naming `what`) when
// images of one grid point disagree on view or lights, when a point has no
// image, or when its polarizer angles cannot be separated.
Result<CaptureGrid> build_capture_grid(const Session& session, const std::string& what);

}  // namespace wtex::encoder
