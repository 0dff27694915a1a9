// wavetex public API, CPU part (link wavetex::container): open a .wtex
// container, read what it holds and decode it on the CPU. Stable within a
// major version (the package's version file says which versions agree).
// Nothing here includes the project's internal headers; the library keeps
// its own copy of the internals (docs/embedding.md).
//
// Errors are thrown as wavetex::Error, whose what() names the file and the
// problem, as the command-line tools print it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

// The libraries are built with hidden visibility: what is marked here is
// their whole exported interface.
#define WAVETEX_API __attribute__((visibility("default")))

namespace wavetex {

// "MAJOR.MINOR.PATCH" of the library the program runs with.
WAVETEX_API const char* version();

// Default visibility so that a catch in the application matches the type
// the library throws.
class WAVETEX_API Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A float image: row-major, channels interleaved, row 0 at the top.
// Colour is linear (scene-referred), never sRGB-encoded.
struct Image {
  uint32_t width = 0, height = 0, channels = 0;
  std::vector<float> pixels;  // width * height * channels
  float at(uint32_t x, uint32_t y, uint32_t c) const {
    return pixels[(static_cast<size_t>(y) * width + x) * channels + c];
  }
};

// The specular lobe of the container (Torrance-Sparrow, eq. 13 of the
// paper: I_s = K_s exp(-alpha^2 / 2 sigma^2)); `present` is false for
// containers without one.
struct Lobe {
  bool present = false;
  float ks[3] = {0, 0, 0};  // per channel, the light included
  float sigma = 0;          // roughness, radians
};

struct ObjectInfo {
  std::string method;  // "wavelet-texture", "model-only", ...
  uint32_t vertex_count = 0, face_count = 0;
  uint32_t atlas_width = 0, atlas_height = 0, patch_size = 0;
  uint32_t view_count = 0;  // captured views a view index may name (0..view_count-1)
  bool has_albedo = false, has_residual = false;
  Lobe lobe;
};

// One opened container. Movable, not copyable; thread-compatible (const
// calls may run concurrently).
class WAVETEX_API Object {
 public:
  // Reads and validates the whole file (checksums included).
  static Object open(const std::filesystem::path& path);
  ~Object();
  Object(Object&&) noexcept;
  Object& operator=(Object&&) noexcept;

  const ObjectInfo& info() const;
  // The decoded albedo K_d: RGB, atlas-sized. Throws without a diffuse section.
  Image albedo_atlas() const;
  // Captured view `view`'s residual (input - model), RGB, atlas-sized,
  // signed; zero without a residual. `budget` in (0, 1] decodes only that
  // leading share of every block's coefficients.
  Image residual_atlas(uint32_t view, double budget = 1.0) const;
  // Renders captured view `view` (its camera and lights) on the CPU: RGBA,
  // linear RGB, alpha = 1 where the object covers the pixel. width/height 0
  // keep the captured size.
  Image render_view(uint32_t view, uint32_t width = 0, uint32_t height = 0, double budget = 1.0) const;

 private:
  struct Impl;
  explicit Object(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace wavetex
