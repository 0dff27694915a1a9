// Counter-based random numbers: every draw is a pure function of
// (seed, stream, a, b, c), so results do not depend on thread count or on the
// order in which pixels are processed (determinism for a given seed).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace wtex::sim {

// What the draw is for; keeps different effects statistically independent.
enum class RandomStream : uint64_t { Noise = 1, PoseJitter = 2, Interreflection = 3, CameraResponse = 4 };

// SplitMix64 finaliser (Steele, Lea, Flood 2014).
inline uint64_t mix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

inline uint64_t random_key(uint64_t seed, RandomStream stream, uint64_t a, uint64_t b = 0, uint64_t c = 0) {
  uint64_t h = mix64(seed ^ (static_cast<uint64_t>(stream) << 56));
  h = mix64(h ^ a);
  h = mix64(h ^ b);
  return mix64(h ^ c);
}

// Uniform in (0, 1): 53-bit mantissa, offset by half a step so log(u) is finite.
inline double uniform01(uint64_t key) { return (static_cast<double>(key >> 11) + 0.5) * (1.0 / 9007199254740992.0); }

// Standard normal by Box–Muller from two independent keys.
inline double standard_normal(uint64_t key) {
  const double u1 = uniform01(key);
  const double u2 = uniform01(mix64(key ^ 0x5bd1e9955bd1e995ull));
  // u1 > 0 (see uniform01), so log is finite.
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// Two independent standard normals from one key (both Box–Muller outputs).
inline void standard_normal_pair(uint64_t key, double& z0, double& z1) {
  const double u1 = uniform01(key);
  const double u2 = uniform01(mix64(key ^ 0x5bd1e9955bd1e995ull));
  // u1 > 0 (see uniform01), so log is finite.
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * std::numbers::pi * u2;
  z0 = r * std::cos(a);
  z1 = r * std::sin(a);
}

}  // namespace wtex::sim
