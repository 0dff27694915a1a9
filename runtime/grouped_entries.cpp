#include "runtime/grouped_entries.h"

#include <algorithm>
#include <bit>

#include "common/container/float16.h"
#include "shaders/decode_layout.h"

namespace wtex::runtime {

GroupedChunk group_chunk_entries(const container::CoefficientsView& view, const EntryChunk& chunk,
                                 std::span<const uint32_t> limits, uint32_t sample_count, bool fp16) {
  // A counting sort per block: O(entries + blocks × S).
  const uint32_t S = sample_count;
  const uint32_t shift = view.index_layout().x_bits + view.index_layout().y_bits;
  const uint32_t per_entry = fp16 ? 1 : 2;
  const uint32_t position_mask = fp16 ? (1u << shift) - 1 : 0;  // shift <= 16 (the caller checked)
  GroupedChunk out;
  out.offsets.resize(size_t(chunk.end_block - chunk.first_block) * (S + 1));
  out.entries.reserve(chunk.max_entries * per_entry);
  std::vector<uint32_t> count(S + 1);
  for (uint32_t b = chunk.first_block; b < chunk.end_block; ++b) {
    const container::BlockInfo info = view.block(b);
    std::fill(count.begin(), count.end(), 0u);
    for (uint32_t k = 0; k < limits[b]; ++k) ++count[(view.entry_index(info.first_entry + k) >> shift) + 1];
    uint32_t* o = &out.offsets[size_t(b - chunk.first_block) * (S + 1)];
    // count[s + 1] holds the entries of sample s: the prefix sum gives starts.
    o[0] = static_cast<uint32_t>(out.entries.size() / per_entry);  // per_entry is 1 or 2
    for (uint32_t si = 1; si <= S; ++si) o[si] = o[si - 1] + count[si];
    std::vector<uint32_t> next(o, o + S);
    out.entries.resize(out.entries.size() + size_t(limits[b]) * per_entry);
    for (uint32_t k = 0; k < limits[b]; ++k) {
      const uint64_t e = info.first_entry + k;
      const uint32_t index = view.entry_index(e);
      const uint32_t at = next[index >> shift]++;
      if (fp16) {
        // The coefficient itself (block scale applied): an int32 of a
        // quantized block would overflow half long before its value does.
        bool over = false;
        const uint16_t h = container::float16_bits(view.entry_value(info, e), &over);
        out.fp16_clamped += over;
        out.entries[size_t(at)] = gpu::pack_fp16_entry(index & position_mask, h);
        continue;
      }
      out.entries[2 * size_t(at)] = index;
      out.entries[2 * size_t(at) + 1] = std::bit_cast<uint32_t>(view.entry_stored_value(e));
    }
  }
  return out;
}

}  // namespace wtex::runtime
