#include "runtime/mallat_decoder.h"

#include <chrono>

#include "runtime/decode_resources.h"
#include "shaders/decode_layout.h"
#include "wtex_shaders/residual_decode_comp.h"

namespace wtex::runtime {

namespace {
std::vector<BindingSpec> mallat_bindings() {
  return decode_bindings({{WTEX_MALLAT_ATLAS_TEXELS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}});
}
}  // namespace

Result<std::unique_ptr<MallatDecoder>> MallatDecoder::create(const Context& ctx, const GpuContainer& gpu,
                                                             const container::ContainerView& c) {
  if (c.atlas.mixed_sizes())
    return make_error(ErrorCode::Unsupported, "Mallat blocks of mixed patch sizes have no GPU decode; encode with "
                                              "the separable decomposition");
  std::unique_ptr<MallatDecoder> d(new MallatDecoder(ctx, gpu));
  d->view_ = &*c.coefficients;
  auto lb = create_decode_buffer(ctx, uint64_t(gpu.block_count) * 4, "budget limits");
  if (!lb) return lb.error();
  d->limits_ = std::move(lb.value());
  auto t = SynthesisTable::make(*c.coefficients, c.atlas.patch_size);
  if (!t) return t.error();
  d->table_ = std::move(t.value());
  const uint64_t table_bytes = d->table_->coefficient_count() * c.atlas.patch_size * c.atlas.patch_size * sizeof(float);
  // Over one binding's range the table would have to be split by coefficient rows.
  if (table_bytes > ctx.max_binding_bytes())
    return make_error(ErrorCode::LimitExceeded, "the synthesis table needs " + std::to_string(table_bytes) +
                                                    " bytes, above one storage binding's " +
                                                    std::to_string(ctx.max_binding_bytes()));
  auto tb = create_decode_buffer(ctx, table_bytes, "synthesis table");
  if (!tb) return tb.error();
  d->table_buffer_ = std::move(tb.value());
  WTEX_TRY(d->create_pipeline(c));
  WTEX_TRY(d->set_budget(1.0));
  return d;
}

Status MallatDecoder::create_pipeline(const container::ContainerView& c) {
  // The patch size sets the texel loop of each workgroup; the entry encoding
  // how values are read; the atlas layout how texels are written.
  const bool quantized = c.coefficients->encoding() != container::EntryEncoding::Float32;
  const uint32_t spec[3] = {c.atlas.patch_size, quantized ? 1u : 0u, gpu_.residual_aliased ? 1u : 0u};
  const std::vector<BindingSpec> bindings = mallat_bindings();
  auto p = create_compute_pipeline(ctx_, bindings, residual_decode_comp, spec, sizeof(gpu::DecodePush), "mallat decode");
  if (!p) return p.error();
  pipeline_ = std::move(p.value());
  auto set = allocate_set(ctx_, pipeline_.set_layout, bindings, "mallat decode");
  if (!set) return set.error();
  set_ = std::move(set.value());
  write_common_bindings(ctx_, set_.set, gpu_, gpu_.blocks.buffer, limits_.buffer, table_buffer_.buffer);
  // The shader writes the texels only with ATLAS_BUFFER: slot 0's window.
  if (gpu_.residual_aliased)
    write_buffer(ctx_, set_.set, WTEX_MALLAT_ATLAS_TEXELS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                 gpu_.residual_texels.buffer, gpu_.residual_base_bytes, gpu_.residual_window_bytes);
  else
    write_buffer(ctx_, set_.set, WTEX_MALLAT_ATLAS_TEXELS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, table_buffer_.buffer);
  const container::IndexLayout& il = c.coefficients->index_layout();
  push_.block_count = gpu_.block_count;
  push_.x_bits = il.x_bits;
  push_.y_bits = il.y_bits;
  push_.y_length = il.y_length;
  push_.sample_count = static_cast<uint32_t>(il.sample_count);
  push_.quantized = quantized ? 1u : 0u;
  push_.row_pitch = gpu_.residual_row_pitch;
  return ok_status();
}

Status MallatDecoder::set_budget(double fraction) {
  auto limits = upload_budget_limits(ctx_, *view_, gpu_.block_count, fraction, limits_);
  if (!limits) return limits.error();
  return ok_status();
}

Result<uint64_t> MallatDecoder::prepare(uint32_t slot, const std::vector<decode::GridWeight>& weights,
                                        const std::optional<std::vector<uint32_t>>&) {
  if (slot != 0)
    return make_error(ErrorCode::InvalidArgument,
                      "the Mallat decode writes atlas slot 0 only, not " + std::to_string(slot));
  const auto t0 = std::chrono::steady_clock::now();
  auto t = table_->view_table(weights);
  if (!t) return t.error();
  table_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  WTEX_TRY(update_buffer(ctx_, table_buffer_, as_bytes(t.value()), "synthesis table"));
  return uint64_t(gpu_.block_count);
}

void MallatDecoder::record_clear(VkCommandBuffer cb) const {
  VkClearColorValue zero{};
  VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0,
                                gpu_.residual_layers_per_slot()};  // slot 0, the one it writes
  // The previous frame's draw read the atlas; faces without blocks stay 0.
  image_barrier(cb, gpu_.residual.image, gpu_.residual.layers, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL,
                VK_ACCESS_SHADER_READ_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
  vkCmdClearColorImage(cb, gpu_.residual.image, VK_IMAGE_LAYOUT_GENERAL, &zero, 1, &range);
  image_barrier(cb, gpu_.residual.image, gpu_.residual.layers, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL,
                VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
  if (gpu_.residual_aliased)  // the shader writes over the cleared texels through the aliasing buffer
    memory_barrier(cb, VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                   VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
}

void MallatDecoder::record(VkCommandBuffer cb) const {
  record_clear(cb);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout, 0, 1, &set_.set, 0, nullptr);
  vkCmdPushConstants(cb, pipeline_.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push_), &push_);
  vkCmdDispatch(cb, gpu_.block_count, 1, 1);  // one workgroup per block
  barrier_after_decode(cb, gpu_);
}

}  // namespace wtex::runtime
