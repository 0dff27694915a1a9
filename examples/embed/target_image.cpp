#include "target_image.h"

#include <cstring>
#include <stdexcept>

namespace {

void check(VkResult r, const char* what) {
  if (r != VK_SUCCESS) throw std::runtime_error(std::string(what) + " failed: VkResult " + std::to_string(r));
}

uint32_t memory_type(const wavetex::VulkanDevice& vk, uint32_t bits, VkMemoryPropertyFlags want) {
  VkPhysicalDeviceMemoryProperties p;
  vkGetPhysicalDeviceMemoryProperties(vk.physical, &p);
  for (uint32_t i = 0; i < p.memoryTypeCount; ++i)
    if ((bits & (1u << i)) && (p.memoryTypes[i].propertyFlags & want) == want) return i;
  throw std::runtime_error("no suitable Vulkan memory type");
}

VkDeviceMemory allocate(const wavetex::VulkanDevice& vk, VkMemoryRequirements req, VkMemoryPropertyFlags want) {
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = memory_type(vk, req.memoryTypeBits, want);
  VkDeviceMemory m = VK_NULL_HANDLE;
  check(vkAllocateMemory(vk.device, &ai, nullptr, &m), "vkAllocateMemory");
  return m;
}

// Records `record` into a one-time command buffer on the renderer's queue and waits.
template <typename F>
void submit(const wavetex::VulkanDevice& vk, F record) {
  VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pi.queueFamilyIndex = vk.queue_family;
  VkCommandPool pool;
  check(vkCreateCommandPool(vk.device, &pi, nullptr, &pool), "vkCreateCommandPool");
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = pool;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cb;
  check(vkAllocateCommandBuffers(vk.device, &ai, &cb), "vkAllocateCommandBuffers");
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vkBeginCommandBuffer(cb, &bi);
  record(cb);
  vkEndCommandBuffer(cb);
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cb;
  check(vkQueueSubmit(vk.queue, 1, &si, VK_NULL_HANDLE), "vkQueueSubmit");
  vkQueueWaitIdle(vk.queue);
  vkDestroyCommandPool(vk.device, pool, nullptr);
}

}  // namespace

OwnImage create_rgba32f_image(const wavetex::VulkanDevice& vk, uint32_t width, uint32_t height) {
  VkImageCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ci.imageType = VK_IMAGE_TYPE_2D;
  ci.format = VK_FORMAT_R32G32B32A32_SFLOAT;
  ci.extent = {width, height, 1};
  ci.mipLevels = 1;
  ci.arrayLayers = 1;
  ci.samples = VK_SAMPLE_COUNT_1_BIT;
  ci.tiling = VK_IMAGE_TILING_OPTIMAL;
  ci.usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  OwnImage img{VK_NULL_HANDLE, VK_NULL_HANDLE, width, height};
  check(vkCreateImage(vk.device, &ci, nullptr, &img.image), "vkCreateImage");
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(vk.device, img.image, &req);
  img.memory = allocate(vk, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  check(vkBindImageMemory(vk.device, img.image, img.memory, 0), "vkBindImageMemory");
  return img;
}

std::vector<float> read_rgba32f_image(const wavetex::VulkanDevice& vk, const OwnImage& image) {
  const VkDeviceSize bytes = VkDeviceSize(image.width) * image.height * 16;
  VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bi.size = bytes;
  bi.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  VkBuffer buffer;
  check(vkCreateBuffer(vk.device, &bi, nullptr, &buffer), "vkCreateBuffer");
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(vk.device, buffer, &req);
  VkDeviceMemory memory =
      allocate(vk, req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  check(vkBindBufferMemory(vk.device, buffer, memory, 0), "vkBindBufferMemory");
  submit(vk, [&](VkCommandBuffer cb) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {image.width, image.height, 1};
    vkCmdCopyImageToBuffer(cb, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
    VkMemoryBarrier host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &host, 0, nullptr, 0,
                         nullptr);
  });
  std::vector<float> pixels(size_t(bytes / 4));
  void* p = nullptr;
  check(vkMapMemory(vk.device, memory, 0, bytes, 0, &p), "vkMapMemory");
  std::memcpy(pixels.data(), p, size_t(bytes));
  vkUnmapMemory(vk.device, memory);
  vkDestroyBuffer(vk.device, buffer, nullptr);
  vkFreeMemory(vk.device, memory, nullptr);
  return pixels;
}

void destroy_image(const wavetex::VulkanDevice& vk, OwnImage& image) {
  vkDestroyImage(vk.device, image.image, nullptr);
  vkFreeMemory(vk.device, image.memory, nullptr);
  image = {};
}
