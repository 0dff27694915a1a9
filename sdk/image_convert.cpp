// Internal image layouts -> the public Image.
#include "sdk/sdk_internal.h"

namespace wavetex::detail {

Image from_image(const wtex::ImageF& image) {
  Image out;
  out.width = static_cast<uint32_t>(image.width);
  out.height = static_cast<uint32_t>(image.height);
  out.channels = static_cast<uint32_t>(image.channels);
  out.pixels = image.data;
  return out;
}

Image from_layers(const std::vector<float>& layers, uint32_t width, uint32_t height, uint32_t channels) {
  Image out{width, height, channels, std::vector<float>(layers.size())};
  const size_t plane = static_cast<size_t>(width) * height;
  for (uint32_t c = 0; c < channels; ++c)
    for (size_t i = 0; i < plane; ++i) out.pixels[i * channels + c] = layers[c * plane + i];
  return out;
}

}  // namespace wavetex::detail
