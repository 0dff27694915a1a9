#include "common/container/coefficients_section.h"

#include "common/container/entry_order.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <optional>

#include "common/container/byte_io.h"
#include "common/container/coefficient_tree_codec.h"
#include "common/container/compact_coefficients.h"
#include "common/container/zstd_frame.h"
#include "common/container/format.h"
#include "common/container/limits.h"

namespace wtex::container {

namespace {

Error bad(ErrorCode code, const std::string& where, const std::string& what) {
  return make_error(code, where + ": " + what);
}

bool known_wavelet(uint8_t w) {
  return w == uint8_t(WaveletId::None) || w == uint8_t(WaveletId::Haar) || w == uint8_t(WaveletId::Db2) ||
         w == uint8_t(WaveletId::Db4);
}

Status validate_axes(const std::vector<CoefficientAxis>& axes, const std::string& where) {
  if (axes.size() < 2 || axes.size() > kMaxRank)
    return bad(ErrorCode::InvalidData, where, "rank " + std::to_string(axes.size()) + " is not in 2..8");
  for (size_t i = 0; i < axes.size(); ++i) {
    const CoefficientAxis& a = axes[i];
    std::string at = "axis " + std::to_string(i) + ": ";
    if (a.length == 0 || a.original_length == 0) return bad(ErrorCode::InvalidData, where, at + "zero length");
    if (a.length > limits::kMaxAxisLength)
      return bad(ErrorCode::LimitExceeded, where, at + "length " + std::to_string(a.length) +
                                                      " is above the limit of " + std::to_string(limits::kMaxAxisLength));
    if (a.original_length > a.length)
      return bad(ErrorCode::InvalidData, where, at + "original length is above the transform length");
    if (!known_wavelet(static_cast<uint8_t>(a.wavelet)))
      return bad(ErrorCode::Unsupported, where, at + "unknown wavelet id " + std::to_string(uint32_t(a.wavelet)));
    if (static_cast<uint8_t>(a.padding) > static_cast<uint8_t>(PaddingMode::Smooth))
      return bad(ErrorCode::Unsupported, where, at + "unknown padding mode " + std::to_string(uint32_t(a.padding)));
    if (a.levels > limits::kMaxLevels)
      return bad(ErrorCode::LimitExceeded, where, at + std::to_string(a.levels) + " levels, above the limit of " +
                                                      std::to_string(limits::kMaxLevels));
    if (a.levels > 0 && a.wavelet == WaveletId::None)
      return bad(ErrorCode::InvalidData, where, at + "has levels but no wavelet");
    // Periodization needs the length divisible by 2^levels at every level.
    if (a.length % (uint32_t{1} << a.levels) != 0)
      return bad(ErrorCode::InvalidData, where, at + "length " + std::to_string(a.length) +
                                                    " is not a multiple of 2^" + std::to_string(a.levels));
    if (a.periodic && (a.length != a.original_length || a.padding != PaddingMode::None))
      return bad(ErrorCode::InvalidData, where, at + "periodic axis is padded");
    if (a.length != a.original_length && a.padding == PaddingMode::None)
      return bad(ErrorCode::InvalidData, where, at + "padded axis has padding mode none");
  }
  return ok_status();
}

// |stored value| of an entry in a form that orders correctly for either
// encoding: doubles hold every float32 and every int32 magnitude exactly
// (|INT32_MIN| included). NaN is reported through `finite`.
double stored_magnitude(EntryEncoding e, uint32_t bits, bool& finite) {
  if (e == EntryEncoding::Float32) {
    float v = std::bit_cast<float>(bits);
    finite = std::isfinite(v);
    return std::fabs(static_cast<double>(v));
  }
  finite = true;
  return std::fabs(static_cast<double>(std::bit_cast<int32_t>(bits)));
}

}  // namespace

const char* entry_encoding_name(EntryEncoding encoding) {
  switch (encoding) {
    case EntryEncoding::Float32: return "float32";
    case EntryEncoding::QuantizedInt32: return "int32-quantized";
    case EntryEncoding::Compact: return "compact-zstd";
    case EntryEncoding::ContextCoded: return "context-coded";
  }
  return "unknown";
}

const char* block_decomposition_name(BlockDecomposition d) {
  switch (d) {
    case BlockDecomposition::Mallat: return "mallat";
    case BlockDecomposition::Separable: return "separable";
  }
  return "unknown";
}

Result<IndexLayout> make_index_layout(const std::vector<CoefficientAxis>& axes) {
  if (axes.size() < 2) return make_error(ErrorCode::InvalidData, "coefficient blocks need at least x and y axes");
  IndexLayout l;
  l.x_length = axes[0].length;
  l.y_length = axes[1].length;
  // bit_width(n - 1) bits hold 0..n-1; a length-1 axis needs none.
  l.x_bits = l.x_length == 0 ? 0 : static_cast<uint32_t>(std::bit_width(l.x_length - 1));
  l.y_bits = l.y_length == 0 ? 0 : static_cast<uint32_t>(std::bit_width(l.y_length - 1));
  const uint32_t spatial = l.x_bits + l.y_bits;  // <= 32 since lengths are <= 2^16
  const uint64_t capacity = spatial >= 32 ? 1 : (uint64_t{1} << (32 - spatial));
  l.sample_count = 1;
  for (size_t i = 2; i < axes.size(); ++i) {
    // Lengths are <= 2^16 and the product is cut off at capacity (<= 2^32),
    // so the running product stays far below 2^64.
    l.sample_count *= axes[i].length;
    if (l.sample_count > capacity) break;
  }
  if (l.sample_count > capacity || spatial > 32)
    return make_error(ErrorCode::LimitExceeded,
                      "coefficient block shape needs more than 32 index bits: " + std::to_string(spatial) +
                          " spatial bits and " + std::to_string(l.sample_count) + "+ samples");
  return l;
}

uint32_t pack_index(const IndexLayout& l, uint32_t x, uint32_t y, uint32_t sample) {
  const uint32_t spatial = l.x_bits + l.y_bits;
  uint64_t packed = uint64_t{x} | (uint64_t{y} << l.x_bits) | (uint64_t{sample} << spatial);
  return static_cast<uint32_t>(packed);
}

UnpackedIndex unpack_index(const IndexLayout& l, uint32_t packed) {
  UnpackedIndex u;
  const uint64_t p = packed;
  u.x = static_cast<uint32_t>(p & ((uint64_t{1} << l.x_bits) - 1));
  u.y = static_cast<uint32_t>((p >> l.x_bits) & ((uint64_t{1} << l.y_bits) - 1));
  u.sample = static_cast<uint32_t>(p >> (l.x_bits + l.y_bits));
  return u;
}

uint32_t flat_sample_index(const std::vector<CoefficientAxis>& axes, std::span<const uint32_t> per_axis) {
  uint64_t flat = 0;
  for (size_t i = 2; i < axes.size() && i - 2 < per_axis.size(); ++i) flat = flat * axes[i].length + per_axis[i - 2];
  return static_cast<uint32_t>(flat);
}

// ------------------------------------------------------------------ view

BlockInfo CoefficientsView::block(size_t i) const {
  BlockRecord r = load_record<BlockRecord>(blocks_.data() + i * sizeof(BlockRecord));
  return BlockInfo{r.face, r.channel, r.first_entry, r.entry_count, r.scale};
}

std::optional<size_t> CoefficientsView::find_block(uint32_t face, uint32_t channel) const {
  size_t lo = 0;
  size_t hi = block_count_;
  const uint64_t key = (uint64_t{face} << 32) | channel;
  while (lo < hi) {
    size_t mid = lo + (hi - lo) / 2;
    BlockInfo b = block(mid);
    uint64_t k = (uint64_t{b.face} << 32) | b.channel;
    if (k == key) return mid;
    if (k < key) lo = mid + 1;
    else hi = mid;
  }
  return std::nullopt;
}

uint32_t CoefficientsView::entry_index(uint64_t i) const {
  return load_record<EntryRecord>(entries_.data() + i * sizeof(EntryRecord)).index;
}

int32_t CoefficientsView::entry_quantized(uint64_t i) const {
  return std::bit_cast<int32_t>(load_record<EntryRecord>(entries_.data() + i * sizeof(EntryRecord)).value_bits);
}

float CoefficientsView::entry_stored_value(uint64_t i) const {
  uint32_t bits = load_record<EntryRecord>(entries_.data() + i * sizeof(EntryRecord)).value_bits;
  if (encoding_ == EntryEncoding::Float32) return std::bit_cast<float>(bits);
  return static_cast<float>(std::bit_cast<int32_t>(bits));
}

// ---------------------------------------------------------------- parse

namespace {

// The header's counts and codes, before anything is allocated for them.
Status check_coefficients_header(const CoefficientsHeader& h, const std::string& where) {
  if (h.entry_encoding > static_cast<uint32_t>(EntryEncoding::ContextCoded))
    return bad(ErrorCode::Unsupported, where, "unknown entry encoding " + std::to_string(h.entry_encoding));
  if (h.channels == 0 || h.channels > limits::kMaxChannels)
    return bad(ErrorCode::InvalidData, where, "channel count " + std::to_string(h.channels) + " is not in 1..4");
  if (h.rank < 2 || h.rank > kMaxRank)
    return bad(ErrorCode::InvalidData, where, "rank " + std::to_string(h.rank) + " is not in 2..8");
  if (h.block_count > limits::kMaxBlocks)
    return bad(ErrorCode::LimitExceeded, where, std::to_string(h.block_count) + " blocks, above the limit of " +
                                                    std::to_string(limits::kMaxBlocks));
  if (h.entry_count > limits::kMaxEntries)
    return bad(ErrorCode::LimitExceeded, where, std::to_string(h.entry_count) + " entries, above the limit of " +
                                                    std::to_string(limits::kMaxEntries));
  if (h.decomposition > static_cast<uint32_t>(BlockDecomposition::Separable))
    return bad(ErrorCode::Unsupported, where, "unknown block decomposition " + std::to_string(h.decomposition));
  return ok_status();
}

// The block table and the entries, in the payload (float and paper
// storage) or expanded from the compact stream (which then owns them).
struct CoefficientArrays {
  std::span<const uint8_t> blocks, entries;
  std::shared_ptr<const std::vector<uint8_t>> expanded;
  uint64_t stored_bytes = 0;
};

// Arrays expanded from a coded stream, which the view then owns; the file
// holds compact_frame_bytes of them.
CoefficientArrays owned_arrays(ExpandedCoefficients ex, const CoefficientsHeader& h) {
  CoefficientArrays a;
  a.expanded = std::make_shared<const std::vector<uint8_t>>(std::move(ex.bytes));
  const std::span<const uint8_t> all(*a.expanded);
  a.blocks = all.subspan(0, uint64_t{h.block_count} * sizeof(BlockRecord));
  a.entries = all.subspan(ex.entries_offset, h.entry_count * sizeof(EntryRecord));
  a.stored_bytes = h.compact_frame_bytes;
  return a;
}

Result<CoefficientArrays> compact_arrays(std::span<const uint8_t> payload, const CoefficientsHeader& h,
                                         const std::string& where) {
  // Caps first: nothing is allocated for a size the header has not
  // justified against the limits and the stream's own length.
  if (h.compact_raw_bytes > limits::kMaxCompactRawBytes)
    return bad(ErrorCode::LimitExceeded, where, "compact stream declares " + std::to_string(h.compact_raw_bytes) +
                                                    " decompressed bytes, above the limit of " +
                                                    std::to_string(limits::kMaxCompactRawBytes));
  if (h.compact_raw_bytes < min_compact_raw_bytes(h.block_count, h.entry_count))
    return bad(ErrorCode::InvalidData, where, "compact stream of " + std::to_string(h.compact_raw_bytes) +
                                                  " bytes cannot hold " + std::to_string(h.block_count) + " blocks and " +
                                                  std::to_string(h.entry_count) + " entries");
  const uint64_t expanded = uint64_t{h.block_count} * sizeof(BlockRecord) + h.entry_count * sizeof(EntryRecord);
  if (expanded > limits::kMaxCompactExpandedBytes)
    return bad(ErrorCode::LimitExceeded, where, "compact coefficients expand to " + std::to_string(expanded) +
                                                    " bytes, above the limit of " +
                                                    std::to_string(limits::kMaxCompactExpandedBytes));
  if (h.entries_offset != 0)
    return bad(ErrorCode::InvalidData, where, "compact coefficients have a separate entries array");
  WTEX_TRY(check_array(payload, h.header_bytes, h.block_table_offset, h.compact_frame_bytes, 1, where,
                       "compact zstd frame"));
  auto raw = zstd_decompress(payload.subspan(h.block_table_offset, h.compact_frame_bytes), h.compact_raw_bytes, where);
  if (!raw) return raw.error();
  auto ex = expand_compact_stream(*raw, h.block_count, h.entry_count, where);
  if (!ex) return ex.error();
  return owned_arrays(std::move(ex.value()), h);
}

// The context-coded stream (§2.6.2) has no declared decompressed size: the
// header's counts bound what it may expand to, and the decoder stops as soon
// as the stream describes more than they say.
Result<CoefficientArrays> context_coded_arrays(std::span<const uint8_t> payload, const CoefficientsHeader& h,
                                               const CoefficientsView& v, const std::string& where) {
  const uint64_t expanded = uint64_t{h.block_count} * sizeof(BlockRecord) + h.entry_count * sizeof(EntryRecord);
  if (expanded > limits::kMaxCompactExpandedBytes)
    return bad(ErrorCode::LimitExceeded, where, "context-coded coefficients expand to " + std::to_string(expanded) +
                                                    " bytes, above the limit of " +
                                                    std::to_string(limits::kMaxCompactExpandedBytes));
  if (h.entries_offset != 0 || h.compact_raw_bytes != 0)
    return bad(ErrorCode::InvalidData, where, "context-coded coefficients declare an entries array or a raw size");
  WTEX_TRY(check_array(payload, h.header_bytes, h.block_table_offset, h.compact_frame_bytes, 1, where,
                       "context-coded stream"));
  auto ex = expand_tree_stream(payload.subspan(h.block_table_offset, h.compact_frame_bytes), v.axes(),
                               v.index_layout(), h.channels, h.block_count, h.entry_count, where);
  if (!ex) return ex.error();
  return owned_arrays(std::move(ex.value()), h);
}

Result<CoefficientArrays> payload_arrays(std::span<const uint8_t> payload, const CoefficientsHeader& h,
                                         const std::string& where) {
  WTEX_TRY(check_array(payload, h.header_bytes, h.block_table_offset, h.block_count, sizeof(BlockRecord), where,
                       "block table"));
  WTEX_TRY(check_array(payload, h.header_bytes, h.entries_offset, h.entry_count, sizeof(EntryRecord), where,
                       "entries"));
  CoefficientArrays a;
  a.blocks = payload.subspan(h.block_table_offset, uint64_t{h.block_count} * sizeof(BlockRecord));
  a.entries = payload.subspan(h.entries_offset, h.entry_count * sizeof(EntryRecord));
  a.stored_bytes = h.entry_count * sizeof(EntryRecord);
  return a;
}

// One block's entries [first, end): inside the block shape, finite, and
// sorted by decreasing magnitude (what the budget prefix relies on).
Status check_block_entries(std::span<const uint8_t> entries, EntryEncoding encoding, const IndexLayout& layout,
                           uint64_t first, uint64_t end, const std::string& at, const std::string& where) {
  double previous = 0;
  for (uint64_t e = first; e < end; ++e) {
    EntryRecord r = load_record<EntryRecord>(entries.data() + e * sizeof(EntryRecord));
    UnpackedIndex u = unpack_index(layout, r.index);
    if (u.x >= layout.x_length || u.y >= layout.y_length || u.sample >= layout.sample_count)
      return bad(ErrorCode::OutOfBounds, where,
                 at + "entry " + std::to_string(e) + " index " + std::to_string(r.index) + " = (x " +
                     std::to_string(u.x) + ", y " + std::to_string(u.y) + ", sample " + std::to_string(u.sample) +
                     ") is outside the block shape");
    bool finite = true;
    const double magnitude = stored_magnitude(encoding, r.value_bits, finite);
    if (!finite) return bad(ErrorCode::InvalidData, where, at + "entry " + std::to_string(e) + " value is not finite");
    if (e > first && magnitude > previous)
      return bad(ErrorCode::InvalidData, where,
                 at + "entry " + std::to_string(e) + " is larger in magnitude than the one before it");
    previous = magnitude;
  }
  return ok_status();
}

}  // namespace

// Every block: a channel in range, sorted by (face, channel) without
// repeats, entry ranges in bounds and in order, a positive scale, and its
// entries (check_block_entries).
Status CoefficientsView::check_blocks(const std::string& where) const {
  uint64_t previous_key = 0;
  uint64_t previous_end = 0;
  for (size_t bi = 0; bi < block_count_; ++bi) {
    BlockInfo b = block(bi);
    std::string at = "block " + std::to_string(bi) + " (face " + std::to_string(b.face) + ", channel " +
                     std::to_string(b.channel) + "): ";
    if (b.channel >= channels_)
      return bad(ErrorCode::OutOfBounds, where, at + "channel is not below the channel count " + std::to_string(channels_));
    uint64_t key = (uint64_t{b.face} << 32) | b.channel;
    if (bi > 0 && key <= previous_key)
      return bad(ErrorCode::InvalidData, where, at + "blocks are not sorted by (face, channel) without repeats");
    previous_key = key;
    uint64_t end = 0;
    if (!checked_add(b.first_entry, b.entry_count, end) || end > entry_count_)
      return bad(ErrorCode::OutOfBounds, where, at + "entry range [" + std::to_string(b.first_entry) + ", +" +
                                                    std::to_string(b.entry_count) + ") is past the " +
                                                    std::to_string(entry_count_) + " entries");
    if (b.first_entry < previous_end)
      return bad(ErrorCode::InvalidData, where, at + "entry range overlaps the previous block's");
    previous_end = end;
    // The scale multiplies every stored value; 0, negative or NaN would
    // silently erase or flip the block.
    if (!std::isfinite(b.scale) || b.scale <= 0.f)
      return bad(ErrorCode::InvalidData, where, at + "scale is not a positive number");
    WTEX_TRY(check_block_entries(entries_, encoding_, layout_, b.first_entry, end, at, where));
  }
  return ok_status();
}

Result<CoefficientsView> parse_coefficients(std::span<const uint8_t> payload, const std::string& where) {
  auto hr = load_payload_header<CoefficientsHeader>(payload, where);
  if (!hr) return hr.error();
  const CoefficientsHeader& h = *hr;
  WTEX_TRY(check_coefficients_header(h, where));
  CoefficientsView v;
  v.encoding_ = static_cast<EntryEncoding>(h.entry_encoding);
  v.channels_ = h.channels;
  v.decomposition_ = static_cast<BlockDecomposition>(h.decomposition);
  for (uint32_t i = 0; i < h.rank; ++i) {
    const CoefficientAxisRecord& r = h.axes[i];
    v.axes_.push_back(CoefficientAxis{r.length, r.original_length, r.levels, static_cast<WaveletId>(r.wavelet),
                                      (r.flags & kAxisPeriodic) != 0, static_cast<PaddingMode>(r.padding)});
    if ((r.flags & ~kAxisPeriodic) != 0)
      return bad(ErrorCode::Unsupported, where, "axis " + std::to_string(i) + " has unknown flags");
  }
  WTEX_TRY(validate_axes(v.axes_, where));
  auto layout = make_index_layout(v.axes_);
  if (!layout) return bad(layout.error().code(), where, layout.error().detail());
  v.layout_ = *layout;
  v.block_count_ = h.block_count;
  v.entry_count_ = h.entry_count;
  auto arrays = v.encoding_ == EntryEncoding::Compact        ? compact_arrays(payload, h, where)
                : v.encoding_ == EntryEncoding::ContextCoded ? context_coded_arrays(payload, h, v, where)
                                                             : payload_arrays(payload, h, where);
  if (!arrays) return arrays.error();
  v.blocks_ = arrays->blocks;
  v.entries_ = arrays->entries;
  v.expanded_ = std::move(arrays->expanded);
  v.stored_bytes_ = arrays->stored_bytes;
  WTEX_TRY(v.check_blocks(where));
  return v;
}

// ------------------------------------------------------------ serialize

namespace {

// A float32 block's entries in stored order: descending |value|, ties by
// index. False when two entries share a position.
bool append_float_entries(const CoefficientBlock& b, std::vector<EntryRecord>& entries) {
  std::vector<uint32_t> sorted_indices = b.indices;
  std::sort(sorted_indices.begin(), sorted_indices.end());
  if (std::adjacent_find(sorted_indices.begin(), sorted_indices.end()) != sorted_indices.end()) return false;
  std::vector<uint32_t> perm(b.indices.size());
  std::iota(perm.begin(), perm.end(), 0u);
  std::sort(perm.begin(), perm.end(), [&](uint32_t a, uint32_t c) {
    const double ma = std::fabs(static_cast<double>(b.values[a])), mc = std::fabs(static_cast<double>(b.values[c]));
    return ma != mc ? ma > mc : b.indices[a] < b.indices[c];
  });
  for (uint32_t i : perm) entries.push_back(EntryRecord{b.indices[i], std::bit_cast<uint32_t>(b.values[i])});
  return true;
}

// An int32 block's entries in stored order (entry_order.h). False when two
// entries share a position.
bool append_int_entries(const CoefficientBlock& b, std::vector<EntryRecord>& entries) {
  const size_t first = entries.size();
  for (size_t i = 0; i < b.indices.size(); ++i)
    entries.push_back(EntryRecord{b.indices[i], std::bit_cast<uint32_t>(b.quantized[i])});
  const std::span<EntryRecord> block(entries.data() + first, b.indices.size());
  order_by_index(block);
  for (size_t i = 1; i < block.size(); ++i)
    if (block[i].index == block[i - 1].index) return false;
  order_by_magnitude(block);
  return true;
}

// A compact block onto the stream, its entries in ascending index, the only
// order the stream uses: the encoder's blocks arrive in it, so the sort runs
// only for a block that does not. `scratch` holds one block's entries, never
// all of them. False when two entries share a position.
bool append_compact_block(const CoefficientBlock& b, const BlockRecord& record, std::vector<EntryRecord>& scratch,
                          CompactStreamWriter& stream) {
  scratch.clear();
  for (size_t i = 0; i < b.indices.size(); ++i)
    scratch.push_back(EntryRecord{b.indices[i], std::bit_cast<uint32_t>(b.quantized[i])});
  if (!strictly_ascending_index(scratch)) order_by_index(scratch);
  for (size_t i = 1; i < scratch.size(); ++i)
    if (scratch[i].index == scratch[i - 1].index) return false;
  stream.add_block(record, scratch);
  return true;
}

// A context-coded block onto its face's tree. The tree codes positions, not
// entries, so a position may appear once and a value must be nonzero; and
// the magnitude of INT32_MIN has no int32 to come back as.
Status append_tree_block(const CoefficientBlock& b, const BlockRecord& record, uint32_t channels,
                         std::vector<EntryRecord>& scratch, TreeStreamWriter& tree, const std::string& where) {
  const std::string at = "block of face " + std::to_string(b.face) + " channel " + std::to_string(b.channel);
  if (b.channel >= channels)
    return bad(ErrorCode::InvalidArgument, where, at + " is not below the channel count " + std::to_string(channels));
  scratch.clear();
  for (size_t i = 0; i < b.indices.size(); ++i) {
    if (b.quantized[i] == 0 || b.quantized[i] == INT32_MIN)
      return bad(ErrorCode::InvalidArgument, where, at + " has a value the context coder cannot hold (0 or INT32_MIN)");
    scratch.push_back(EntryRecord{b.indices[i], std::bit_cast<uint32_t>(b.quantized[i])});
  }
  if (!strictly_ascending_index(scratch)) order_by_index(scratch);
  for (size_t i = 1; i < scratch.size(); ++i)
    if (scratch[i].index == scratch[i - 1].index) return bad(ErrorCode::InvalidArgument, where, at + " repeats a position");
  tree.add_block(record, scratch);
  return ok_status();
}

}  // namespace

Result<std::vector<uint8_t>> serialize_coefficients(const CoefficientSet& set) {
  const std::string where = "coefficients (writing)";
  if (set.axes.size() < 2 || set.axes.size() > kMaxRank)
    return bad(ErrorCode::InvalidArgument, where, "rank " + std::to_string(set.axes.size()) + " is not in 2..8");
  const bool f32 = set.encoding == EntryEncoding::Float32;
  const bool compact = set.encoding == EntryEncoding::Compact;
  const bool context = set.encoding == EntryEncoding::ContextCoded;
  if (!f32 && !compact && !context && set.encoding != EntryEncoding::QuantizedInt32)
    return bad(ErrorCode::InvalidArgument, where, "unknown entry encoding");
  std::optional<TreeStreamWriter> tree;
  if (context) {
    if (set.channels == 0 || set.channels > limits::kMaxChannels)
      return bad(ErrorCode::InvalidArgument, where, "channel count " + std::to_string(set.channels) + " is not in 1..4");
    WTEX_TRY(validate_axes(set.axes, where));
    auto layout = make_index_layout(set.axes);
    if (!layout) return bad(layout.error().code(), where, layout.error().detail());
    tree.emplace(set.axes, *layout, set.channels);
  }

  std::vector<size_t> order(set.blocks.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const auto& x = set.blocks[a];
    const auto& y = set.blocks[b];
    return x.face != y.face ? x.face < y.face : x.channel < y.channel;
  });

  std::vector<BlockRecord> records;
  std::vector<EntryRecord> entries;  // the stored arrays; compact streams instead
  CompactStreamWriter stream;
  std::vector<EntryRecord> block_scratch;
  uint64_t entry_count = 0;
  records.reserve(set.blocks.size());
  for (size_t bi : order) {
    const CoefficientBlock& b = set.blocks[bi];
    const size_t n = b.indices.size();
    if ((f32 ? b.values.size() : b.quantized.size()) != n || (f32 ? !b.quantized.empty() : !b.values.empty()))
      return bad(ErrorCode::InvalidArgument, where, "block of face " + std::to_string(b.face) +
                                                        " has values that do not match its indices or encoding");
    if (n > UINT32_MAX) return bad(ErrorCode::LimitExceeded, where, "block has more than 2^32-1 entries");
    // NaN would break the sort's ordering below; the reader refuses it anyway.
    if (f32)
      for (float x : b.values)
        if (!std::isfinite(x))
          return bad(ErrorCode::InvalidArgument, where, "block of face " + std::to_string(b.face) +
                                                            " has a value that is not finite");
    records.push_back(BlockRecord{b.face, b.channel, entry_count, static_cast<uint32_t>(n), b.scale, 0});
    entry_count += n;
    if (context) {
      if (records.size() > 1 && records[records.size() - 2].face == b.face &&
          records[records.size() - 2].channel == b.channel)
        return bad(ErrorCode::InvalidArgument, where, "two blocks of face " + std::to_string(b.face) + " channel " +
                                                          std::to_string(b.channel));
      WTEX_TRY(append_tree_block(b, records.back(), set.channels, block_scratch, *tree, where));
      continue;
    }
    const bool unique = f32       ? append_float_entries(b, entries)
                        : compact ? append_compact_block(b, records.back(), block_scratch, stream)
                                  : append_int_entries(b, entries);
    // Duplicate positions would be summed by a decoder; refuse them here, where
    // the sort is done anyway, rather than in the reader.
    if (!unique)
      return bad(ErrorCode::InvalidArgument, where, "block of face " + std::to_string(b.face) + " channel " +
                                                        std::to_string(b.channel) + " repeats a position");
  }

  CoefficientsHeader h{};
  h.header_bytes = sizeof(CoefficientsHeader);
  h.entry_encoding = static_cast<uint32_t>(set.encoding);
  h.rank = static_cast<uint32_t>(set.axes.size());
  h.channels = set.channels;
  h.decomposition = static_cast<uint32_t>(set.decomposition);
  if (records.size() > limits::kMaxBlocks)
    return bad(ErrorCode::LimitExceeded, where, "too many blocks");
  h.block_count = static_cast<uint32_t>(records.size());
  h.entry_count = entry_count;
  for (size_t i = 0; i < set.axes.size(); ++i) {
    const CoefficientAxis& a = set.axes[i];
    h.axes[i] = CoefficientAxisRecord{a.length, a.original_length, a.levels, static_cast<uint8_t>(a.wavelet),
                                      static_cast<uint8_t>(a.periodic ? kAxisPeriodic : 0u),
                                      static_cast<uint8_t>(a.padding), 0};
  }
  PayloadBuilder builder(sizeof(CoefficientsHeader));
  if (context) {
    const std::vector<uint8_t> coded = tree->finish();
    h.block_table_offset = builder.append_array(coded);
    h.entries_offset = 0;
    h.compact_frame_bytes = coded.size();
    h.compact_raw_bytes = 0;
  } else if (compact) {
    const std::vector<uint8_t> raw = stream.finish();
    auto frame = zstd_compress(raw, set.zstd_level);
    if (!frame) return bad(frame.error().code(), where, frame.error().detail());
    h.block_table_offset = builder.append_array(*frame);
    h.entries_offset = 0;
    h.compact_frame_bytes = frame->size();
    h.compact_raw_bytes = raw.size();
    if (h.compact_raw_bytes > limits::kMaxCompactRawBytes)
      return bad(ErrorCode::LimitExceeded, where, "compact stream is above the reader's limit");
  } else {
    h.block_table_offset = builder.append_array(records);
    h.entries_offset = builder.append_array(entries);
  }
  builder.set_header(h);
  std::vector<uint8_t> out = builder.take();
  // The writer never emits what the reader would refuse.
  if (set.check_by_reading) {
    auto check = parse_coefficients(out, where);
    if (!check) return check.error();
  }
  return out;
}

}  // namespace wtex::container
