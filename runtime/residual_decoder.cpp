#include "runtime/residual_decoder.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstring>
#include <numeric>

#include "common/decode/block_decoder.h"
#include "common/container/float16.h"
#include "common/container/format.h"
#include "runtime/pipeline_util.h"
#include "shaders/runtime_layout.h"
#include "wtex_shaders/patch_decode_comp.h"
#include "wtex_shaders/patch_decode_m16_l33_t4_comp.h"
#include "wtex_shaders/patch_decode_m8_l33_t4_comp.h"
#include "wtex_shaders/residual_decode_comp.h"

namespace wtex::runtime {

namespace {
// Bindings 0-5 are shared by both paths (binding 3 is the table or the row);
// the separable path adds its decode list at 6.
constexpr BindingSpec kBindings[] = {
    {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
    {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
    {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
    {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
    {4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
    {5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
    {6, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
    {7, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
    {8, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
    {9, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
    // The packed atlas's texels, one slot's window at a time (the dynamic
    // offset picks the slot: record()).
    {10, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC, VK_SHADER_STAGE_COMPUTE_BIT},
};
constexpr size_t kTableBindings = 7;
constexpr size_t kSeparableBindings = 11;
constexpr uint32_t kPatchGroupSize = 32;  // local_size_x of patch_decode.comp
constexpr uint64_t kBlockRecordBytes = sizeof(container::BlockRecord);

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

constexpr VkBufferUsageFlags kStorageDst = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

template <typename T>
void store_push(std::vector<uint8_t>& out, const T& push) {
  out.resize(sizeof(T));
  std::memcpy(out.data(), &push, sizeof(T));
}
}  // namespace

Result<DecodePrecision> parse_decode_precision(const std::string& name) {
  if (name == "fp32") return DecodePrecision::Fp32;
  if (name == "fp16") return DecodePrecision::Fp16;
  return make_error(ErrorCode::InvalidArgument, "unknown --precision '" + name + "' (fp32, fp16)");
}

Result<std::unique_ptr<ResidualDecoder>> ResidualDecoder::create(const Context& ctx, const GpuContainer& gpu,
                                                                 const container::ContainerView& c,
                                                                 bool group_by_sample, DecodePrecision precision,
                                                                 uint64_t binding_bytes) {
  if (!c.coefficients) return make_error(ErrorCode::InvalidArgument, "the container has no coefficient blocks");
  std::unique_ptr<ResidualDecoder> d(new ResidualDecoder(ctx, gpu));
  d->view_ = &*c.coefficients;
  d->precision_ = precision;
  d->binding_bytes_ = binding_bytes > 0 ? std::min(binding_bytes, ctx.max_binding_bytes()) : ctx.max_binding_bytes();
  // Every path but the grouped one reads the raw entries in one binding.
  const bool grouped = !reads_raw_coefficients(*d->view_, group_by_sample);
  if (!grouped && !gpu.raw_coefficients)
    return make_error(ErrorCode::InvalidArgument,
                      "this decode reads the raw coefficient entries and block table, which were not uploaded "
                      "(UploadOptions::raw_coefficients off)");
  if (!grouped && (!gpu.raw_entries_bound || !gpu.block_table_bound)) {
    const bool entries = !gpu.raw_entries_bound;
    const size_t bytes = entries ? c.coefficients->entry_bytes().size() : c.coefficients->block_table_bytes().size();
    return make_error(ErrorCode::LimitExceeded,
                      std::string(entries ? "the coefficient entries (" : "the coefficient block table (") +
                          std::to_string(bytes) + " bytes) exceed one storage binding's " +
                          std::to_string(d->binding_bytes_) +
                          "; only the separable decode with entries grouped by sample splits them across bindings");
  }
  auto lb = create_buffer(ctx, std::max<uint64_t>(16, uint64_t(gpu.block_count) * 4), kStorageDst,
                          VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (!lb) return lb.error();
  d->limits_ = std::move(lb.value());
  d->separable_ = c.coefficients->decomposition() == container::BlockDecomposition::Separable;
  // Separable only.
  d->grouped_ = group_by_sample && d->separable_;
  if (precision == DecodePrecision::Fp16 && !d->separable_)
    return make_error(ErrorCode::Unsupported,
                      "--precision fp16 needs the separable decomposition (this container is Mallat); use fp32");
  WTEX_TRY(d->separable_ ? d->create_separable_path(c) : d->create_table_path(c));
  WTEX_TRY(d->set_budget(1.0));
  return d;
}

Status ResidualDecoder::create_pipeline(std::span<const uint32_t> spirv, std::span<const uint32_t> spec,
                                        uint32_t push_bytes, size_t binding_count) {
  const std::span<const BindingSpec> bindings(kBindings, binding_count);
  auto sl = create_set_layout(ctx_, bindings);
  if (!sl) return sl.error();
  set_layout_ = std::move(sl.value());
  VkPushConstantRange pr{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes};
  VkPipelineLayoutCreateInfo li{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  VkDescriptorSetLayout setl = set_layout_;
  li.setLayoutCount = 1;
  li.pSetLayouts = &setl;
  li.pushConstantRangeCount = 1;
  li.pPushConstantRanges = &pr;
  VkPipelineLayout pl;
  WTEX_VK(vkCreatePipelineLayout(ctx_.device(), &li, nullptr, &pl), "vkCreatePipelineLayout");
  VkDevice dev = ctx_.device();
  layout_ = VkOwner<VkPipelineLayout>(pl, [dev](VkPipelineLayout h) { vkDestroyPipelineLayout(dev, h, nullptr); });

  auto sm = create_shader(ctx_, spirv);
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
  WTEX_VK(vkCreateComputePipelines(dev, VK_NULL_HANDLE, 1, &ci, nullptr, &p), "vkCreateComputePipelines");
  pipeline_ = VkOwner<VkPipeline>(p, [dev](VkPipeline h) { vkDestroyPipeline(dev, h, nullptr); });

  return ok_status();
}

Result<DescriptorSet> ResidualDecoder::make_set(size_t binding_count, const Chunk* chunk) const {
  const std::span<const BindingSpec> bindings(kBindings, binding_count);
  auto set = allocate_set(ctx_, set_layout_, bindings);
  if (!set) return set.error();
  VkDescriptorSet ds = set->set;
  // Grouped: the chunk's own block records (patch_decode.comp reads them
  // from block_base), so the block table never has to fit one binding.
  write_buffer(ctx_, ds, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, chunk ? chunk->blocks.buffer : gpu_.blocks.buffer);
  write_buffer(ctx_, ds, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, gpu_.entries.buffer);
  write_buffer(ctx_, ds, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, limits_.buffer);
  write_buffer(ctx_, ds, 3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, table_buffer_.buffer);
  write_buffer(ctx_, ds, 4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, gpu_.origins.buffer);
  write_image(ctx_, ds, 5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, gpu_.residual.view, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
  if (!separable_) {
    // The table shader writes binding 6 only with ATLAS_BUFFER: slot 0's window.
    if (gpu_.residual_aliased)
      write_buffer(ctx_, ds, 6, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, gpu_.residual_texels.buffer,
                   gpu_.residual_base_bytes, gpu_.residual_window_bytes);
    else
      write_buffer(ctx_, ds, 6, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, table_buffer_.buffer);
  } else {
    write_buffer(ctx_, ds, 6, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, decode_list_.buffer);
    // Without grouping the shader never reads 7-9, and it reads only one of
    // 8 (fp32) and 9 (fp16); the others still need a buffer.
    const bool fp16 = precision_ == DecodePrecision::Fp16;
    write_buffer(ctx_, ds, 7, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                 chunk ? chunk->sample_offsets.buffer : decode_list_.buffer);
    write_buffer(ctx_, ds, 8, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                 chunk && !fp16 ? chunk->grouped_entries.buffer : decode_list_.buffer);
    write_buffer(ctx_, ds, 9, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                 chunk && fp16 ? chunk->grouped_entries.buffer : decode_list_.buffer);
    // The shader writes binding 10 only with ATLAS_BUFFER: one slot's
    // window, from slot 0 plus the dynamic offset.
    if (gpu_.residual_aliased)
      write_buffer(ctx_, ds, 10, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC, gpu_.residual_texels.buffer,
                   gpu_.residual_base_bytes, gpu_.residual_window_bytes);
    else
      write_buffer(ctx_, ds, 10, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC, decode_list_.buffer);
  }
  return set;
}

Status ResidualDecoder::create_table_path(const container::ContainerView& c) {
  auto t = SynthesisTable::make(*c.coefficients, c.atlas.patch_size);
  if (!t) return t.error();
  table_ = std::move(t.value());
  const uint64_t table_bytes = table_->coefficient_count() * c.atlas.patch_size * c.atlas.patch_size * sizeof(float);
  // Over one binding's range the table would have to be split by coefficient rows.
  if (table_bytes > ctx_.max_binding_bytes())
    return make_error(ErrorCode::LimitExceeded, "the synthesis table needs " + std::to_string(table_bytes) +
                                                    " bytes, above one storage binding's " +
                                                    std::to_string(ctx_.max_binding_bytes()));
  auto tb = create_buffer(ctx_, table_bytes, kStorageDst, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (!tb) return tb.error();
  table_buffer_ = std::move(tb.value());
  // The patch size sets the texel loop of each workgroup; the entry encoding
  // how values are read; the atlas layout how texels are written.
  const uint32_t spec[3] = {c.atlas.patch_size,
                            c.coefficients->encoding() != container::EntryEncoding::Float32 ? 1u : 0u,
                            gpu_.residual_aliased ? 1u : 0u};
  WTEX_TRY(create_pipeline(residual_decode_comp, spec, sizeof(gpu::DecodePush), kTableBindings));
  auto set = make_set(kTableBindings, nullptr);
  if (!set) return set.error();
  set_ = std::move(set.value());
  const container::IndexLayout& il = c.coefficients->index_layout();
  gpu::DecodePush push{};
  push.block_count = gpu_.block_count;
  push.x_bits = il.x_bits;
  push.y_bits = il.y_bits;
  push.y_length = il.y_length;
  push.sample_count = static_cast<uint32_t>(il.sample_count);
  push.quantized = c.coefficients->encoding() != container::EntryEncoding::Float32 ? 1u : 0u;
  push.row_pitch = gpu_.residual_row_pitch;
  store_push(push_, push);
  return ok_status();
}

Status ResidualDecoder::create_separable_path(const container::ContainerView& c) {
  auto r = SampleSynthesis::make(*c.coefficients, c.atlas.patch_size);
  if (!r) return r.error();
  row_ = std::move(r.value());
  const wavelet::FilterBank& bank = wavelet::filter_bank(row_->wavelet());
  if (bank.length > 8) return make_error(ErrorCode::Unsupported, "filters longer than 8 taps");
  // The row (S floats) or, grouped, its nonzero (sample, weight) pairs (2S uints).
  auto rb = create_buffer(ctx_, std::max<uint64_t>(16, uint64_t(row_->sample_count()) * 2 * sizeof(uint32_t)),
                          kStorageDst, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (!rb) return rb.error();
  table_buffer_ = std::move(rb.value());
  auto dl = create_buffer(ctx_, std::max<uint64_t>(16, uint64_t(gpu_.block_count) * 4), kStorageDst,
                          VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (!dl) return dl.error();
  decode_list_ = std::move(dl.value());
  const bool fp16 = precision_ == DecodePrecision::Fp16;
  if (fp16 && !grouped_)
    return make_error(ErrorCode::Unsupported, "--precision fp16 needs entries grouped by sample; use fp32");
  const container::IndexLayout& layout = c.coefficients->index_layout();
  if (fp16 && layout.x_bits + layout.y_bits > 16)
    return make_error(ErrorCode::Unsupported, "--precision fp16 packs the patch position in 16 bits; patch " +
                                                  std::to_string(c.atlas.patch_size) + " needs more; use fp32");
  if (grouped_) WTEX_TRY(create_chunks());
  const uint32_t spec[8] = {c.atlas.patch_size, uint32_t(row_->levels_x()), uint32_t(row_->levels_y()),
                            uint32_t(bank.length),
                            c.coefficients->encoding() != container::EntryEncoding::Float32 ? 1u : 0u,
                            grouped_ ? 1u : 0u, fp16 ? 1u : 0u, gpu_.residual_aliased ? 1u : 0u};
  std::span<const uint32_t> spirv = patch_decode_comp;
  for (const PatchVariant& v : kPatchVariants)
    if (v.m == spec[0] && v.levels_x == spec[1] && v.levels_y == spec[2] && v.taps == spec[3]) {
      spirv = v.spirv;
      unrolled_ = true;
    }
  WTEX_TRY(create_pipeline(spirv, spec, sizeof(gpu::PatchDecodePush), kSeparableBindings));
  if (grouped_) {
    for (Chunk& k : chunks_) {
      auto set = make_set(kSeparableBindings, &k);
      if (!set) return set.error();
      k.set = std::move(set.value());
    }
  } else {
    auto set = make_set(kSeparableBindings, nullptr);
    if (!set) return set.error();
    set_ = std::move(set.value());
  }
  const container::IndexLayout& il = c.coefficients->index_layout();
  gpu::PatchDecodePush push{};
  push.x_bits = il.x_bits;
  push.y_bits = il.y_bits;
  push.sample_count = row_->sample_count();
  push.row_pitch = gpu_.residual_row_pitch;
  float lo[8] = {}, hi[8] = {};
  for (int k = 0; k < bank.length; ++k) {
    lo[k] = static_cast<float>(bank.dec_lo[k]);
    hi[k] = static_cast<float>(bank.dec_hi[k]);
  }
  std::memcpy(push.dec_lo, lo, sizeof(lo));
  std::memcpy(push.dec_hi, hi, sizeof(hi));
  store_push(push_, push);
  return set_decode_list(std::nullopt);
}

Status ResidualDecoder::create_chunks() {
  // fp32: (index, value) as stored, 8 bytes per entry; fp16: 4 bytes. Each
  // block has S + 1 offsets. Planned at the full budget: every budget's
  // prefix fits the same chunks.
  const bool fp16 = precision_ == DecodePrecision::Fp16;
  const uint32_t entry_bytes = fp16 ? 4 : 8;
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
    auto bb = upload_buffer(ctx_, view_->block_table_bytes().subspan(size_t(span.first_block) * kBlockRecordBytes,
                                                                     size_t(n) * kBlockRecordBytes),
                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    if (!bb) return bb.error();
    ch.blocks = std::move(bb.value());
    auto ob = create_buffer(ctx_, std::max<uint64_t>(16, n * offset_bytes), kStorageDst,
                            VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (!ob) return ob.error();
    ch.sample_offsets = std::move(ob.value());
    auto eb = create_buffer(ctx_, std::max<uint64_t>(16, span.max_entries * entry_bytes), kStorageDst,
                            VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (!eb) return eb.error();
    ch.grouped_entries = std::move(eb.value());
  }
  return ok_status();
}

Status ResidualDecoder::set_decode_list(const std::optional<std::vector<uint32_t>>& blocks) {
  if (!separable_) return make_error(ErrorCode::InvalidArgument, "a decode list needs the separable decomposition");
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
  gpu::PatchDecodePush push{};
  std::memcpy(&push, push_.data(), sizeof(push));
  push.block_count = decode_count_;  // the ungrouped dispatch; record() sets it per chunk when grouped
  store_push(push_, push);
  if (grouped_) {
    // One dispatch per chunk: its blocks must be contiguous in the list.
    ChunkedList split = split_by_chunk(chunk_plan_, list);
    list = std::move(split.list);
    list_begin_ = std::move(split.begin);
  }
  if (list.empty()) return ok_status();
  return update_buffer(ctx_, decode_list_, as_bytes(list));
}

Status ResidualDecoder::set_slot(uint32_t slot) {
  if (slot >= kResidualSlots || (!separable_ && slot != 0))
    return make_error(ErrorCode::InvalidArgument, "residual atlas slot " + std::to_string(slot) + " is not available on the " +
                                                      (separable_ ? "separable" : "Mallat") + " path");
  if (!separable_) return ok_status();
  gpu::PatchDecodePush push{};
  std::memcpy(&push, push_.data(), sizeof(push));
  push.layer_base = 3 * slot;  // tiled atlas
  store_push(push_, push);
  slot_ = slot;  // packed atlas: the window record() binds
  return ok_status();
}

Status ResidualDecoder::set_budget(double fraction) {
  if (!(fraction > 0 && fraction <= 1)) return make_error(ErrorCode::InvalidArgument, "--budget must be in (0, 1]");
  std::vector<uint32_t> limits(gpu_.block_count);
  for (uint32_t b = 0; b < gpu_.block_count; ++b) limits[b] = decode::budget_entry_count(view_->block(b).entry_count, fraction);
  if (limits.empty()) return ok_status();
  WTEX_TRY(update_buffer(ctx_, limits_, as_bytes(limits)));
  if (grouped_) WTEX_TRY(group_entries(limits));
  return ok_status();
}

Status ResidualDecoder::group_entries(const std::vector<uint32_t>& limits) {
  // Each block's budget prefix, stably sorted by sample (a counting sort), as
  // (packed index, value as float bits); offsets[(b - first) (S + 1) + s] is
  // where block b's entries of sample s start in its chunk's entries. Once
  // per budget, O(entries + B S).
  const uint32_t S = row_->sample_count();
  const uint32_t shift = view_->index_layout().x_bits + view_->index_layout().y_bits;
  // fp16: one uint per entry, (position << 16) | half (patch_decode.comp FP16).
  const bool fp16 = precision_ == DecodePrecision::Fp16;
  const uint32_t per_entry = fp16 ? 1 : 2;
  const uint32_t position_mask = fp16 ? (1u << shift) - 1 : 0;  // shift = x_bits + y_bits <= 16 (checked at create)
  uint64_t clamped = 0;
  std::vector<uint32_t> count(S + 1);
  for (size_t c = 0; c < chunks_.size(); ++c) {
    const Chunk& chunk = chunks_[c];
    const EntryChunk& span = chunk_plan_[c];
    const uint32_t first = span.first_block;
    std::vector<uint32_t> offsets(size_t(span.end_block - first) * (S + 1));
    std::vector<uint32_t> grouped;
    grouped.reserve(span.max_entries * per_entry);
    for (uint32_t b = first; b < span.end_block; ++b) {
      const container::BlockInfo info = view_->block(b);
      std::fill(count.begin(), count.end(), 0u);
      for (uint32_t k = 0; k < limits[b]; ++k) ++count[(view_->entry_index(info.first_entry + k) >> shift) + 1];
      uint32_t* o = &offsets[size_t(b - first) * (S + 1)];
      // count[s + 1] holds the entries of sample s: the prefix sum gives starts.
      o[0] = static_cast<uint32_t>(grouped.size() / per_entry);
      for (uint32_t si = 1; si <= S; ++si) o[si] = o[si - 1] + count[si];
      std::vector<uint32_t> next(o, o + S);
      grouped.resize(grouped.size() + size_t(limits[b]) * per_entry);
      for (uint32_t k = 0; k < limits[b]; ++k) {
        const uint64_t e = info.first_entry + k;
        const uint32_t index = view_->entry_index(e);
        const uint32_t at = next[index >> shift]++;
        if (fp16) {
          // The coefficient itself (block scale applied): an int32 of a
          // quantized block would overflow half long before its value does.
          bool over = false;
          const uint16_t h = container::float16_bits(view_->entry_value(info, e), &over);
          clamped += over;
          grouped[size_t(at)] = ((index & position_mask) << 16) | h;
          continue;
        }
        grouped[2 * size_t(at)] = index;
        // The stored value (the int32 as float for quantized entries); the
        // shader multiplies by the block scale as before.
        grouped[2 * size_t(at) + 1] = std::bit_cast<uint32_t>(view_->entry_stored_value(e));
      }
    }
    WTEX_TRY(update_buffer(ctx_, chunk.sample_offsets, as_bytes(offsets)));
    if (!grouped.empty()) WTEX_TRY(update_buffer(ctx_, chunk.grouped_entries, as_bytes(grouped)));
  }
  fp16_clamped_ = clamped;
  return ok_status();
}

Status ResidualDecoder::set_view(const std::vector<decode::GridWeight>& weights) {
  const auto t0 = std::chrono::steady_clock::now();
  auto t = separable_ ? row_->view_row(weights) : table_->view_table(weights);
  if (!t) return t.error();
  if (grouped_) {
    // Only the samples the row uses, as (sample, weight bits) pairs.
    std::vector<uint32_t> active;
    for (uint32_t si = 0; si < t->size(); ++si)
      if (t.value()[si] != 0.0f) active.insert(active.end(), {si, std::bit_cast<uint32_t>(t.value()[si])});
    gpu::PatchDecodePush push{};
    std::memcpy(&push, push_.data(), sizeof(push));
    push.active_count = static_cast<uint32_t>(active.size() / 2);
    store_push(push_, push);
    table_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (active.empty()) return ok_status();
    return update_buffer(ctx_, table_buffer_, as_bytes(active));
  }
  table_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return update_buffer(ctx_, table_buffer_, as_bytes(t.value()));
}

void ResidualDecoder::record(VkCommandBuffer cb) const {
  if (!separable_) {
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
  } else {
    // Every decoded block overwrites its whole patch, and faces without a
    // block stay at the zero upload_container cleared them to: no clear.
    // The previous frame's draw (and readback) must finish reading first.
    image_barrier(cb, gpu_.residual.image, gpu_.residual.layers, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL,
                  VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                  VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                  VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    if (gpu_.residual_aliased)  // the texels are written through the aliasing buffer
      memory_barrier(cb, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                     VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                     VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
  }
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  // The separable path's dynamic binding 10: the packed atlas's slot window
  // (alias_residual_texels checked that the layer pitch is a storage-buffer
  // offset the device allows and fits 32 bits with the window).
  const uint32_t window = gpu_.residual_aliased ? uint32_t(slot_ * gpu_.residual_layer_bytes) : 0u;
  if (grouped_) {
    // One dispatch per chunk of blocks, with that chunk's entries bound; the
    // chunks write disjoint patches, so no barrier between them.
    gpu::PatchDecodePush push{};
    std::memcpy(&push, push_.data(), sizeof(push));
    for (size_t k = 0; k < chunks_.size(); ++k) {
      const uint32_t n = list_begin_[k + 1] - list_begin_[k];
      if (n == 0) continue;
      push.block_count = n;
      push.list_base = list_begin_[k];
      push.block_base = chunk_plan_[k].first_block;
      vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &chunks_[k].set.set, 1, &window);
      vkCmdPushConstants(cb, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
      vkCmdDispatch(cb, (n + kPatchGroupSize - 1) / kPatchGroupSize, 1, 1);
    }
  } else {
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set_.set, separable_ ? 1 : 0,
                            &window);
    vkCmdPushConstants(cb, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, uint32_t(push_.size()), push_.data());
    if (separable_) {
      if (decode_count_ > 0) vkCmdDispatch(cb, (decode_count_ + kPatchGroupSize - 1) / kPatchGroupSize, 1, 1);
    } else {
      vkCmdDispatch(cb, gpu_.block_count, 1, 1);  // one workgroup per block
    }
  }
  image_barrier(cb, gpu_.residual.image, gpu_.residual.layers, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL, VK_ACCESS_SHADER_WRITE_BIT,
                VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT);
  if (gpu_.residual_aliased)
    memory_barrier(cb, VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT,
                   VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                   VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT);
}

}  // namespace wtex::runtime
