#include "runtime/residual_decoder.h"

#include <algorithm>
#include <chrono>
#include <cstring>

#include "common/decode/block_decoder.h"
#include "runtime/pipeline_util.h"
#include "shaders/runtime_layout.h"
#include "wtex_shaders/residual_decode_comp.h"

namespace wtex::runtime {

namespace {
constexpr BindingSpec kBindings[] = {
    {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
    {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
    {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
    {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
    {4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
    {5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
};
}  // namespace

Result<std::unique_ptr<ResidualDecoder>> ResidualDecoder::create(const Context& ctx, const GpuContainer& gpu,
                                                                 const container::ContainerView& c) {
  if (!c.coefficients) return make_error(ErrorCode::InvalidArgument, "the container has no coefficient blocks");
  std::unique_ptr<ResidualDecoder> d(new ResidualDecoder(ctx, gpu));
  d->view_ = &*c.coefficients;
  auto t = SynthesisTable::make(*c.coefficients, c.atlas.patch_size);
  if (!t) return t.error();
  d->table_ = std::move(t.value());
  const uint64_t table_bytes = d->table_->coefficient_count() * c.atlas.patch_size * c.atlas.patch_size * sizeof(float);
  // Over one binding's range the table would have to be split by coefficient rows.
  if (table_bytes > kMaxBindingBytes)
    return make_error(ErrorCode::LimitExceeded, "the synthesis table needs " + std::to_string(table_bytes) +
                                                    " bytes, above one binding's 128 MiB");
  auto tb = create_buffer(ctx, table_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                          VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (!tb) return tb.error();
  d->table_buffer_ = std::move(tb.value());
  auto lb = create_buffer(ctx, std::max<uint64_t>(16, uint64_t(gpu.block_count) * 4),
                          VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                          VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (!lb) return lb.error();
  d->limits_ = std::move(lb.value());

  auto sl = create_set_layout(ctx, kBindings);
  if (!sl) return sl.error();
  d->set_layout_ = std::move(sl.value());
  VkPushConstantRange pr{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(gpu::DecodePush)};
  VkPipelineLayoutCreateInfo li{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  VkDescriptorSetLayout setl = d->set_layout_;
  li.setLayoutCount = 1;
  li.pSetLayouts = &setl;
  li.pushConstantRangeCount = 1;
  li.pPushConstantRanges = &pr;
  VkPipelineLayout pl;
  WTEX_VK(vkCreatePipelineLayout(ctx.device(), &li, nullptr, &pl), "vkCreatePipelineLayout");
  VkDevice dev = ctx.device();
  d->layout_ = VkOwner<VkPipelineLayout>(pl, [dev](VkPipelineLayout h) { vkDestroyPipelineLayout(dev, h, nullptr); });

  auto sm = create_shader(ctx, residual_decode_comp);
  if (!sm) return sm.error();
  // The patch size sets the texel loop of each workgroup; the entry encoding
  // how values are read.
  const uint32_t spec[2] = {c.atlas.patch_size,
                            c.coefficients->encoding() != container::EntryEncoding::Float32 ? 1u : 0u};
  VkSpecializationMapEntry me[2] = {{0, 0, sizeof(uint32_t)}, {1, sizeof(uint32_t), sizeof(uint32_t)}};
  VkSpecializationInfo si{2, me, sizeof(spec), spec};
  VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  ci.stage.module = sm.value();
  ci.stage.pName = "main";
  ci.stage.pSpecializationInfo = &si;
  ci.layout = pl;
  VkPipeline p;
  WTEX_VK(vkCreateComputePipelines(dev, VK_NULL_HANDLE, 1, &ci, nullptr, &p), "vkCreateComputePipelines");
  d->pipeline_ = VkOwner<VkPipeline>(p, [dev](VkPipeline h) { vkDestroyPipeline(dev, h, nullptr); });

  auto set = allocate_set(ctx, d->set_layout_, kBindings);
  if (!set) return set.error();
  d->pool_ = std::move(set->pool);
  d->set_ = set->set;
  write_buffer(ctx, d->set_, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, gpu.blocks.buffer);
  write_buffer(ctx, d->set_, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, gpu.entries.buffer);
  write_buffer(ctx, d->set_, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, d->limits_.buffer);
  write_buffer(ctx, d->set_, 3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, d->table_buffer_.buffer);
  write_buffer(ctx, d->set_, 4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, gpu.origins.buffer);
  write_image(ctx, d->set_, 5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, gpu.residual.view, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);

  const container::IndexLayout& il = c.coefficients->index_layout();
  gpu::DecodePush push{};
  push.block_count = gpu.block_count;
  push.x_bits = il.x_bits;
  push.y_bits = il.y_bits;
  push.y_length = il.y_length;
  push.sample_count = static_cast<uint32_t>(il.sample_count);
  push.quantized = c.coefficients->encoding() != container::EntryEncoding::Float32 ? 1u : 0u;
  static_assert(sizeof(push) == sizeof(d->push_));
  std::memcpy(d->push_, &push, sizeof(push));
  WTEX_TRY(d->set_budget(1.0));
  return d;
}

Status ResidualDecoder::set_budget(double fraction) {
  if (!(fraction > 0 && fraction <= 1)) return make_error(ErrorCode::InvalidArgument, "--budget must be in (0, 1]");
  std::vector<uint32_t> limits(gpu_.block_count);
  for (uint32_t b = 0; b < gpu_.block_count; ++b) limits[b] = decode::budget_entry_count(view_->block(b).entry_count, fraction);
  if (limits.empty()) return ok_status();
  return update_buffer(ctx_, limits_, as_bytes(limits));
}

Status ResidualDecoder::set_view(const std::vector<decode::GridWeight>& weights) {
  const auto t0 = std::chrono::steady_clock::now();
  auto t = table_->view_table(weights);
  if (!t) return t.error();
  table_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return update_buffer(ctx_, table_buffer_, as_bytes(t.value()));
}

void ResidualDecoder::record(VkCommandBuffer cb) const {
  VkClearColorValue zero{};
  VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 3};
  // The previous frame's draw read the atlas; faces without blocks stay 0.
  image_barrier(cb, gpu_.residual.image, 3, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL, VK_ACCESS_SHADER_READ_BIT,
                VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                VK_PIPELINE_STAGE_TRANSFER_BIT);
  vkCmdClearColorImage(cb, gpu_.residual.image, VK_IMAGE_LAYOUT_GENERAL, &zero, 1, &range);
  image_barrier(cb, gpu_.residual.image, 3, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL,
                VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set_, 0, nullptr);
  vkCmdPushConstants(cb, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push_), push_);
  vkCmdDispatch(cb, gpu_.block_count, 1, 1);  // one workgroup per block
  image_barrier(cb, gpu_.residual.image, 3, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL, VK_ACCESS_SHADER_WRITE_BIT,
                VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT);
}

}  // namespace wtex::runtime
