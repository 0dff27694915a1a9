// wavetex public API, GPU part (link wavetex::runtime): the Vulkan decode of
// the residual and the Lambert + Torrance-Sparrow shading of a captured view,
// read back as linear RGBA or written into an application's VkImage.
//
// Two ways to get a renderer (docs/embedding.md):
//  - open(): the renderer creates and owns its Vulkan instance and device
//    (the best device that has a graphics + compute queue, lavapipe
//    included); an application that wants the frame in its own image
//    creates that image on the renderer's device (vulkan()).
//  - open_on(): the renderer works on the application's VkInstance,
//    VkPhysicalDevice, VkDevice and queue, creating only its own resources
//    there (a command pool, buffers, images, pipelines) and never the
//    device; record_view_into() then records decode + shading + the copy
//    into the application's image into the application's command buffer,
//    to be submitted with the application's own work.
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

// The Vulkan objects a renderer works on: with open(), its own (valid while
// it lives); with open_on(), the application's, which it is given. For
// open_on(): an instance of API version 1.1 or later (the shaders are
// SPIR-V for Vulkan 1.1), no device features or extensions needed, and a
// queue of a family with graphics + compute. The renderer submits to that
// queue itself while it opens the container, at a size change and for the
// first decode of a two-sample blend: the application must not use the
// queue from another thread meanwhile (Vulkan's external synchronization).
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
  // Uploads the container onto the application's device (VulkanDevice
  // above). The application keeps the device and instance alive until the
  // renderer is destroyed; destroying it waits for `queue` to be idle.
  // Throws wavetex::Error naming the file, or "Vulkan: " and what the
  // device lacks.
  static GpuRenderer open_on(const std::filesystem::path& path, const VulkanDevice& device);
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
  // The same frame recorded into the application's command buffer `cb`
  // (primary, begun, of `queue`'s family, outside a render pass) instead of
  // submitted: the residual decode, the shading and the blit into `target`
  // (left in target.new_layout once `cb` has run). The CPU side of the
  // frame (the decode's synthesis row, the uniforms) is written now: submit
  // `cb` and let it complete (a fence) before the next call of any render_*
  // or record_* function (one frame in flight), and keep `target` alive
  // until then. No GPU times: the application times its own work. Throws
  // wavetex::Error as render_view_into does: a refused target before
  // anything is recorded; after another error `cb` may hold part of the
  // frame and is to be reset, not submitted.
  void record_view_into(VkCommandBuffer cb, uint32_t view, const TargetImage& target);

  const VulkanDevice& vulkan() const;
  // Warnings and errors the validation layers reported (GpuOptions::validation);
  // always 0 after open_on(): the application's own messenger, if any, sees them.
  uint32_t validation_messages() const;

 private:
  struct Impl;
  explicit GpuRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace wavetex
