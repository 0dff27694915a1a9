// Texture lookup for ImageF with glTF texcoord conventions: u to the right,
// v downward, (0,0) the top-left corner of the first pixel, REPEAT wrapping.
#pragma once

#include <array>

#include "common/image/image.h"

namespace wtex {

// Bilinear sample of channels 0..2 (gray images are replicated to RGB);
// pixel centres sit at (x + 0.5) / width. The image must not be empty.
std::array<float, 3> sample_rgb_bilinear_repeat(const ImageF& image, float u, float v);

}  // namespace wtex
