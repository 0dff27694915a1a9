// The separable decode's entries regrouped by sample, for one chunk of
// blocks (runtime/entry_chunks.h): each block's budget prefix stably sorted
// by sample index, with per-block offsets per sample, so a view's decode
// visits only the samples its synthesis row uses. Vulkan-free; the
// SeparableDecoder uploads the result once per budget.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/container/coefficients_section.h"
#include "runtime/entry_chunks.h"

namespace wtex::runtime {

struct GroupedChunk {
  // offsets[(b − first_block)(S + 1) + s]: where block b's entries of
  // sample s start in `entries` (counted in entries, not uints).
  std::vector<uint32_t> offsets;
  // fp32: (packed index, value bits) per entry, the stored value (the int32
  // as float for quantized entries; the shader applies the block scale);
  // fp16: one uint per entry, pack_fp16_entry (shaders/decode_layout.h) of
  // the patch position and the coefficient with its scale applied.
  std::vector<uint32_t> entries;
  uint64_t fp16_clamped = 0;  // fp16: coefficients beyond the half range, clamped to ±65504
};

// `limits[b]`: block b's budget prefix; `sample_count`: S, the padded flat
// sample count. fp16 needs x_bits + y_bits <= 16 (the caller checks).
GroupedChunk group_chunk_entries(const container::CoefficientsView& view, const EntryChunk& chunk,
                                 std::span<const uint32_t> limits, uint32_t sample_count, bool fp16);

}  // namespace wtex::runtime
