// EntryEncoding::ContextCoded (docs/container.md §2.6.2): each face's blocks
// as one significance tree over its coefficient tensor, every channel in the
// same tree, each decision coded by the adaptive binary range coder in a
// context of the subband, the node's size and what the other channels have
// at the same place; values as magnitudes and signs in contexts of the
// other channels' values there. The reader expands the stream into the same
// BlockRecord / EntryRecord arrays as the other encodings.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/container/binary_range_coder.h"
#include "common/container/coefficients_section.h"
#include "common/container/compact_coefficients.h"
#include "common/container/format.h"
#include "common/core/result.h"

namespace wtex::container {

struct TreeModel;  // the contexts, shared by the writer and the reader
struct TreeItem;

// Blocks arrive in strictly ascending (face, channel) order; a face's tree is
// written when the next face starts. Values must be nonzero int32 other than
// INT32_MIN, positions distinct within a block (the caller checks).
class TreeStreamWriter {
 public:
  TreeStreamWriter(const std::vector<CoefficientAxis>& axes, const IndexLayout& layout, uint32_t channels);
  ~TreeStreamWriter();
  TreeStreamWriter(TreeStreamWriter&&) noexcept;
  TreeStreamWriter& operator=(TreeStreamWriter&&) noexcept;

  void add_block(const BlockRecord& block, std::span<const EntryRecord> entries);
  std::vector<uint8_t> finish();

 private:
  void flush_face();
  std::unique_ptr<TreeModel> model_;
  std::unique_ptr<RangeEncoder> coder_ = std::make_unique<RangeEncoder>();
  std::vector<TreeItem> items_;  // the current face's entries, every channel
  std::vector<BlockRecord> face_blocks_;
  int64_t previous_face_ = -1;
  uint32_t previous_scale_bits_ = 0;
};

// Decodes a whole stream that must describe exactly block_count blocks and
// entry_count entries (InvalidData otherwise, Truncated when it ends early).
Result<ExpandedCoefficients> expand_tree_stream(std::span<const uint8_t> stream,
                                                const std::vector<CoefficientAxis>& axes, const IndexLayout& layout,
                                                uint32_t channels, uint32_t block_count, uint64_t entry_count,
                                                const std::string& where);

}  // namespace wtex::container
