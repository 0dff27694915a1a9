#include "runtime/pipeline_util.h"

#include <map>

#include "runtime/vk_object.h"

namespace wtex::runtime {

Result<VkOwner<VkShaderModule>> create_shader(const Context& ctx, std::span<const uint32_t> spirv,
                                              const std::string& name) {
  VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  ci.codeSize = spirv.size() * sizeof(uint32_t);
  ci.pCode = spirv.data();
  VkShaderModule m;
  WTEX_VK(vkCreateShaderModule(ctx.device(), &ci, nullptr, &m), "vkCreateShaderModule");
  return own(ctx, m, name);
}

Result<VkOwner<VkDescriptorSetLayout>> create_set_layout(const Context& ctx, std::span<const BindingSpec> bindings,
                                                         const std::string& name) {
  std::vector<VkDescriptorSetLayoutBinding> b;
  for (const BindingSpec& s : bindings) b.push_back({s.binding, s.type, 1, s.stages, nullptr});
  VkDescriptorSetLayoutCreateInfo ci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  ci.bindingCount = static_cast<uint32_t>(b.size());
  ci.pBindings = b.data();
  VkDescriptorSetLayout l;
  WTEX_VK(vkCreateDescriptorSetLayout(ctx.device(), &ci, nullptr, &l), "vkCreateDescriptorSetLayout");
  return own(ctx, l, name);
}

Result<DescriptorSet> allocate_set(const Context& ctx, VkDescriptorSetLayout layout, std::span<const BindingSpec> bindings,
                                   const std::string& name) {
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
  DescriptorSet out;
  out.pool = own(ctx, pool, name + " pool");
  VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = pool;
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &layout;
  WTEX_VK(vkAllocateDescriptorSets(ctx.device(), &ai, &out.set), "vkAllocateDescriptorSets");
  name_object(ctx, VK_OBJECT_TYPE_DESCRIPTOR_SET, out.set, name);  // freed with its pool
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

Result<ComputePipeline> create_compute_pipeline(const Context& ctx, std::span<const BindingSpec> bindings,
                                                std::span<const uint32_t> spirv, std::span<const uint32_t> spec,
                                                uint32_t push_bytes, const std::string& name) {
  ComputePipeline out;
  auto sl = create_set_layout(ctx, bindings, name + " set layout");
  if (!sl) return sl.error();
  out.set_layout = std::move(sl.value());
  VkPushConstantRange pr{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes};
  VkPipelineLayoutCreateInfo li{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  VkDescriptorSetLayout setl = out.set_layout;
  li.setLayoutCount = 1;
  li.pSetLayouts = &setl;
  li.pushConstantRangeCount = 1;
  li.pPushConstantRanges = &pr;
  VkPipelineLayout pl;
  WTEX_VK(vkCreatePipelineLayout(ctx.device(), &li, nullptr, &pl), "vkCreatePipelineLayout");
  out.layout = own(ctx, pl, name + " pipeline layout");
  auto sm = create_shader(ctx, spirv, name + " shader");
  if (!sm) return sm.error();
  std::vector<VkSpecializationMapEntry> me(spec.size());
  for (uint32_t i = 0; i < me.size(); ++i) me[i] = {i, uint32_t(i * sizeof(uint32_t)), sizeof(uint32_t)};
  VkSpecializationInfo si{uint32_t(me.size()), me.data(), spec.size_bytes(), spec.data()};
  VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  ci.stage.module = sm.value();
  ci.stage.pName = "main";
  ci.stage.pSpecializationInfo = &si;
  ci.layout = pl;
  VkPipeline p;
  WTEX_VK(vkCreateComputePipelines(ctx.device(), VK_NULL_HANDLE, 1, &ci, nullptr, &p), "vkCreateComputePipelines");
  out.pipeline = own(ctx, p, name + " pipeline");
  return out;
}

}  // namespace wtex::runtime
