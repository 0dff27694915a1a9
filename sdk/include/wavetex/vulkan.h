// wavetex public API, GPU part (link wavetex::runtime): the Vulkan decode of
// the residual and the Lambert + Torrance-Sparrow shading of a captured view,
// read back as linear RGBA or written into an application's VkImage.
//
// The renderer owns its Vulkan instance and device, as a rendering engine
// does (one per GpuRenderer: the best device that has a graphics + compute
// queue, lavapipe included). An application that wants the frame in its own
// image creates that image on the renderer's device (vulkan()); taking the
// application's own VkDevice instead is not offered yet (docs/embedding.md,
// "Limits").
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include <vulkan/vulkan.h>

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

// The renderer's Vulkan objects, owned by it: valid while it lives.
struct VulkanDevice {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;  // the one queue the renderer submits to
  uint32_t queue_family = 0;
};

// An application's image on the renderer's device (VulkanDevice::device):
// 2-D, one mip level and layer, created with VK_IMAGE_USAGE_TRANSFER_DST_BIT,
// in a colour format whose optimal tiling supports BLIT_DST (for example
// VK_FORMAT_R8G8B8A8_SRGB, R16G16B16A16_SFLOAT or R32G32B32A32_SFLOAT).
struct TargetImage {
  VkImage image = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  uint32_t width = 0, height = 0;                         // the frame is rendered at this size
  VkImageLayout old_layout = VK_IMAGE_LAYOUT_UNDEFINED;  // its layout now (its contents are replaced)
  VkImageLayout new_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;  // the layout it is left in
};

struct GpuTimes {
  double decode_ms = 0;  // GPU time of the residual decode (0 if nothing needed decoding)
  double draw_ms = 0;    // GPU time of the draw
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
  // Decodes and shades captured view `view` at the target's size and blits
  // the frame (linear RGB, alpha = coverage) into `target` on the
  // renderer's queue, leaving it in target.new_layout; returns when the GPU
  // is done, so the application may use the image at once. Throws
  // wavetex::Error for a format the device cannot blit to.
  GpuTimes render_view_into(uint32_t view, const TargetImage& target);

  const VulkanDevice& vulkan() const;
  // Warnings and errors the validation layers reported (GpuOptions::validation).
  uint32_t validation_messages() const;

 private:
  struct Impl;
  explicit GpuRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace wavetex
