// The example's own VkImage on the renderer's device, as an application's
// render target would be: created, read back (to check what the renderer
// wrote into it) and destroyed. Plain Vulkan; nothing of wavetex's.
#pragma once

#include <vector>

#include <wavetex/vulkan.h>

struct OwnImage {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  uint32_t width = 0, height = 0;
};

// RGBA32F, optimal tiling, TRANSFER_DST (for the renderer) | TRANSFER_SRC (for the read-back).
OwnImage create_rgba32f_image(const wavetex::VulkanDevice& vk, uint32_t width, uint32_t height);
// The image's pixels (RGBA floats, row-major) after the renderer left it in
// TRANSFER_SRC_OPTIMAL.
std::vector<float> read_rgba32f_image(const wavetex::VulkanDevice& vk, const OwnImage& image);
void destroy_image(const wavetex::VulkanDevice& vk, OwnImage& image);
