// The window's live error figures, Vulkan-free: PSNR of a rendered view
// against its reference over the covered pixels, and the error heat map.
#pragma once

#include "common/core/result.h"
#include "common/image/image.h"

namespace wtex::runtime::window {

struct Comparison {
  double psnr_db = 0;   // peak 1 on linear RGB clamped to [0, 1]; +inf when identical
  double mse = 0;
  uint64_t pixels = 0;  // covered pixels compared
};

// `mask` (1 channel, > 0.5 = covered) selects the pixels; images are RGB of
// the same size (InvalidArgument otherwise, or when no pixel is covered).
Result<Comparison> compare_images(const ImageF& image, const ImageF& reference, const ImageF& mask);

// Per pixel, the mean absolute RGB error divided by `full_scale`, through a
// black→blue→red→yellow ramp (linear RGB); uncovered pixels are dark grey.
Result<ImageF> error_heat_map(const ImageF& image, const ImageF& reference, const ImageF& mask, float full_scale);

}  // namespace wtex::runtime::window
