#include "common/image/image.h"

#include <cassert>
#include <cmath>

namespace wtex {

ImageF::ImageF(int w, int h, int c, float fill) : width(w), height(h), channels(c) {
  assert(w > 0 && h > 0 && c > 0 && w <= kMaxImageDimension && h <= kMaxImageDimension &&
         c <= kMaxImageChannels);
  data.assign(static_cast<size_t>(w) * static_cast<size_t>(h) * static_cast<size_t>(c), fill);
}

Status check_image_shape(int width, int height, int channels, const std::string& what) {
  if (width <= 0 || height <= 0)
    return make_error(ErrorCode::InvalidData, what + ": image size " + std::to_string(width) +
                                                  "x" + std::to_string(height) +
                                                  " is empty or negative");
  if (width > kMaxImageDimension || height > kMaxImageDimension)
    return make_error(ErrorCode::LimitExceeded,
                      what + ": image size " + std::to_string(width) + "x" +
                          std::to_string(height) + " exceeds the limit of " +
                          std::to_string(kMaxImageDimension) + " per side");
  if (static_cast<uint64_t>(width) * static_cast<uint64_t>(height) > kMaxImagePixels)
    return make_error(ErrorCode::LimitExceeded,
                      what + ": image size " + std::to_string(width) + "x" +
                          std::to_string(height) + " exceeds the limit of " +
                          std::to_string(kMaxImagePixels) + " pixels");
  if (channels < 1 || channels > kMaxImageChannels)
    return make_error(ErrorCode::Unsupported, what + ": " + std::to_string(channels) +
                                                  " channels (supported: 1 to " +
                                                  std::to_string(kMaxImageChannels) + ")");
  return ok_status();
}

Status check_image_finite(const ImageF& image, const std::string& what) {
  for (size_t i = 0; i < image.data.size(); ++i) {
    if (!std::isfinite(image.data[i])) {
      const size_t c = i % static_cast<size_t>(image.channels);
      const size_t p = i / static_cast<size_t>(image.channels);
      const size_t x = p % static_cast<size_t>(image.width);
      const size_t y = p / static_cast<size_t>(image.width);
      return make_error(ErrorCode::InvalidData,
                        what + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                            ") channel " + std::to_string(c) + " is " +
                            (std::isnan(image.data[i]) ? "NaN" : "infinite"));
    }
  }
  return ok_status();
}

}  // namespace wtex
