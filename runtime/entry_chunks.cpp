#include "runtime/entry_chunks.h"

#include <algorithm>
#include <string>

namespace wtex::runtime {

Result<std::vector<EntryChunk>> plan_entry_chunks(std::span<const uint32_t> entry_counts, uint32_t bytes_per_entry,
                                                  uint64_t offset_bytes_per_block, uint64_t binding_bytes) {
  std::vector<EntryChunk> chunks;
  EntryChunk open;
  uint64_t open_entry_bytes = 0, open_offset_bytes = 0;
  for (uint32_t b = 0; b < entry_counts.size(); ++b) {
    const uint64_t entry_bytes = uint64_t(entry_counts[b]) * bytes_per_entry;
    if (entry_bytes > binding_bytes || offset_bytes_per_block > binding_bytes)
      return make_error(ErrorCode::LimitExceeded,
                        "coefficient block " + std::to_string(b) + " alone needs " +
                            std::to_string(std::max(entry_bytes, offset_bytes_per_block)) +
                            " bytes, above one storage binding's " + std::to_string(binding_bytes));
    const bool fits = open_entry_bytes + entry_bytes <= binding_bytes &&
                      open_offset_bytes + offset_bytes_per_block <= binding_bytes;
    if (!fits) {
      chunks.push_back(open);
      open = EntryChunk{b, b, 0};
      open_entry_bytes = open_offset_bytes = 0;
    }
    open.end_block = b + 1;
    open.max_entries += entry_counts[b];
    open_entry_bytes += entry_bytes;
    open_offset_bytes += offset_bytes_per_block;
  }
  if (open.end_block > open.first_block) chunks.push_back(open);
  return chunks;
}

uint32_t chunk_of(std::span<const EntryChunk> chunks, uint32_t block) {
  // The first chunk ending after `block`; chunks are sorted and contiguous.
  auto it = std::upper_bound(chunks.begin(), chunks.end(), block,
                             [](uint32_t b, const EntryChunk& c) { return b < c.end_block; });
  return static_cast<uint32_t>(it - chunks.begin());
}

ChunkedList split_by_chunk(std::span<const EntryChunk> chunks, std::span<const uint32_t> blocks) {
  ChunkedList out;
  out.begin.assign(chunks.size() + 1, 0);
  std::vector<uint32_t> chunk(blocks.size());
  for (size_t i = 0; i < blocks.size(); ++i) {
    chunk[i] = chunk_of(chunks, blocks[i]);
    ++out.begin[chunk[i] + 1];
  }
  for (size_t k = 1; k < out.begin.size(); ++k) out.begin[k] += out.begin[k - 1];
  std::vector<uint32_t> next(out.begin.begin(), out.begin.end() - 1);
  out.list.resize(blocks.size());
  for (size_t i = 0; i < blocks.size(); ++i) out.list[next[chunk[i]]++] = blocks[i];
  return out;
}

}  // namespace wtex::runtime
