#include "simulate/patterns.h"

#include <cmath>
#include <cstdint>

namespace wtex::sim {
namespace {

// Integer lattice hash to [0, 1) (a small avalanche mix; quality is ample for
// a texture, and it is the same on every platform).
float lattice_hash(int32_t x, int32_t y) {
  uint32_t h = static_cast<uint32_t>(x) * 0x8da6b343u ^ static_cast<uint32_t>(y) * 0xd8163841u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

float smooth(float t) { return t * t * (3.0f - 2.0f * t); }

float value_noise(float x, float y) {
  const float fx = std::floor(x), fy = std::floor(y);
  const int32_t ix = static_cast<int32_t>(fx), iy = static_cast<int32_t>(fy);
  const float tx = smooth(x - fx), ty = smooth(y - fy);
  const float a = lattice_hash(ix, iy), b = lattice_hash(ix + 1, iy);
  const float c = lattice_hash(ix, iy + 1), d = lattice_hash(ix + 1, iy + 1);
  return (a + (b - a) * tx) * (1 - ty) + (c + (d - c) * tx) * ty;
}

bool inside_heart(float tile_x, float tile_y) {
  // Tile coordinates in [0,1)² → curve coordinates in about [−1.45, 1.45]²,
  // y up (texture v grows downwards) and nudged so the heart sits centred.
  const float x = (tile_x - 0.5f) * 2.9f;
  const float y = (0.5f - tile_y) * 2.9f + 0.2f;
  const float r = x * x + y * y - 1.0f;
  return r * r * r - x * x * y * y * y <= 0.0f;
}

}  // namespace

float pattern_weight(Pattern pattern, float scale, float u, float v) {
  const float x = u * scale, y = v * scale;
  switch (pattern) {
    case Pattern::Constant: return 0.0f;
    case Pattern::Checker: {
      const auto parity = static_cast<int64_t>(std::floor(x)) + static_cast<int64_t>(std::floor(y));
      return (parity & 1) ? 1.0f : 0.0f;
    }
    case Pattern::Stripes: return (static_cast<int64_t>(std::floor(x)) & 1) ? 1.0f : 0.0f;
    case Pattern::Heart: return inside_heart(x - std::floor(x), y - std::floor(y)) ? 1.0f : 0.0f;
    case Pattern::Noise: return value_noise(x, y);
  }
  return 0.0f;
}

}  // namespace wtex::sim
