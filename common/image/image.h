// ImageF: the project's in-memory image. float32, row-major, channels
// interleaved, row 0 at the top. Pixel values are linear (scene-referred)
// unless a function says otherwise; the file readers decode transfer
// functions on the way in.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/core/result.h"

namespace wtex {

// Largest width or height any reader accepts or writer produces. Checked
// before allocating, so a hostile header cannot ask for gigabytes.
inline constexpr int kMaxImageDimension = 16384;
// Largest pixel count any reader accepts (64 Mpixel: 1 GiB as RGBA float),
// so that a hostile header cannot ask for 16384 x 16384 x 4 floats (4 GiB).
inline constexpr uint64_t kMaxImagePixels = 1ull << 26;
// Channel counts the readers and writers handle: Y, YA, RGB, RGBA.
inline constexpr int kMaxImageChannels = 4;

struct ImageF {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<float> data;  // size width * height * channels

  ImageF() = default;
  // Allocates width*height*channels floats set to `fill`. Dimensions must
  // have passed check_image_shape (the caller's job; asserted in debug).
  ImageF(int w, int h, int c, float fill = 0.0f);

  bool empty() const { return data.empty(); }
  size_t pixel_count() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
  size_t index(int x, int y, int c) const {
    return (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) *
               static_cast<size_t>(channels) +
           static_cast<size_t>(c);
  }
  float& at(int x, int y, int c) { return data[index(x, y, c)]; }
  float at(int x, int y, int c) const { return data[index(x, y, c)]; }
};

// InvalidArgument / LimitExceeded naming `what` (usually the file) when the
// shape is not 1..kMaxImageDimension per side, above kMaxImagePixels, or
// channels not 1..4.
Status check_image_shape(int width, int height, int channels, const std::string& what);

// InvalidData naming `what` and the first pixel (x, y, channel) that is NaN
// or infinite.
Status check_image_finite(const ImageF& image, const std::string& what);

}  // namespace wtex
