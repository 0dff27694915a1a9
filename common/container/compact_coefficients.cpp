#include "common/container/compact_coefficients.h"

#include "common/container/entry_order.h"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <cstring>

#include "common/container/byte_io.h"
#include "common/container/varint.h"

namespace wtex::container {

namespace {

Error bad(ErrorCode code, const std::string& where, const std::string& what) {
  return make_error(code, where + ": " + what);
}

// Ascending index order of one block's entries: delta coding needs it.
std::vector<EntryRecord> by_index(std::span<const EntryRecord> entries) {
  std::vector<EntryRecord> v(entries.begin(), entries.end());
  order_by_index(v);
  return v;
}

}  // namespace

uint64_t min_compact_raw_bytes(uint32_t block_count, uint64_t entry_count) {
  // block: 1-byte face delta, channel and count varints + 4-byte scale;
  // entry: 1-byte index delta + 1-byte value. Cannot overflow: the callers
  // have capped block_count at 2^26 and entry_count at 2^31.
  return uint64_t{block_count} * 7 + entry_count * 2;
}

void CompactStreamWriter::add_block(const BlockRecord& b, std::span<const EntryRecord> entries_by_index) {
  put_varint(head_, b.face - previous_face_);  // blocks are sorted by face: no wrap for valid input
  previous_face_ = b.face;
  put_varint(head_, b.channel);
  put_varint(head_, b.entry_count);
  uint8_t scale[4];
  std::memcpy(scale, &b.scale, 4);
  head_.insert(head_.end(), scale, scale + 4);
  uint64_t next = 0;  // smallest index the next entry may have
  for (const EntryRecord& e : entries_by_index) {
    put_varint(positions_, e.index - next);
    next = uint64_t{e.index} + 1;
    put_varint(values_, zigzag(std::bit_cast<int32_t>(e.value_bits)));
  }
}

std::vector<uint8_t> CompactStreamWriter::finish() {
  std::vector<uint8_t> out;
  out.reserve(head_.size() + positions_.size() + values_.size());
  out.insert(out.end(), head_.begin(), head_.end());
  out.insert(out.end(), positions_.begin(), positions_.end());
  out.insert(out.end(), values_.begin(), values_.end());
  head_ = {}, positions_ = {}, values_ = {};
  return out;
}

std::vector<uint8_t> compact_raw_stream(std::span<const BlockRecord> blocks, std::span<const EntryRecord> entries) {
  CompactStreamWriter writer;
  for (const BlockRecord& b : blocks) {
    const std::span<const EntryRecord> block = entries.subspan(b.first_entry, b.entry_count);
    std::vector<EntryRecord> sorted;  // only for a block not already in index order
    if (!strictly_ascending_index(block)) sorted = by_index(block);
    writer.add_block(b, sorted.empty() ? block : std::span<const EntryRecord>(sorted));
  }
  return writer.finish();
}

Result<ExpandedCoefficients> expand_compact_stream(std::span<const uint8_t> raw, uint32_t block_count,
                                                   uint64_t entry_count, const std::string& where) {
  if (raw.size() < min_compact_raw_bytes(block_count, entry_count))
    return bad(ErrorCode::InvalidData, where, "compact stream of " + std::to_string(raw.size()) +
                                                  " bytes is too short for " + std::to_string(block_count) +
                                                  " blocks and " + std::to_string(entry_count) + " entries");
  ExpandedCoefficients out;
  out.entries_offset = align_up(uint64_t{block_count} * sizeof(BlockRecord), kArrayAlignment);
  out.bytes.assign(out.entries_offset + entry_count * sizeof(EntryRecord), 0);
  VarintReader r(raw);
  std::vector<BlockRecord> blocks(block_count);
  uint64_t face = 0;
  uint64_t total = 0;
  for (uint32_t i = 0; i < block_count; ++i) {
    uint64_t delta = 0, channel = 0, count = 0;
    if (!r.read(delta) || !r.read(channel) || !r.read(count) || !r.read_bytes(&blocks[i].scale, 4))
      return bad(ErrorCode::InvalidData, where, "compact stream ends inside the head of block " + std::to_string(i));
    face += delta;
    if (face > UINT32_MAX || channel > UINT32_MAX || count > UINT32_MAX)
      return bad(ErrorCode::InvalidData, where, "block " + std::to_string(i) + " head has a field above 32 bits");
    blocks[i].face = static_cast<uint32_t>(face);
    blocks[i].channel = static_cast<uint32_t>(channel);
    blocks[i].entry_count = static_cast<uint32_t>(count);
    blocks[i].first_entry = total;
    total += count;  // count < 2^32 and at most 2^26 blocks: no overflow
    if (total > entry_count)
      return bad(ErrorCode::InvalidData, where, "blocks hold more entries than the " + std::to_string(entry_count) +
                                                    " the header declares");
  }
  if (total != entry_count)
    return bad(ErrorCode::InvalidData, where, "blocks hold " + std::to_string(total) + " entries, the header declares " +
                                                  std::to_string(entry_count));
  std::memcpy(out.bytes.data(), blocks.data(), blocks.size() * sizeof(BlockRecord));
  auto* entries = reinterpret_cast<EntryRecord*>(out.bytes.data() + out.entries_offset);  // 16-aligned in a new[] buffer
  for (const BlockRecord& b : blocks) {
    uint64_t next = 0;
    for (uint64_t e = b.first_entry; e < b.first_entry + b.entry_count; ++e) {
      uint64_t gap = 0;
      if (!r.read(gap)) return bad(ErrorCode::InvalidData, where, "compact stream ends inside the positions");
      const uint64_t index = next + gap;
      if (gap > UINT32_MAX || index > UINT32_MAX)
        return bad(ErrorCode::OutOfBounds, where, "entry " + std::to_string(e) + " position is above 32 bits");
      entries[e].index = static_cast<uint32_t>(index);
      next = index + 1;
    }
  }
  for (const BlockRecord& b : blocks) {
    for (uint64_t e = b.first_entry; e < b.first_entry + b.entry_count; ++e) {
      uint64_t z = 0;
      if (!r.read(z)) return bad(ErrorCode::InvalidData, where, "compact stream ends inside the values");
      const int64_t v = unzigzag(z);
      if (v < INT32_MIN || v > INT32_MAX)
        return bad(ErrorCode::InvalidData, where, "entry " + std::to_string(e) + " value does not fit 32 bits");
      entries[e].value_bits = std::bit_cast<uint32_t>(static_cast<int32_t>(v));
    }
    // Restore the stored order: descending magnitude, ties by index (the
    // entries are in index order here, as the stream codes them).
    order_by_magnitude(std::span<EntryRecord>(entries + b.first_entry, b.entry_count));
  }
  if (r.remaining() != 0)
    return bad(ErrorCode::InvalidData, where, std::to_string(r.remaining()) + " bytes follow the compact stream's values");
  return out;
}

}  // namespace wtex::container
