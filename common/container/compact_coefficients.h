// EntryEncoding::Compact (docs/container.md, "compact coefficients"): the
// block table and the quantized entries as one varint stream, zstd-coded.
// The reader expands it into the same BlockRecord / EntryRecord arrays the
// QuantizedInt32 encoding stores verbatim, so decoders and GPU uploads see
// one layout whichever encoding the file used.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/container/format.h"
#include "common/core/result.h"

namespace wtex::container {

// The uncompressed stream of blocks sorted by (face, channel) and their
// entries (int32 value bits; any order within a block: the stream stores
// them by ascending index). Does not validate: serialize_coefficients does,
// and tests use this to build corrupt streams.
std::vector<uint8_t> compact_raw_stream(std::span<const BlockRecord> blocks, std::span<const EntryRecord> entries);

// The same stream built one block at a time, so that a writer never holds
// every entry as a record: blocks in (face, channel) order, each block's
// entries in ascending index.
class CompactStreamWriter {
 public:
  void add_block(const BlockRecord& block, std::span<const EntryRecord> entries_by_index);
  std::vector<uint8_t> finish();

 private:
  // Three runs of alike symbols (block heads, position gaps, values) let
  // zstd model each on its own.
  std::vector<uint8_t> head_, positions_, values_;
  uint32_t previous_face_ = 0;
};

// The expanded arrays: block_count BlockRecords at offset 0, then entry_count
// EntryRecords at entries_offset (a multiple of kArrayAlignment), entries of
// each block by descending |value|, ties by ascending index.
struct ExpandedCoefficients {
  std::vector<uint8_t> bytes;
  uint64_t entries_offset = 0;
};

// Parses a raw stream that must describe exactly block_count blocks and
// entry_count entries. Shape checks (index range, sort order of blocks) are
// left to parse_coefficients, which runs them on the expanded arrays.
Result<ExpandedCoefficients> expand_compact_stream(std::span<const uint8_t> raw, uint32_t block_count,
                                                   uint64_t entry_count, const std::string& where);

// Smallest raw stream that can describe that many blocks and entries (a
// block takes at least 7 bytes, an entry 2): the reader refuses a header that
// declares more than its stream could hold before it allocates anything.
uint64_t min_compact_raw_bytes(uint32_t block_count, uint64_t entry_count);

}  // namespace wtex::container
