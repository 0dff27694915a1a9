#include "sdk/frame_blit.h"

#include <string>

#include "sdk/sdk_internal.h"

namespace wavetex::detail {

namespace {

VkImageMemoryBarrier barrier(VkImage image, VkImageLayout from, VkImageLayout to, VkAccessFlags src,
                             VkAccessFlags dst) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = src;
  b.dstAccessMask = dst;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  return b;
}

}  // namespace

void check_blit_target(const wtex::runtime::Context& ctx, const TargetImage& target) {
  VkFormatProperties p{};
  vkGetPhysicalDeviceFormatProperties(ctx.physical(), target.format, &p);
  if (!(p.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT))
    throw Error("Vulkan: this device cannot blit to a target image of format " + std::to_string(int(target.format)) +
                " (optimal tiling without BLIT_DST)");
  if (target.new_layout == VK_IMAGE_LAYOUT_UNDEFINED || target.new_layout == VK_IMAGE_LAYOUT_PREINITIALIZED)
    throw Error("Vulkan: a target image cannot be left in layout UNDEFINED or PREINITIALIZED");
}

void record_blit(VkCommandBuffer cb, const wtex::runtime::Image& frame, const TargetImage& target) {
  const VkImage src = frame.image.get();
  // The draw's colour writes before the transfer reads them (in the layout
  // a transfer source is fastest in); the target's earlier use (any)
  // before it is overwritten.
  const VkImageMemoryBarrier in[2] = {
      barrier(src, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
              VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT),
      barrier(target.image, target.old_layout, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_ACCESS_MEMORY_WRITE_BIT,
              VK_ACCESS_TRANSFER_WRITE_BIT)};
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                       VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 2, in);
  VkImageBlit region{};
  region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.srcOffsets[1] = {int32_t(frame.width), int32_t(frame.height), 1};
  region.dstOffsets[1] = {int32_t(target.width), int32_t(target.height), 1};
  vkCmdBlitImage(cb, src, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region,
                 VK_FILTER_NEAREST);
  // The target into the layout the application asked for; the frame back
  // to GENERAL, where the viewer's next frame expects it.
  const VkImageMemoryBarrier out[2] = {
      barrier(target.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, target.new_layout, VK_ACCESS_TRANSFER_WRITE_BIT,
              VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT),
      barrier(src, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL, VK_ACCESS_TRANSFER_READ_BIT,
              VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT)};
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0, nullptr, 0,
                       nullptr, 2, out);
}

void blit_frame(const wtex::runtime::Context& ctx, const wtex::runtime::Image& frame, const TargetImage& target) {
  check_blit_target(ctx, target);
  const auto status = ctx.submit_and_wait([&](VkCommandBuffer cb) { record_blit(cb, frame, target); });
  if (!status.ok()) throw Error("Vulkan: " + status.error().message());
}

}  // namespace wavetex::detail
