// GPU residual decode of the current view, behind one small interface: the
// decode is chosen by the container's block decomposition (docs/runtime.md,
// "Decode design"):
//  - SeparableDecoder (runtime/separable_decoder.h, shaders/patch_decode.comp):
//    one invocation per (face, channel) block contracts its budget prefix
//    along the sampling axes with the view's synthesis row, then runs the
//    m×m 2-D inverse; O(entries) plus one small inverse per block; any
//    atlas slot, any subset of blocks;
//  - MallatDecoder (runtime/mallat_decoder.h, shaders/residual_decode.comp,
//    files written before the separable decomposition): one workgroup per
//    block contracts every entry with a per-view table of whole n-D
//    synthesis rows; O(entries × m²); atlas slot 0, every block.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/gpu_container.h"

namespace wtex::runtime {

// Coefficient precision of the separable decode's entries on the GPU.
enum class DecodePrecision {
  Fp32,  // (packed index, float32) per entry, 8 bytes
  Fp16,  // patch position and the coefficient as binary16 in one uint, 4 bytes
};
// "fp32" / "fp16"; InvalidArgument names the option otherwise.
Result<DecodePrecision> parse_decode_precision(const std::string& name);

struct DecoderOptions {
  // Let the separable decode regroup entries by sample (off: walk the raw
  // entries in one binding, skipping zero weights).
  bool group_by_sample = true;
  // Fp16 needs the grouped separable decode and a patch position of at most
  // 16 bits; Unsupported otherwise (never a silent fp32 decode).
  DecodePrecision precision = DecodePrecision::Fp32;
  // The most bytes one storage binding of grouped entries or offsets may
  // hold; 0 means the device's maxStorageBufferRange. Larger data is split
  // into chunks of blocks (runtime/entry_chunks.h), each decoded by its own
  // dispatch; a smaller value splits sooner (tests).
  uint64_t binding_bytes = 0;
};

class ResidualDecoder {
 public:
  // Needs c.coefficients; `gpu` must outlive the decoder. The decode of the
  // container's decomposition, at the full budget.
  static Result<std::unique_ptr<ResidualDecoder>> create(const Context& ctx, const GpuContainer& gpu,
                                                         const container::ContainerView& c,
                                                         const DecoderOptions& options = {});
  // Whether the decode create() picks for these coefficients reads the raw
  // entries and block table (Mallat, and separable without grouping); the
  // grouped separable decode uploads its own copies (UploadOptions).
  static bool reads_raw_coefficients(const container::CoefficientsView& c, bool group_by_sample);

  virtual ~ResidualDecoder() = default;
  // The atlas slots the decode can write (1: slot 0 only), and whether it
  // can decode a subset of the blocks (the others keep what they held).
  virtual uint32_t slot_count() const = 0;
  virtual bool decodes_block_subsets() const = 0;
  // Entries per block for `fraction` of each block (decode::budget_entry_count).
  virtual Status set_budget(double fraction) = 0;
  // Readies the next record(): `weights` into atlas `slot` (below
  // slot_count()) for at least `blocks` (every block when empty), building
  // and uploading the view's synthesis row or table on the CPU. Returns the
  // blocks the decode will write: a decode without subsets writes them all.
  virtual Result<uint64_t> prepare(uint32_t slot, const std::vector<decode::GridWeight>& weights,
                                   const std::optional<std::vector<uint32_t>>& blocks) = 0;
  // Dispatches the prepared decode, with the barriers that make the result
  // visible to the fragment shader and to read-backs.
  virtual void record(VkCommandBuffer cb) const = 0;
  // The CPU ms of the last prepare()'s synthesis row or table.
  virtual double last_table_ms() const = 0;
  // Which decode runs: "separable (unrolled, grouped)", "separable (loop,
  // raw entries)" and the other two combinations (with ", fp16" appended
  // under --precision fp16, and ", N bindings" when the grouped entries are
  // split across N storage bindings), or "mallat (n-D table)".
  virtual std::string describe() const = 0;
  // --precision fp16: coefficients of the current budget prefix beyond the
  // half range, clamped to ±65504 when packed (0 otherwise).
  virtual uint64_t fp16_clamped() const { return 0; }
};

}  // namespace wtex::runtime
