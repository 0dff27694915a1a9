// wavetex public API, GPU part (link wavetex::runtime): the Vulkan decode of
// the residual and the Lambert + Torrance-Sparrow shading of a captured view,
// read back as linear RGBA.
//
// The renderer owns its Vulkan instance and device (one per GpuRenderer; the
// first one that supports compute + graphics, lavapipe included). Drawing
// into an application's own VkDevice / VkImage is not offered yet
// (docs/embedding.md, "Limits").
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "wavetex/wavetex.h"

namespace wavetex {

struct GpuOptions {
  std::string device;       // "" = the best device; else a name substring or an index
  bool validation = false;  // Vulkan validation layers (slow; for debugging)
};

struct GpuFrame {
  Image image;            // RGBA, linear RGB, alpha = coverage
  double decode_ms = 0;   // GPU time of the residual decode (0 if nothing needed decoding)
  double draw_ms = 0;     // GPU time of the draw
};

class WAVETEX_API GpuRenderer {
 public:
  // Creates the device and uploads the container. Throws wavetex::Error
  // naming the file (or "Vulkan" when no device can be created).
  static GpuRenderer open(const std::filesystem::path& path, const GpuOptions& options = {});
  ~GpuRenderer();
  GpuRenderer(GpuRenderer&&) noexcept;
  GpuRenderer& operator=(GpuRenderer&&) noexcept;

  const std::string& device_name() const;
  // Decodes and shades captured view `view` at width x height (0: the
  // captured size) and reads the frame back.
  GpuFrame render_view(uint32_t view, uint32_t width = 0, uint32_t height = 0);

 private:
  struct Impl;
  explicit GpuRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace wavetex
