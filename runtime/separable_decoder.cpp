#include "runtime/separable_decoder.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstring>
#include <numeric>

#include "common/container/format.h"
#include "common/decode/block_decoder.h"
#include "runtime/decode_resources.h"
#include "runtime/grouped_entries.h"
#include "shaders/decode_layout.h"
#include "wtex_shaders/patch_decode_comp.h"
#include "wtex_shaders/patch_decode_m16_l33_t4_comp.h"
#include "wtex_shaders/patch_decode_m8_l33_t4_comp.h"

namespace wtex::runtime {

namespace {
constexpr uint64_t kBlockRecordBytes = sizeof(container::BlockRecord);
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;

// The separable decode's own bindings after the common ones.
std::vector<BindingSpec> separable_bindings() {
  constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
  return decode_bindings({{WTEX_SEPARABLE_DECODE_LIST, kStorage, kCompute},
                          {WTEX_SEPARABLE_SAMPLE_OFFSETS, kStorage, kCompute},
                          {WTEX_SEPARABLE_GROUPED_ENTRIES, kStorage, kCompute},
                          {WTEX_SEPARABLE_GROUPED_HALF, kStorage, kCompute},
                          // The packed atlas's texels, one slot's window at a
                          // time (the dynamic offset picks the slot: record()).
                          {WTEX_SEPARABLE_ATLAS_TEXELS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC, kCompute}});
}

// Unrolled builds of patch_decode.comp (runtime/CMakeLists.txt): the patch
// stays in registers. Other shapes use the generic loop build.
struct PatchVariant {
  uint32_t m, levels_x, levels_y, taps;
  std::span<const uint32_t> spirv;
};
const PatchVariant kPatchVariants[] = {
    {16, 3, 3, 4, patch_decode_m16_l33_t4_comp},
    {8, 3, 3, 4, patch_decode_m8_l33_t4_comp},
};

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

Result<std::unique_ptr<SeparableDecoder>> SeparableDecoder::create(const Context& ctx, const GpuContainer& gpu,
                                                                   const container::ContainerView& c,
                                                                   const DecoderOptions& options) {
  std::unique_ptr<SeparableDecoder> d(new SeparableDecoder(ctx, gpu));
  d->view_ = &*c.coefficients;
  d->precision_ = options.precision;
  d->grouped_ = options.group_by_sample;
  const uint64_t device_bytes = ctx.max_binding_bytes();
  d->binding_bytes_ = options.binding_bytes > 0 ? std::min(options.binding_bytes, device_bytes) : device_bytes;
  auto r = SampleSynthesis::make(*c.coefficients, c.atlas.patch_size);
  if (!r) return r.error();
  d->row_ = std::move(r.value());
  const bool fp16 = options.precision == DecodePrecision::Fp16;
  if (fp16 && !d->grouped_)
    return make_error(ErrorCode::Unsupported, "--precision fp16 needs entries grouped by sample; use fp32");
  const container::IndexLayout& layout = c.coefficients->index_layout();
  // The position's bits above 16 would be lost (pack_fp16_entry).
  if (fp16 && layout.x_bits + layout.y_bits > 16)
    return make_error(ErrorCode::Unsupported, "--precision fp16 packs the patch position in 16 bits; patch " +
                                                  std::to_string(c.atlas.patch_size) + " needs more; use fp32");
  WTEX_TRY(d->create_buffers());
  if (d->grouped_) WTEX_TRY(d->create_chunks());
  WTEX_TRY(d->create_pipelines(c));
  WTEX_TRY(d->create_sets());
  WTEX_TRY(d->set_decode_list(std::nullopt));
  WTEX_TRY(d->set_budget(1.0));
  return d;
}

Status SeparableDecoder::create_buffers() {
  auto lb = create_decode_buffer(ctx_, uint64_t(gpu_.block_count) * 4, "budget limits");
  if (!lb) return lb.error();
  limits_ = std::move(lb.value());
  // The row (S floats) or, grouped, its nonzero (sample, weight) pairs (2S uints).
  auto rb = create_decode_buffer(ctx_, uint64_t(row_->sample_count()) * 2 * sizeof(uint32_t), "synthesis row");
  if (!rb) return rb.error();
  row_buffer_ = std::move(rb.value());
  auto dl = create_decode_buffer(ctx_, uint64_t(gpu_.block_count) * 4, "decode list");
  if (!dl) return dl.error();
  decode_list_ = std::move(dl.value());
  return ok_status();
}

Status SeparableDecoder::create_chunks() {
  // fp32: (index, value) as stored, 8 bytes per entry; fp16: 4 bytes. Each
  // block has S + 1 offsets. Planned at the full budget: every budget's
  // prefix fits the same chunks.
  const uint32_t entry_bytes = precision_ == DecodePrecision::Fp16 ? 4 : 8;
  const uint64_t offset_bytes = (uint64_t(row_->sample_count()) + 1) * sizeof(uint32_t);
  // A chunk also binds its blocks' records (one binding): it fits when the
  // larger of the two per-block costs does.
  const uint64_t per_block_bytes = std::max<uint64_t>(offset_bytes, kBlockRecordBytes);
  std::vector<uint32_t> counts(gpu_.block_count);
  for (uint32_t b = 0; b < gpu_.block_count; ++b) counts[b] = view_->block(b).entry_count;
  auto plan = plan_entry_chunks(counts, entry_bytes, per_block_bytes, binding_bytes_);
  if (!plan) return plan.error();
  chunk_plan_ = plan.value();
  chunks_.resize(plan->size());
  for (size_t k = 0; k < chunks_.size(); ++k) {
    Chunk& ch = chunks_[k];
    const EntryChunk& span = chunk_plan_[k];
    const uint32_t n = span.end_block - span.first_block;
    const std::string name = "chunk " + std::to_string(k) + " ";
    auto bb = upload_buffer(ctx_, view_->block_table_bytes().subspan(size_t(span.first_block) * kBlockRecordBytes,
                                                                     size_t(n) * kBlockRecordBytes),
                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, name + "block records");
    if (!bb) return bb.error();
    ch.blocks = std::move(bb.value());
    auto ob = create_decode_buffer(ctx_, n * offset_bytes, name + "sample offsets");
    if (!ob) return ob.error();
    ch.sample_offsets = std::move(ob.value());
    auto eb = create_decode_buffer(ctx_, span.max_entries * entry_bytes, name + "grouped entries");
    if (!eb) return eb.error();
    ch.grouped_entries = std::move(eb.value());
  }
  return ok_status();
}

// One pass per patch side present, largest first; each block joins the
// pass of its face's side.
Status SeparableDecoder::create_pipelines(const container::ContainerView& c) {
  std::vector<uint32_t> sides{c.atlas.patch_size};
  if (c.atlas.mixed_sizes()) {
    sides.clear();
    for (uint32_t m = c.atlas.patch_size; m >= 2; m /= 2)
      for (uint32_t f = 0; f < c.atlas.face_count(); ++f)
        if (c.atlas.side(f) == m) {
          sides.push_back(m);
          break;
        }
    block_pass_.resize(gpu_.block_count);
    for (uint32_t b = 0; b < gpu_.block_count; ++b) {
      const uint32_t m = c.atlas.side(view_->block(b).face);  // the reader checked face < face_count
      block_pass_[b] = static_cast<uint8_t>(std::find(sides.begin(), sides.end(), m) - sides.begin());
    }
  }
  unrolled_ = true;
  for (uint32_t m : sides) WTEX_TRY(create_pipeline(c, m));
  return ok_status();
}

Status SeparableDecoder::create_pipeline(const container::ContainerView& c, uint32_t side) {
  const wavelet::FilterBank& bank = wavelet::filter_bank(row_->wavelet());
  if (bank.length > 8) return make_error(ErrorCode::Unsupported, "filters longer than 8 taps");
  uint32_t levels_x = uint32_t(row_->levels_x()), levels_y = uint32_t(row_->levels_y());
  if (c.atlas.mixed_sizes()) {
    // A smaller side has min(section levels, log2 m) (BlockDecoder::with_patch_side).
    auto spatial = decode::patch_side_levels(row_->levels_x(), c.atlas.patch_size, side);
    if (!spatial) return spatial.error();
    if (row_->levels_x() != row_->levels_y())
      return make_error(ErrorCode::Unsupported, "mixed patch sides need the same levels on x and y");
    levels_x = levels_y = uint32_t(*spatial);
  }
  const bool fp16 = precision_ == DecodePrecision::Fp16;
  const uint32_t spec[8] = {side, levels_x, levels_y, uint32_t(bank.length),
                            c.coefficients->encoding() != container::EntryEncoding::Float32 ? 1u : 0u,
                            grouped_ ? 1u : 0u, fp16 ? 1u : 0u, gpu_.residual_aliased ? 1u : 0u};
  std::span<const uint32_t> spirv = patch_decode_comp;
  bool unrolled = false;
  for (const PatchVariant& v : kPatchVariants)
    if (v.m == spec[0] && v.levels_x == spec[1] && v.levels_y == spec[2] && v.taps == spec[3]) {
      spirv = v.spirv;
      unrolled = true;
    }
  unrolled_ = unrolled_ && unrolled;
  const std::vector<BindingSpec> bindings = separable_bindings();
  auto p = create_compute_pipeline(ctx_, bindings, spirv, spec, sizeof(gpu::PatchDecodePush), "separable decode");
  if (!p) return p.error();
  SidePass pass;
  pass.side = side;
  pass.pipeline = std::move(p.value());
  passes_.push_back(std::move(pass));
  const container::IndexLayout& il = c.coefficients->index_layout();
  push_.x_bits = il.x_bits;
  push_.y_bits = il.y_bits;
  push_.sample_count = row_->sample_count();
  push_.row_pitch = gpu_.residual_row_pitch;
  float lo[8] = {}, hi[8] = {};
  for (int k = 0; k < bank.length; ++k) {
    lo[k] = static_cast<float>(bank.dec_lo[k]);
    hi[k] = static_cast<float>(bank.dec_hi[k]);
  }
  std::memcpy(push_.dec_lo, lo, sizeof(lo));
  std::memcpy(push_.dec_hi, hi, sizeof(hi));
  return ok_status();
}

Status SeparableDecoder::create_sets() {
  if (!grouped_) {
    auto set = make_set(nullptr);
    if (!set) return set.error();
    set_ = std::move(set.value());
    return ok_status();
  }
  for (Chunk& k : chunks_) {
    auto set = make_set(&k);
    if (!set) return set.error();
    k.set = std::move(set.value());
  }
  return ok_status();
}

Result<DescriptorSet> SeparableDecoder::make_set(const Chunk* chunk) const {
  const std::vector<BindingSpec> bindings = separable_bindings();
  // Every pass's pipeline has the same set layout (the same bindings), so
  // one set serves them all.
  auto set = allocate_set(ctx_, passes_.front().pipeline.set_layout, bindings,
                          chunk ? "separable decode chunk" : "separable decode (raw entries)");
  if (!set) return set.error();
  VkDescriptorSet ds = set->set;
  // Grouped: the chunk's own block records (patch_decode.comp reads them
  // from block_base), so the block table never has to fit one binding.
  write_common_bindings(ctx_, ds, gpu_, chunk ? VkBuffer(chunk->blocks.buffer) : VkBuffer(gpu_.blocks.buffer),
                        limits_.buffer, row_buffer_.buffer);
  write_buffer(ctx_, ds, WTEX_SEPARABLE_DECODE_LIST, kStorage, decode_list_.buffer);
  // Without grouping the shader never reads the grouped bindings, and it
  // reads only one of the fp32 and fp16 entries; the others still need a buffer.
  const bool fp16 = precision_ == DecodePrecision::Fp16;
  const VkBuffer placeholder = decode_list_.buffer;
  write_buffer(ctx_, ds, WTEX_SEPARABLE_SAMPLE_OFFSETS, kStorage,
               chunk ? VkBuffer(chunk->sample_offsets.buffer) : placeholder);
  write_buffer(ctx_, ds, WTEX_SEPARABLE_GROUPED_ENTRIES, kStorage,
               chunk && !fp16 ? VkBuffer(chunk->grouped_entries.buffer) : placeholder);
  write_buffer(ctx_, ds, WTEX_SEPARABLE_GROUPED_HALF, kStorage,
               chunk && fp16 ? VkBuffer(chunk->grouped_entries.buffer) : placeholder);
  // The shader writes the texels only with ATLAS_BUFFER: one slot's
  // window, from slot 0 plus the dynamic offset.
  if (gpu_.residual_aliased)
    write_buffer(ctx_, ds, WTEX_SEPARABLE_ATLAS_TEXELS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC,
                 gpu_.residual_texels.buffer, gpu_.residual_base_bytes, gpu_.residual_window_bytes);
  else
    write_buffer(ctx_, ds, WTEX_SEPARABLE_ATLAS_TEXELS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC, placeholder);
  return set;
}

std::string SeparableDecoder::describe() const {
  return std::string("separable (") + (unrolled_ ? "unrolled" : "loop") + ", " +
         (grouped_ ? "grouped" : "raw entries") + (precision_ == DecodePrecision::Fp16 ? ", fp16" : "") +
         (chunks_.size() > 1 ? ", " + std::to_string(chunks_.size()) + " bindings" : "") + ")";
}

Status SeparableDecoder::set_budget(double fraction) {
  // The viewer sets its budget after create() set the full one: at the same
  // fraction, regrouping a million-face container's entries again took
  // a fifth of its open.
  if (budget_ && *budget_ == fraction) return ok_status();
  budget_.reset();
  auto limits = upload_budget_limits(ctx_, *view_, gpu_.block_count, fraction, limits_);
  if (!limits) return limits.error();
  if (grouped_ && !limits->empty()) WTEX_TRY(group_entries(limits.value()));
  budget_ = fraction;
  return ok_status();
}

Status SeparableDecoder::group_entries(const std::vector<uint32_t>& limits) {
  // Once per budget, O(entries + B S): the view's decode then reads only
  // the samples its row uses.
  uint64_t clamped = 0;
  for (size_t k = 0; k < chunks_.size(); ++k) {
    const GroupedChunk g = group_chunk_entries(*view_, chunk_plan_[k], limits, row_->sample_count(),
                                               precision_ == DecodePrecision::Fp16);
    WTEX_TRY(update_buffer(ctx_, chunks_[k].sample_offsets, as_bytes(g.offsets), "sample offsets"));
    if (!g.entries.empty()) WTEX_TRY(update_buffer(ctx_, chunks_[k].grouped_entries, as_bytes(g.entries), "grouped entries"));
    clamped += g.fp16_clamped;
  }
  fp16_clamped_ = clamped;
  return ok_status();
}

Result<uint64_t> SeparableDecoder::prepare(uint32_t slot, const std::vector<decode::GridWeight>& weights,
                                           const std::optional<std::vector<uint32_t>>& blocks) {
  if (slot >= kResidualSlots)
    return make_error(ErrorCode::InvalidArgument, "residual atlas slot " + std::to_string(slot) + " does not exist");
  push_.layer_base = 3 * slot;  // tiled atlas
  slot_ = slot;                 // packed atlas: the window record() binds
  // A list the buffer already holds (every block, sample after sample in
  // decode_all_samples) is not uploaded again.
  if (!list_uploaded_ || uploaded_list_ != blocks) WTEX_TRY(set_decode_list(blocks));
  WTEX_TRY(set_view(weights));
  return uint64_t(decode_count_);
}

std::vector<uint32_t> SeparableDecoder::order_for_passes(std::vector<uint32_t> list) {
  // Each pass's blocks are contiguous in the list, and within a pass (when
  // grouped) each chunk's: one dispatch per (pass, chunk).
  std::vector<uint32_t> ordered;
  ordered.reserve(list.size());
  for (size_t p = 0; p < passes_.size(); ++p) {
    std::vector<uint32_t> mine;
    for (uint32_t b : list)
      if (block_pass_.empty() || block_pass_[b] == p) mine.push_back(b);
    SidePass& pass = passes_[p];
    pass.list_begin = static_cast<uint32_t>(ordered.size());
    pass.chunk_begin.clear();
    if (grouped_) {
      ChunkedList split = split_by_chunk(chunk_plan_, mine);
      mine = std::move(split.list);
      for (uint32_t k : split.begin) pass.chunk_begin.push_back(pass.list_begin + k);
    }
    ordered.insert(ordered.end(), mine.begin(), mine.end());
    pass.list_end = static_cast<uint32_t>(ordered.size());
  }
  return ordered;
}

Status SeparableDecoder::set_decode_list(const std::optional<std::vector<uint32_t>>& blocks) {
  list_uploaded_ = false;
  std::vector<uint32_t> list;
  if (blocks) {
    for (uint32_t b : *blocks)
      if (b >= gpu_.block_count)
        return make_error(ErrorCode::OutOfBounds, "block " + std::to_string(b) + " is not below " +
                                                      std::to_string(gpu_.block_count));
    list = *blocks;
  } else {
    list.resize(gpu_.block_count);
    std::iota(list.begin(), list.end(), 0u);
  }
  decode_count_ = static_cast<uint32_t>(list.size());
  list = order_for_passes(std::move(list));
  if (!list.empty()) WTEX_TRY(update_buffer(ctx_, decode_list_, as_bytes(list), "decode list"));
  uploaded_list_ = blocks;
  list_uploaded_ = true;
  return ok_status();
}

Status SeparableDecoder::set_view(const std::vector<decode::GridWeight>& weights) {
  const auto t0 = std::chrono::steady_clock::now();
  auto row = row_->view_row(weights);
  if (!row) return row.error();
  if (!grouped_) {
    table_ms_ = ms_since(t0);
    return update_buffer(ctx_, row_buffer_, as_bytes(row.value()), "synthesis row");
  }
  // Only the samples the row uses, as (sample, weight bits) pairs.
  std::vector<uint32_t> active;
  for (uint32_t si = 0; si < row->size(); ++si)
    if (row.value()[si] != 0.0f) active.insert(active.end(), {si, std::bit_cast<uint32_t>(row.value()[si])});
  push_.active_count = static_cast<uint32_t>(active.size() / 2);  // two uints per pair
  table_ms_ = ms_since(t0);
  if (active.empty()) return ok_status();
  return update_buffer(ctx_, row_buffer_, as_bytes(active), "synthesis row");
}

void SeparableDecoder::record(VkCommandBuffer cb) const {
  // Every decoded block overwrites its whole patch, and faces without a
  // block stay at the zero upload_container cleared them to: no clear.
  // The previous frame's draw (and read-back) must finish reading first.
  image_barrier(cb, gpu_.residual.image, gpu_.residual.layers, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL,
                VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
  if (gpu_.residual_aliased)  // the texels are written through the aliasing buffer
    memory_barrier(cb, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                   VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                   VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
  // The dynamic atlas-texels binding: the packed atlas's slot window
  // (alias_residual_texels checked that the layer pitch is a storage-buffer
  // offset the device allows and fits 32 bits with the window).
  const uint32_t window = gpu_.residual_aliased ? uint32_t(slot_ * gpu_.residual_layer_bytes) : 0u;
  // Workgroups for n blocks, rounded up (the group size is a nonzero constant).
  const auto groups = [](uint32_t n) { return (n + WTEX_PATCH_DECODE_GROUP_SIZE - 1) / WTEX_PATCH_DECODE_GROUP_SIZE; };
  // One pass per patch side, each with its own pipeline; the passes and
  // the chunks write disjoint patches, so no barrier between them.
  for (const SidePass& pass : passes_) {
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pass.pipeline.pipeline);
    gpu::PatchDecodePush push = push_;
    if (grouped_) {
      // One dispatch per chunk of blocks, with that chunk's entries bound.
      for (size_t k = 0; k < chunks_.size(); ++k) {
        const uint32_t n = pass.chunk_begin[k + 1] - pass.chunk_begin[k];
        if (n == 0) continue;
        push.block_count = n;
        push.list_base = pass.chunk_begin[k];
        push.block_base = chunk_plan_[k].first_block;
        vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pass.pipeline.layout, 0, 1, &chunks_[k].set.set, 1,
                                &window);
        vkCmdPushConstants(cb, pass.pipeline.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
        vkCmdDispatch(cb, groups(n), 1, 1);
      }
    } else {
      const uint32_t n = pass.list_end - pass.list_begin;
      if (n == 0) continue;
      push.block_count = n;
      push.list_base = pass.list_begin;
      vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pass.pipeline.layout, 0, 1, &set_.set, 1, &window);
      vkCmdPushConstants(cb, pass.pipeline.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
      vkCmdDispatch(cb, groups(n), 1, 1);
    }
  }
  barrier_after_decode(cb, gpu_);
}

}  // namespace wtex::runtime
