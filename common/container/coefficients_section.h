// The coefficient blocks section: sparse wavelet coefficients of the n-D
// residual blocks, one block per (face, channel), each a tensor over
// (x, y, sampling axes...) (docs/container.md, "coefficients").
//
// Entries of a block are contiguous and sorted by descending magnitude, so
// any prefix of a block is a coarser approximation (the runtime's --budget)
// and one GPU invocation per block reads exactly that block's entries.
//
// An entry's packed index (uint32) holds, from the least significant bit:
//   x       : x_bits = bit_width(length(axis 0) - 1) bits
//   y       : y_bits = bit_width(length(axis 1) - 1) bits
//   sample  : the rest, the row-major (last axis fastest) flat index over the
//             sampling axes 2..rank-1, below the product of their lengths
// Positions are in the transformed (Mallat layout) tensor of padded lengths.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/core/result.h"

namespace wtex::container {

enum class EntryEncoding : uint32_t {
  Float32 = 0,         // uint32 index + float32 value (8 bytes)
  QuantizedInt32 = 1,  // uint32 index + int32 value, coefficient = value * block scale (the paper's 4 bytes)
  // Block table and int32 entries as one zstd-coded varint stream
  // (compact_coefficients.h); the reader expands it to the QuantizedInt32 layout.
  Compact = 2,
  // Block table and int32 entries as one significance tree per face, coded by
  // an adaptive binary range coder (coefficient_tree_codec.h); expanded alike.
  ContextCoded = 3,
};
const char* entry_encoding_name(EntryEncoding encoding);

// How a block's axes combine into one transform (docs/wavelet.md,
// "Decompositions"). Stored in the header's former reserved word, so files
// written before the field existed read as Mallat.
enum class BlockDecomposition : uint32_t {
  Mallat = 0,     // non-standard n-D over (x, y, sampling axes…)
  Separable = 1,  // 2-D Mallat over (x, y) ⊗ a 1-D transform along each sampling axis
};
const char* block_decomposition_name(BlockDecomposition d);  // "mallat" | "separable"

enum class WaveletId : uint8_t { None = 0, Haar = 1, Db2 = 2, Db4 = 4 };  // value = Daubechies N
enum class PaddingMode : uint8_t { None = 0, Zero = 1, Smooth = 2 };

struct CoefficientAxis {
  uint32_t length = 0;           // transform length (padded)
  uint32_t original_length = 0;  // before padding
  uint8_t levels = 0;            // length is a multiple of 2^levels
  WaveletId wavelet = WaveletId::Db2;
  bool periodic = false;  // transformed at its natural length, never padded
  PaddingMode padding = PaddingMode::None;
  bool operator==(const CoefficientAxis&) const = default;
};

// Bit layout of a packed index, derived from the axis lengths.
struct IndexLayout {
  uint32_t x_length = 0;
  uint32_t y_length = 0;
  uint32_t x_bits = 0;
  uint32_t y_bits = 0;
  uint64_t sample_count = 1;  // product of the sampling-axis lengths (1 for rank 2)
};

struct UnpackedIndex {
  uint32_t x = 0;
  uint32_t y = 0;
  uint32_t sample = 0;
  bool operator==(const UnpackedIndex&) const = default;
};

// LimitExceeded when x, y and the sample index cannot share 32 bits.
Result<IndexLayout> make_index_layout(const std::vector<CoefficientAxis>& axes);
// Caller guarantees x < x_length, y < y_length, sample < sample_count.
uint32_t pack_index(const IndexLayout& layout, uint32_t x, uint32_t y, uint32_t sample);
UnpackedIndex unpack_index(const IndexLayout& layout, uint32_t packed);
// Flat row-major sample index from one index per sampling axis.
uint32_t flat_sample_index(const std::vector<CoefficientAxis>& axes, std::span<const uint32_t> per_axis);

// ----- writing

struct CoefficientBlock {
  uint32_t face = 0;
  uint32_t channel = 0;
  float scale = 1.f;               // coefficient = stored value * scale
  std::vector<uint32_t> indices;   // packed
  std::vector<float> values;       // EntryEncoding::Float32
  std::vector<int32_t> quantized;  // QuantizedInt32, Compact and ContextCoded (nonzero)
};

struct CoefficientSet {
  EntryEncoding encoding = EntryEncoding::Float32;
  uint32_t channels = 3;
  BlockDecomposition decomposition = BlockDecomposition::Mallat;
  std::vector<CoefficientAxis> axes;  // rank 2..8
  std::vector<CoefficientBlock> blocks;
  int zstd_level = 15;  // EntryEncoding::Compact only
  // Whether serializing reads the result back as the reader would. Only a
  // size-search trial whose bytes are measured and never written turns it off.
  bool check_by_reading = true;
};

// Sorts blocks by (face, channel) and entries by descending magnitude (ties by
// index; compact entries by index), then validates the result exactly as the
// reader would (unless check_by_reading is off).
Result<std::vector<uint8_t>> serialize_coefficients(const CoefficientSet& set);

// ----- reading: a view into the payload bytes, nothing copied

struct BlockInfo {
  uint32_t face = 0;
  uint32_t channel = 0;
  uint64_t first_entry = 0;
  uint32_t entry_count = 0;
  float scale = 1.f;
};

class CoefficientsView {
 public:
  EntryEncoding encoding() const { return encoding_; }
  uint32_t channels() const { return channels_; }
  BlockDecomposition decomposition() const { return decomposition_; }
  const std::vector<CoefficientAxis>& axes() const { return axes_; }
  const IndexLayout& index_layout() const { return layout_; }

  size_t block_count() const { return block_count_; }
  BlockInfo block(size_t i) const;
  // Blocks are sorted by (face, channel): binary search.
  std::optional<size_t> find_block(uint32_t face, uint32_t channel) const;

  uint64_t entry_count() const { return entry_count_; }
  uint32_t entry_index(uint64_t i) const;
  // True when entries hold int32 values (QuantizedInt32, or Compact after expansion).
  bool entries_are_int32() const { return encoding_ != EntryEncoding::Float32; }
  int32_t entry_quantized(uint64_t i) const;  // entries_are_int32() only
  float entry_stored_value(uint64_t i) const;  // float value, or the int32 as float
  // Dequantized coefficient of entry i, which belongs to block b.
  float entry_value(const BlockInfo& b, uint64_t i) const { return entry_stored_value(i) * b.scale; }

  // The arrays, ready for a GPU upload as they are: BlockRecord[block_count]
  // and EntryRecord[entry_count] (format.h). For Compact they are the expanded
  // arrays the view owns, in the QuantizedInt32 layout (int32 value bits).
  std::span<const uint8_t> block_table_bytes() const { return blocks_; }
  std::span<const uint8_t> entry_bytes() const { return entries_; }
  // Bytes the entries (and, for Compact, the block table) take in the file.
  uint64_t stored_bytes() const { return stored_bytes_; }

 private:
  friend Result<CoefficientsView> parse_coefficients(std::span<const uint8_t>, const std::string&);
  // parse_coefficients' check of every block and entry against the header.
  Status check_blocks(const std::string& where) const;
  EntryEncoding encoding_ = EntryEncoding::Float32;
  uint32_t channels_ = 0;
  BlockDecomposition decomposition_ = BlockDecomposition::Mallat;
  std::vector<CoefficientAxis> axes_;
  IndexLayout layout_;
  size_t block_count_ = 0;
  uint64_t entry_count_ = 0;
  std::span<const uint8_t> blocks_;
  std::span<const uint8_t> entries_;
  uint64_t stored_bytes_ = 0;
  // Compact only: the expanded arrays. Shared, so copies of the view (and
  // the Container/ContainerView holding it) keep the spans valid.
  std::shared_ptr<const std::vector<uint8_t>> expanded_;
};

// Validates everything (shape, block table, every entry) in O(entries); the
// view points into `payload`, which must outlive it (Compact: the view owns
// the expanded arrays, which are checked exactly like stored ones).
Result<CoefficientsView> parse_coefficients(std::span<const uint8_t> payload, const std::string& where);

}  // namespace wtex::container
