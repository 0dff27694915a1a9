// Shader modules from the embedded SPIR-V, descriptor-set plumbing and the
// compute pipelines of the residual decodes. Every object gets the name it
// is created with (runtime/vk_object.h).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "runtime/vk_context.h"

namespace wtex::runtime {

Result<VkOwner<VkShaderModule>> create_shader(const Context& ctx, std::span<const uint32_t> spirv,
                                              const std::string& name);

struct BindingSpec {
  uint32_t binding;
  VkDescriptorType type;
  VkShaderStageFlags stages;
};
Result<VkOwner<VkDescriptorSetLayout>> create_set_layout(const Context& ctx, std::span<const BindingSpec> bindings,
                                                         const std::string& name);
// A pool sized for exactly one set of `bindings`, and that set.
struct DescriptorSet {
  VkOwner<VkDescriptorPool> pool;
  VkDescriptorSet set = VK_NULL_HANDLE;
};
Result<DescriptorSet> allocate_set(const Context& ctx, VkDescriptorSetLayout layout, std::span<const BindingSpec> bindings,
                                   const std::string& name);

// The whole buffer, or `range` bytes from `offset`.
void write_buffer(const Context& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkBuffer buffer,
                  uint64_t offset = 0, uint64_t range = VK_WHOLE_SIZE);
void write_image(const Context& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkImageView view,
                 VkSampler sampler, VkImageLayout layout);

// A compute pipeline with one descriptor set of `bindings` and `push_bytes`
// of push constants; `spec` are uint32 specialization constants 0, 1, ...
struct ComputePipeline {
  VkOwner<VkDescriptorSetLayout> set_layout;
  VkOwner<VkPipelineLayout> layout;
  VkOwner<VkPipeline> pipeline;
};
Result<ComputePipeline> create_compute_pipeline(const Context& ctx, std::span<const BindingSpec> bindings,
                                                std::span<const uint32_t> spirv, std::span<const uint32_t> spec,
                                                uint32_t push_bytes, const std::string& name);

}  // namespace wtex::runtime
