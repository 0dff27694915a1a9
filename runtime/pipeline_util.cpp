#include "runtime/pipeline_util.h"

#include <map>

namespace wtex::runtime {

Result<VkOwner<VkShaderModule>> create_shader(const Context& ctx, std::span<const uint32_t> spirv) {
  VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  ci.codeSize = spirv.size() * sizeof(uint32_t);
  ci.pCode = spirv.data();
  VkShaderModule m;
  WTEX_VK(vkCreateShaderModule(ctx.device(), &ci, nullptr, &m), "vkCreateShaderModule");
  VkDevice d = ctx.device();
  return VkOwner<VkShaderModule>(m, [d](VkShaderModule h) { vkDestroyShaderModule(d, h, nullptr); });
}

Result<VkOwner<VkDescriptorSetLayout>> create_set_layout(const Context& ctx, std::span<const BindingSpec> bindings) {
  std::vector<VkDescriptorSetLayoutBinding> b;
  for (const BindingSpec& s : bindings) b.push_back({s.binding, s.type, 1, s.stages, nullptr});
  VkDescriptorSetLayoutCreateInfo ci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  ci.bindingCount = static_cast<uint32_t>(b.size());
  ci.pBindings = b.data();
  VkDescriptorSetLayout l;
  WTEX_VK(vkCreateDescriptorSetLayout(ctx.device(), &ci, nullptr, &l), "vkCreateDescriptorSetLayout");
  VkDevice d = ctx.device();
  return VkOwner<VkDescriptorSetLayout>(l, [d](VkDescriptorSetLayout h) { vkDestroyDescriptorSetLayout(d, h, nullptr); });
}

Result<DescriptorSet> allocate_set(const Context& ctx, VkDescriptorSetLayout layout, std::span<const BindingSpec> bindings) {
  std::map<VkDescriptorType, uint32_t> counts;
  for (const BindingSpec& s : bindings) ++counts[s.type];
  std::vector<VkDescriptorPoolSize> sizes;
  for (auto [t, n] : counts) sizes.push_back({t, n});
  VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pi.maxSets = 1;
  pi.poolSizeCount = static_cast<uint32_t>(sizes.size());
  pi.pPoolSizes = sizes.data();
  VkDescriptorPool pool;
  WTEX_VK(vkCreateDescriptorPool(ctx.device(), &pi, nullptr, &pool), "vkCreateDescriptorPool");
  VkDevice d = ctx.device();
  DescriptorSet out;
  out.pool = VkOwner<VkDescriptorPool>(pool, [d](VkDescriptorPool h) { vkDestroyDescriptorPool(d, h, nullptr); });
  VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = pool;
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &layout;
  WTEX_VK(vkAllocateDescriptorSets(d, &ai, &out.set), "vkAllocateDescriptorSets");
  return out;
}

void write_buffer(const Context& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkBuffer buffer,
                  uint64_t offset, uint64_t range) {
  VkDescriptorBufferInfo bi{buffer, offset, range};
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set;
  w.dstBinding = binding;
  w.descriptorCount = 1;
  w.descriptorType = type;
  w.pBufferInfo = &bi;
  vkUpdateDescriptorSets(ctx.device(), 1, &w, 0, nullptr);
}

void write_image(const Context& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkImageView view,
                 VkSampler sampler, VkImageLayout layout) {
  VkDescriptorImageInfo ii{sampler, view, layout};
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set;
  w.dstBinding = binding;
  w.descriptorCount = 1;
  w.descriptorType = type;
  w.pImageInfo = &ii;
  vkUpdateDescriptorSets(ctx.device(), 1, &w, 0, nullptr);
}

}  // namespace wtex::runtime
