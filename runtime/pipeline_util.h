// Shader modules from the embedded SPIR-V and descriptor-set plumbing.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "runtime/vk_context.h"

namespace wtex::runtime {

Result<VkOwner<VkShaderModule>> create_shader(const Context& ctx, std::span<const uint32_t> spirv);

struct BindingSpec {
  uint32_t binding;
  VkDescriptorType type;
  VkShaderStageFlags stages;
};
Result<VkOwner<VkDescriptorSetLayout>> create_set_layout(const Context& ctx, std::span<const BindingSpec> bindings);
// A pool sized for exactly one set of `bindings`, and that set.
struct DescriptorSet {
  VkOwner<VkDescriptorPool> pool;
  VkDescriptorSet set = VK_NULL_HANDLE;
};
Result<DescriptorSet> allocate_set(const Context& ctx, VkDescriptorSetLayout layout, std::span<const BindingSpec> bindings);

// The whole buffer, or `range` bytes from `offset`.
void write_buffer(const Context& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkBuffer buffer,
                  uint64_t offset = 0, uint64_t range = VK_WHOLE_SIZE);
void write_image(const Context& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkImageView view,
                 VkSampler sampler, VkImageLayout layout);

}  // namespace wtex::runtime
