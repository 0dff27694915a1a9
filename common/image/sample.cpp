#include "common/image/sample.h"

#include <cmath>

namespace wtex {

namespace {

// Wraps an integer texel coordinate into [0, n) (REPEAT); n > 0.
int wrap(int i, int n) {
  const int r = i % n;
  return r < 0 ? r + n : r;
}

}  // namespace

std::array<float, 3> sample_rgb_bilinear_repeat(const ImageF& image, float u, float v) {
  // Non-finite texcoords would make floor() undefined as an int; map to 0.
  if (!std::isfinite(u)) u = 0.0f;
  if (!std::isfinite(v)) v = 0.0f;
  // Shift by half a texel so that integer positions are pixel centres.
  const float fx = u * static_cast<float>(image.width) - 0.5f;
  const float fy = v * static_cast<float>(image.height) - 0.5f;
  // Reduce before converting to int so huge coordinates cannot overflow;
  // fmod by width/height is safe because the image is non-empty (contract).
  const float bx = std::floor(fx), by = std::floor(fy);
  const float tx = fx - bx, ty = fy - by;
  const int x0 = wrap(static_cast<int>(std::fmod(bx, static_cast<float>(image.width))), image.width);
  const int y0 = wrap(static_cast<int>(std::fmod(by, static_cast<float>(image.height))), image.height);
  const int x1 = wrap(x0 + 1, image.width), y1 = wrap(y0 + 1, image.height);
  std::array<float, 3> out{};
  for (int c = 0; c < 3; ++c) {
    const int ch = image.channels >= 3 ? c : 0;
    const float a = image.at(x0, y0, ch) * (1 - tx) + image.at(x1, y0, ch) * tx;
    const float b = image.at(x0, y1, ch) * (1 - tx) + image.at(x1, y1, ch) * tx;
    out[static_cast<size_t>(c)] = a * (1 - ty) + b * ty;
  }
  return out;
}

}  // namespace wtex
