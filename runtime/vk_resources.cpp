#include "runtime/vk_resources.h"

#include <algorithm>
#include <cstring>

#include "runtime/vk_object.h"

namespace wtex::runtime {

namespace {
Result<uint32_t> memory_type(const Context& ctx, uint32_t bits, VkMemoryPropertyFlags props) {
  VkPhysicalDeviceMemoryProperties mp;
  vkGetPhysicalDeviceMemoryProperties(ctx.physical(), &mp);
  for (uint32_t i = 0; i < mp.memoryTypeCount; ++i)
    if ((bits & (1u << i)) && (mp.memoryTypes[i].propertyFlags & props) == props) return i;
  return make_error(ErrorCode::Unsupported, "no Vulkan memory type with the needed properties");
}

uint64_t heap_size_of(const Context& ctx, uint32_t type) {
  VkPhysicalDeviceMemoryProperties mp;
  vkGetPhysicalDeviceMemoryProperties(ctx.physical(), &mp);
  return mp.memoryHeaps[mp.memoryTypes[type].heapIndex].size;
}

// Bytes per texel of the formats the runtime creates; 0 = not known here
// (the size check below is then left to the driver).
uint64_t texel_bytes(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R32G32B32A32_SFLOAT: return 16;
    case VK_FORMAT_R16G16B16A16_SFLOAT: return 8;
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB: return 4;
    default: return 0;
  }
}

// An image above the device's limits for its format is invalid usage, not a
// failed allocation: refuse it with the limit named before vkCreateImage.
Status check_image_limits(const Context& ctx, uint32_t width, uint32_t height, uint32_t layers, VkFormat format,
                          VkImageUsageFlags usage, VkImageTiling tiling) {
  VkImageFormatProperties p{};
  const VkResult r =
      vkGetPhysicalDeviceImageFormatProperties(ctx.physical(), format, VK_IMAGE_TYPE_2D, tiling, usage, 0, &p);
  if (r == VK_ERROR_FORMAT_NOT_SUPPORTED)
    return make_error(ErrorCode::Unsupported, "the GPU has no 2-D image of format " + std::to_string(int(format)) +
                                                  " for this use");
  WTEX_VK(r, "vkGetPhysicalDeviceImageFormatProperties");
  const std::string what = "a " + std::to_string(width) + "x" + std::to_string(height) + "x" + std::to_string(layers) +
                           " GPU image";
  if (width > p.maxExtent.width || height > p.maxExtent.height || layers > p.maxArrayLayers)
    return make_error(ErrorCode::LimitExceeded, what + " exceeds the device's maximum of " +
                                                    std::to_string(p.maxExtent.width) + "x" +
                                                    std::to_string(p.maxExtent.height) + "x" +
                                                    std::to_string(p.maxArrayLayers));
  // Overflow-checked: the sides are only bounded by the driver's maxima.
  uint64_t bytes = 0;
  const bool overflow = __builtin_mul_overflow(uint64_t(width) * height, uint64_t(layers) * texel_bytes(format), &bytes);
  if (overflow || bytes > p.maxResourceSize)
    return make_error(ErrorCode::LimitExceeded, what + " needs " + std::to_string(bytes) +
                                                    " bytes, above the device's maxResourceSize of " +
                                                    std::to_string(p.maxResourceSize) + " (use a smaller size)");
  return ok_status();
}

Result<VkOwner<VkDeviceMemory>> allocate(const Context& ctx, const VkMemoryRequirements& req,
                                         VkMemoryPropertyFlags props, const std::string& name) {
  auto type = memory_type(ctx, req.memoryTypeBits, props);
  if (!type) return type.error();
  // Asking for more than the whole heap is invalid usage (validation says
  // so); it is the same condition as running out of GPU memory, so report it
  // as that, without the call.
  const uint64_t heap = heap_size_of(ctx, type.value());
  if (req.size > heap)
    return make_error(ErrorCode::LimitExceeded, "vkAllocateMemory: " + std::to_string(req.size) +
                                                    " bytes needed, more than the GPU memory heap's " +
                                                    std::to_string(heap) + ": out of GPU memory");
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = type.value();
  VkDeviceMemory mem;
  WTEX_VK(vkAllocateMemory(ctx.device(), &ai, nullptr, &mem), "vkAllocateMemory");
  name_object(ctx, VK_OBJECT_TYPE_DEVICE_MEMORY, mem, name + " memory");
  // Counted while it lives (Context::device_memory_bytes).
  const int64_t bytes = int64_t(req.size);
  ctx.count_device_memory(bytes);
  const Context* c = &ctx;
  return VkOwner<VkDeviceMemory>(mem, [c, bytes](VkDeviceMemory m) {
    vkFreeMemory(c->device(), m, nullptr);
    c->count_device_memory(-bytes);
  });
}

// The buffer object alone; the callers bind memory to it.
Result<VkOwner<VkBuffer>> new_buffer(const Context& ctx, uint64_t size, VkBufferUsageFlags usage,
                                     const std::string& name) {
  VkBufferCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  ci.size = size;
  ci.usage = usage;
  ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer b;
  WTEX_VK(vkCreateBuffer(ctx.device(), &ci, nullptr, &b), "vkCreateBuffer");
  return own(ctx, b, name);
}

Result<Buffer> staging_with(const Context& ctx, std::span<const uint8_t> data, const std::string& name) {
  auto s = create_buffer(ctx, std::max<uint64_t>(data.size(), 16), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                         VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                         "staging for " + name);
  if (!s) return s.error();
  void* p = nullptr;
  WTEX_VK(vkMapMemory(ctx.device(), s->memory, 0, VK_WHOLE_SIZE, 0, &p), "vkMapMemory");
  // Only the rounding tail is zeroed: the data overwrites the rest (a second
  // pass over a million-face container's 4 GB of uploads).
  if (!data.empty()) std::memcpy(p, data.data(), data.size());
  std::memset(static_cast<uint8_t*>(p) + data.size(), 0, s->size - data.size());  // s->size >= data.size()
  vkUnmapMemory(ctx.device(), s->memory);
  return s;
}
}  // namespace

Result<Buffer> create_buffer(const Context& ctx, uint64_t size, VkBufferUsageFlags usage, VkMemoryPropertyFlags props,
                             const std::string& name) {
  auto b = new_buffer(ctx, size, usage, name);
  if (!b) return b.error();
  Buffer out;
  out.buffer = std::move(b.value());
  out.size = size;
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(ctx.device(), out.buffer, &req);
  auto mem = allocate(ctx, req, props, name);
  if (!mem) return mem.error();
  out.memory = std::move(mem.value());
  WTEX_VK(vkBindBufferMemory(ctx.device(), out.buffer, out.memory, 0), "vkBindBufferMemory");
  return out;
}

Result<Buffer> upload_buffer(const Context& ctx, std::span<const uint8_t> data, VkBufferUsageFlags usage,
                             const std::string& name) {
  if (data.size() > ctx.max_binding_bytes())
    return make_error(ErrorCode::LimitExceeded, "a GPU buffer of " + std::to_string(data.size()) +
                                                    " bytes exceeds one storage binding's " +
                                                    std::to_string(ctx.max_binding_bytes()) +
                                                    " (maxStorageBufferRange)");
  auto dst = create_buffer(ctx, std::max<uint64_t>(data.size(), 16), usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, name);
  if (!dst) return dst.error();
  WTEX_TRY(update_buffer(ctx, dst.value(), data, name));
  return dst;
}

Status update_buffer(const Context& ctx, const Buffer& dst, std::span<const uint8_t> data, const std::string& name) {
  auto staging = staging_with(ctx, data, name);
  if (!staging) return staging.error();
  const uint64_t n = std::min<uint64_t>(staging->size, dst.size);
  return ctx.submit_and_wait([&](VkCommandBuffer cb) {
    VkBufferCopy c{0, 0, n};
    vkCmdCopyBuffer(cb, staging->buffer, dst.buffer, 1, &c);
    VkMemoryBarrier mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    mb.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    mb.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_UNIFORM_READ_BIT;
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 1, &mb, 0,
                         nullptr, 0, nullptr);
  });
}

Result<Image> create_image(const Context& ctx, const ImageSpec& spec, const std::string& name) {
  WTEX_TRY(check_image_limits(ctx, spec.width, spec.height, spec.layers, spec.format, spec.usage, spec.tiling));
  VkImageCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ci.imageType = VK_IMAGE_TYPE_2D;
  ci.format = spec.format;
  ci.extent = {spec.width, spec.height, 1};
  ci.mipLevels = 1;
  ci.arrayLayers = spec.layers;
  ci.samples = VK_SAMPLE_COUNT_1_BIT;
  ci.tiling = spec.tiling;
  ci.usage = spec.usage;
  ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage img;
  WTEX_VK(vkCreateImage(ctx.device(), &ci, nullptr, &img), "vkCreateImage");
  Image out;
  out.image = own(ctx, img, name);
  out.width = spec.width;
  out.height = spec.height;
  out.layers = spec.layers;
  out.format = spec.format;
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(ctx.device(), img, &req);
  auto mem = allocate(ctx, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, name);
  if (!mem) return mem.error();
  out.memory = std::move(mem.value());
  WTEX_VK(vkBindImageMemory(ctx.device(), img, out.memory, 0), "vkBindImageMemory");
  VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vi.image = img;
  const bool array = spec.layers > 1 || (spec.usage & VK_IMAGE_USAGE_STORAGE_BIT);
  vi.viewType = array ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
  vi.format = spec.format;
  vi.subresourceRange = {spec.aspect, 0, 1, 0, spec.layers};
  VkImageView view;
  WTEX_VK(vkCreateImageView(ctx.device(), &vi, nullptr, &view), "vkCreateImageView");
  out.view = own(ctx, view, name + " view");
  return out;
}

Result<Buffer> alias_image_memory(const Context& ctx, const Image& image, VkBufferUsageFlags usage,
                                  const std::string& name) {
  VkDevice d = ctx.device();
  VkMemoryRequirements ireq;
  vkGetImageMemoryRequirements(d, image.image, &ireq);
  auto type = memory_type(ctx, ireq.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);  // as create_image chose
  if (!type) return type.error();
  auto b = new_buffer(ctx, ireq.size, usage, name);
  if (!b) return b.error();
  Buffer out;
  out.buffer = std::move(b.value());
  out.size = ireq.size;
  VkMemoryRequirements breq;
  vkGetBufferMemoryRequirements(d, out.buffer, &breq);
  if (!(breq.memoryTypeBits & (1u << type.value())) || breq.size > ireq.size)
    return make_error(ErrorCode::Unsupported, "a buffer cannot share the residual atlas's memory on this device");
  WTEX_VK(vkBindBufferMemory(d, out.buffer, image.memory, 0), "vkBindBufferMemory");
  return out;
}

void memory_barrier(VkCommandBuffer cb, VkAccessFlags src, VkAccessFlags dst, VkPipelineStageFlags src_stage,
                    VkPipelineStageFlags dst_stage) {
  VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  b.srcAccessMask = src;
  b.dstAccessMask = dst;
  vkCmdPipelineBarrier(cb, src_stage, dst_stage, 0, 1, &b, 0, nullptr, 0, nullptr);
}

void image_barrier(VkCommandBuffer cb, VkImage image, uint32_t layers, VkImageLayout from, VkImageLayout to,
                   VkAccessFlags src, VkAccessFlags dst, VkPipelineStageFlags src_stage, VkPipelineStageFlags dst_stage,
                   VkImageAspectFlags aspect) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.oldLayout = from;
  b.newLayout = to;
  b.srcAccessMask = src;
  b.dstAccessMask = dst;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspect, 0, 1, 0, layers};
  vkCmdPipelineBarrier(cb, src_stage, dst_stage, 0, 0, nullptr, 0, nullptr, 1, &b);
}

Status upload_image(const Context& ctx, const Image& image, std::span<const uint8_t> texels) {
  auto staging = staging_with(ctx, texels, "an image upload");
  if (!staging) return staging.error();
  return ctx.submit_and_wait([&](VkCommandBuffer cb) {
    image_barrier(cb, image.image, image.layers, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
                  VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferImageCopy c{};
    c.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    c.imageExtent = {image.width, image.height, 1};
    vkCmdCopyBufferToImage(cb, staging->buffer, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &c);
    image_barrier(cb, image.image, image.layers, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT,
                  VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
  });
}

Result<std::vector<uint8_t>> read_image(const Context& ctx, const Image& image, uint32_t bytes_per_texel,
                                        VkImageLayout current_layout) {
  const uint64_t bytes = uint64_t(image.width) * image.height * image.layers * bytes_per_texel;
  auto host = create_buffer(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                            "image read-back");
  if (!host) return host.error();
  WTEX_TRY(ctx.submit_and_wait([&](VkCommandBuffer cb) {
    image_barrier(cb, image.image, image.layers, current_layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                  VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT,
                  VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferImageCopy c{};
    c.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, image.layers};
    c.imageExtent = {image.width, image.height, 1};
    vkCmdCopyImageToBuffer(cb, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, host->buffer, 1, &c);
    image_barrier(cb, image.image, image.layers, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, current_layout,
                  VK_ACCESS_TRANSFER_READ_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT,
                  VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT);
  }));
  std::vector<uint8_t> out(bytes);
  void* p = nullptr;
  WTEX_VK(vkMapMemory(ctx.device(), host->memory, 0, VK_WHOLE_SIZE, 0, &p), "vkMapMemory");
  std::memcpy(out.data(), p, bytes);
  vkUnmapMemory(ctx.device(), host->memory);
  return out;
}

Result<std::vector<uint8_t>> read_buffer(const Context& ctx, const Buffer& src, uint64_t bytes) {
  bytes = std::min(bytes, src.size);
  auto host = create_buffer(ctx, std::max<uint64_t>(bytes, 16), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                            "buffer read-back");
  if (!host) return host.error();
  WTEX_TRY(ctx.submit_and_wait([&](VkCommandBuffer cb) {
    VkMemoryBarrier mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    mb.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    mb.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &mb, 0, nullptr,
                         0, nullptr);
    VkBufferCopy c{0, 0, bytes};
    vkCmdCopyBuffer(cb, src.buffer, host->buffer, 1, &c);
  }));
  std::vector<uint8_t> out(bytes);
  void* p = nullptr;
  WTEX_VK(vkMapMemory(ctx.device(), host->memory, 0, VK_WHOLE_SIZE, 0, &p), "vkMapMemory");
  std::memcpy(out.data(), p, bytes);
  vkUnmapMemory(ctx.device(), host->memory);
  return out;
}

}  // namespace wtex::runtime
