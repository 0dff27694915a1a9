// The example's own Vulkan instance, device and queue, as an engine that
// already renders would have them, with a validation messenger of its own
// that counts warnings and errors (the renderer made by
// GpuRenderer::open_on has none). Plain Vulkan; nothing of wavetex's but
// the handle struct it fills.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include <wavetex/vulkan.h>

struct AppDevice {
  wavetex::VulkanDevice vk;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  std::unique_ptr<std::atomic<uint32_t>> faults = std::make_unique<std::atomic<uint32_t>>(0);
};

// Vulkan 1.1, the physical device named `device_name` (the one the first
// renderer chose, so that both frames come from the same driver), one
// graphics + compute queue; with `validation` the Khronos layer and the
// messenger. Throws std::runtime_error naming the failed call.
AppDevice create_app_device(const std::string& device_name, bool validation);
void destroy_app_device(AppDevice& app);
