// What the public API's implementation files share: turning internal
// results into wavetex::Error, and internal images into wavetex::Image.
// Never installed.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "common/core/result.h"
#include "common/image/image.h"
#include "sdk/include/wavetex/wavetex.h"

namespace wavetex::detail {

// The value, or throws wavetex::Error with the internal message (which
// already names the file and the section).
template <typename T>
T take(wtex::Result<T> r) {
  if (!r.ok()) throw Error(r.error().message());
  return std::move(r.value());
}

Image from_image(const wtex::ImageF& image);
// Channel-major layers (c * width * height + y * width + x), the runtime's
// residual layout, to an interleaved image.
Image from_layers(const std::vector<float>& layers, uint32_t width, uint32_t height, uint32_t channels);

}  // namespace wavetex::detail
