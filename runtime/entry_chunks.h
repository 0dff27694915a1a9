// Splits the separable decode's grouped coefficient data across storage
// bindings: one storage binding may cover at most maxStorageBufferRange
// bytes (128 MiB on lavapipe), and a large container's entries exceed it.
// A chunk is a run of consecutive blocks whose grouped entries and
// per-sample offsets each fit one binding; the decode dispatches once per
// chunk with that chunk's buffers bound (runtime/separable_decoder.h).
// Vulkan-free, so the planning is unit-tested on its own.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/core/result.h"

namespace wtex::runtime {

struct EntryChunk {
  uint32_t first_block = 0;  // blocks [first_block, end_block)
  uint32_t end_block = 0;
  uint64_t max_entries = 0;  // entries of its blocks at the full budget (any budget uses a prefix of each)
};

// Greedy: each chunk takes blocks while its entries (bytes_per_entry each)
// and its offsets (offset_bytes_per_block each) both stay within
// binding_bytes. Plans with the full-budget entry counts, so every smaller
// budget fits the same chunks. LimitExceeded, naming the block, when one
// block alone does not fit a binding. No blocks: no chunks.
Result<std::vector<EntryChunk>> plan_entry_chunks(std::span<const uint32_t> entry_counts, uint32_t bytes_per_entry,
                                                  uint64_t offset_bytes_per_block, uint64_t binding_bytes);

// The chunk holding `block` (block < the last chunk's end_block).
uint32_t chunk_of(std::span<const EntryChunk> chunks, uint32_t block);

// A decode list regrouped chunk by chunk: list[begin[k] .. begin[k + 1]) are
// the blocks of chunk k, in their original order (a stable counting sort).
struct ChunkedList {
  std::vector<uint32_t> list;
  std::vector<uint32_t> begin;  // chunks.size() + 1 entries
};
ChunkedList split_by_chunk(std::span<const EntryChunk> chunks, std::span<const uint32_t> blocks);

}  // namespace wtex::runtime
