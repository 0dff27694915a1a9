// Every Vulkan object the runtime creates goes through own(): it is wrapped
// in its VkOwner (runtime/vk_handle.h), destroyed with the call of its type,
// and named for validation messages (Context::name_object), so a message
// says "residual atlas" rather than only a handle.
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>

#include "runtime/vk_context.h"

namespace wtex::runtime {

// The object type and the destroy call of a device-level handle type.
template <typename H>
struct VkObjectTraits;

#define WTEX_VK_OBJECT(Handle, object_type, destroy_call)                                    \
  template <>                                                                                \
  struct VkObjectTraits<Handle> {                                                            \
    static constexpr VkObjectType kType = object_type;                                       \
    static void destroy(VkDevice d, Handle h) { destroy_call(d, h, nullptr); }               \
  }
WTEX_VK_OBJECT(VkBuffer, VK_OBJECT_TYPE_BUFFER, vkDestroyBuffer);
WTEX_VK_OBJECT(VkImage, VK_OBJECT_TYPE_IMAGE, vkDestroyImage);
WTEX_VK_OBJECT(VkImageView, VK_OBJECT_TYPE_IMAGE_VIEW, vkDestroyImageView);
WTEX_VK_OBJECT(VkDeviceMemory, VK_OBJECT_TYPE_DEVICE_MEMORY, vkFreeMemory);
WTEX_VK_OBJECT(VkSampler, VK_OBJECT_TYPE_SAMPLER, vkDestroySampler);
WTEX_VK_OBJECT(VkShaderModule, VK_OBJECT_TYPE_SHADER_MODULE, vkDestroyShaderModule);
WTEX_VK_OBJECT(VkDescriptorSetLayout, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, vkDestroyDescriptorSetLayout);
WTEX_VK_OBJECT(VkDescriptorPool, VK_OBJECT_TYPE_DESCRIPTOR_POOL, vkDestroyDescriptorPool);
WTEX_VK_OBJECT(VkPipelineLayout, VK_OBJECT_TYPE_PIPELINE_LAYOUT, vkDestroyPipelineLayout);
WTEX_VK_OBJECT(VkPipeline, VK_OBJECT_TYPE_PIPELINE, vkDestroyPipeline);
WTEX_VK_OBJECT(VkRenderPass, VK_OBJECT_TYPE_RENDER_PASS, vkDestroyRenderPass);
WTEX_VK_OBJECT(VkFramebuffer, VK_OBJECT_TYPE_FRAMEBUFFER, vkDestroyFramebuffer);
WTEX_VK_OBJECT(VkQueryPool, VK_OBJECT_TYPE_QUERY_POOL, vkDestroyQueryPool);
WTEX_VK_OBJECT(VkSemaphore, VK_OBJECT_TYPE_SEMAPHORE, vkDestroySemaphore);
WTEX_VK_OBJECT(VkFence, VK_OBJECT_TYPE_FENCE, vkDestroyFence);
WTEX_VK_OBJECT(VkSwapchainKHR, VK_OBJECT_TYPE_SWAPCHAIN_KHR, vkDestroySwapchainKHR);
#undef WTEX_VK_OBJECT

// The 64-bit value Vulkan's object-name calls take for a handle (handles are
// pointers on 64-bit targets, uint64_t on 32-bit ones).
template <typename H>
uint64_t handle_bits(H h) {
  if constexpr (std::is_pointer_v<H>) return reinterpret_cast<uint64_t>(h);
  else return static_cast<uint64_t>(h);
}

template <typename H>
void name_object(const Context& ctx, VkObjectType type, H handle, const std::string& name) {
  ctx.name_object(type, handle_bits(handle), name);
}

// A freshly created device-level object, named and owned.
template <typename H>
VkOwner<H> own(const Context& ctx, H handle, const std::string& name) {
  name_object(ctx, VkObjectTraits<H>::kType, handle, name);
  VkDevice d = ctx.device();
  return VkOwner<H>(handle, [d](H h) { VkObjectTraits<H>::destroy(d, h); });
}

}  // namespace wtex::runtime
