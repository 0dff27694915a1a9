#include "runtime/decode_resources.h"

#include <algorithm>

#include "common/decode/block_decoder.h"
#include "shaders/decode_layout.h"

namespace wtex::runtime {

namespace {
constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
}  // namespace

std::vector<BindingSpec> decode_bindings(std::initializer_list<BindingSpec> own) {
  std::vector<BindingSpec> b = {{WTEX_DECODE_BLOCKS, kStorage, kCompute},
                                {WTEX_DECODE_ENTRIES, kStorage, kCompute},
                                {WTEX_DECODE_LIMITS, kStorage, kCompute},
                                {WTEX_DECODE_ROW, kStorage, kCompute},
                                {WTEX_DECODE_ORIGINS, kStorage, kCompute},
                                {WTEX_DECODE_ATLAS_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kCompute}};
  b.insert(b.end(), own.begin(), own.end());
  return b;
}

void write_common_bindings(const Context& ctx, VkDescriptorSet set, const GpuContainer& gpu, VkBuffer blocks,
                           VkBuffer limits, VkBuffer row) {
  write_buffer(ctx, set, WTEX_DECODE_BLOCKS, kStorage, blocks);
  write_buffer(ctx, set, WTEX_DECODE_ENTRIES, kStorage, gpu.entries.buffer);
  write_buffer(ctx, set, WTEX_DECODE_LIMITS, kStorage, limits);
  write_buffer(ctx, set, WTEX_DECODE_ROW, kStorage, row);
  write_buffer(ctx, set, WTEX_DECODE_ORIGINS, kStorage, gpu.origins.buffer);
  write_image(ctx, set, WTEX_DECODE_ATLAS_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, gpu.residual.view, VK_NULL_HANDLE,
              VK_IMAGE_LAYOUT_GENERAL);
}

Result<Buffer> create_decode_buffer(const Context& ctx, uint64_t bytes, const std::string& name) {
  return create_buffer(ctx, std::max<uint64_t>(16, bytes),
                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, name);
}

Result<std::vector<uint32_t>> upload_budget_limits(const Context& ctx, const container::CoefficientsView& view,
                                                   uint32_t block_count, double fraction, const Buffer& limits) {
  if (!(fraction > 0 && fraction <= 1)) return make_error(ErrorCode::InvalidArgument, "--budget must be in (0, 1]");
  std::vector<uint32_t> out(block_count);
  for (uint32_t b = 0; b < block_count; ++b) out[b] = decode::budget_entry_count(view.block(b).entry_count, fraction);
  if (!out.empty()) WTEX_TRY(update_buffer(ctx, limits, as_bytes(out), "budget limits"));
  return out;
}

void barrier_after_decode(VkCommandBuffer cb, const GpuContainer& gpu) {
  image_barrier(cb, gpu.residual.image, gpu.residual.layers, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL,
                VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT,
                VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT);
  if (gpu.residual_aliased)  // the texels were written through the aliasing buffer
    memory_barrier(cb, VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT,
                   VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                   VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT);
}

}  // namespace wtex::runtime
