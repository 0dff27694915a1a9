#include "ppm.h"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace {

// The sRGB encoding of a linear value in [0, 1], as an 8-bit code.
unsigned char srgb8(float linear) {
  const float v = std::clamp(linear, 0.0f, 1.0f);
  const float s = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
  return static_cast<unsigned char>(std::lround(s * 255.0f));
}

}  // namespace

bool write_ppm(const wavetex::Image& image, const std::string& path) {
  if (image.channels < 3) return false;
  std::ofstream out(path, std::ios::binary);
  out << "P6\n" << image.width << " " << image.height << "\n255\n";
  for (uint32_t y = 0; y < image.height; ++y)
    for (uint32_t x = 0; x < image.width; ++x)
      for (uint32_t c = 0; c < 3; ++c) out.put(static_cast<char>(srgb8(image.at(x, y, c))));
  return static_cast<bool>(out);
}
