// Buffers and images with their memory, and the staging path every upload
// takes (even where device memory is host-visible, as on lavapipe: a discrete
// GPU needs it, so it is the only path).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "runtime/vk_context.h"

namespace wtex::runtime {

struct Buffer {
  VkOwner<VkBuffer> buffer;
  VkOwner<VkDeviceMemory> memory;
  uint64_t size = 0;
};

struct Image {
  VkOwner<VkImage> image;
  VkOwner<VkDeviceMemory> memory;
  VkOwner<VkImageView> view;
  uint32_t width = 0, height = 0, layers = 1;
  VkFormat format = VK_FORMAT_UNDEFINED;
};

// `name` names the objects in validation messages (runtime/vk_object.h).
Result<Buffer> create_buffer(const Context& ctx, uint64_t size, VkBufferUsageFlags usage, VkMemoryPropertyFlags props,
                             const std::string& name);
// Device-local buffer filled through a staging buffer. LimitExceeded when the
// data is above Context::max_binding_bytes (the caller splits). Empty data gets a
// 16-byte zero buffer, so a binding always has something behind it.
Result<Buffer> upload_buffer(const Context& ctx, std::span<const uint8_t> data, VkBufferUsageFlags usage,
                             const std::string& name);
// Overwrites an upload_buffer's contents (same size or smaller) via staging;
// `name` names the staging buffer after what it fills.
Status update_buffer(const Context& ctx, const Buffer& dst, std::span<const uint8_t> data, const std::string& name);

// A 2-D image (array) with its memory and a view of all its layers.
struct ImageSpec {
  uint32_t width = 0, height = 0, layers = 1;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkImageUsageFlags usage = 0;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  // LINEAR tiling (checked against the device's limits for it) lets a
  // buffer alias the texels at the offsets vkGetImageSubresourceLayout gives.
  VkImageTiling tiling = VK_IMAGE_TILING_OPTIMAL;
};
Result<Image> create_image(const Context& ctx, const ImageSpec& spec, const std::string& name);
// A buffer over a LINEAR image's memory (the image keeps owning it), for
// writing its texels with buffer stores; Unsupported when the buffer cannot
// share the image's memory type.
Result<Buffer> alias_image_memory(const Context& ctx, const Image& image, VkBufferUsageFlags usage,
                                  const std::string& name);
// Uploads tightly packed texels to layer 0 and leaves the image in
// SHADER_READ_ONLY_OPTIMAL.
Status upload_image(const Context& ctx, const Image& image, std::span<const uint8_t> texels);
void image_barrier(VkCommandBuffer cb, VkImage image, uint32_t layers, VkImageLayout from, VkImageLayout to,
                   VkAccessFlags src, VkAccessFlags dst, VkPipelineStageFlags src_stage, VkPipelineStageFlags dst_stage,
                   VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT);
// A global memory dependency: for writes through a buffer that aliases an
// image (GpuContainer::residual_texels), which an image barrier does not name.
void memory_barrier(VkCommandBuffer cb, VkAccessFlags src, VkAccessFlags dst, VkPipelineStageFlags src_stage,
                    VkPipelineStageFlags dst_stage);
// Copies all layers of a GENERAL-layout image into host memory, tightly packed.
Result<std::vector<uint8_t>> read_image(const Context& ctx, const Image& image, uint32_t bytes_per_texel,
                                        VkImageLayout current_layout);

// Copies a buffer's first `bytes` into host memory (through a host-visible copy).
Result<std::vector<uint8_t>> read_buffer(const Context& ctx, const Buffer& src, uint64_t bytes);

template <typename T>
std::span<const uint8_t> as_bytes(const std::vector<T>& v) {
  return {reinterpret_cast<const uint8_t*>(v.data()), v.size() * sizeof(T)};
}

}  // namespace wtex::runtime
