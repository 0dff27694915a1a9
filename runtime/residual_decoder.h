// GPU residual decode of the current view. Two paths, chosen by the
// container's block decomposition (docs/runtime.md, "Decode design"):
//  - separable (shaders/patch_decode.comp): one invocation per (face,
//    channel) block contracts its budget prefix along the sampling axes with
//    the view's synthesis row, then runs the m×m 2-D inverse; O(entries)
//    plus one small inverse per block;
//  - Mallat (shaders/residual_decode.comp, files written before the
//    separable decomposition): one workgroup per block contracts every entry
//    with a per-view table of whole n-D synthesis rows; O(entries × m²).
#pragma once

#include <memory>
#include <optional>

#include "runtime/entry_chunks.h"
#include "runtime/gpu_container.h"
#include "runtime/pipeline_util.h"
#include "runtime/sample_synthesis.h"
#include "runtime/synthesis_table.h"

namespace wtex::runtime {

// Coefficient precision of the separable decode's entries on the GPU.
enum class DecodePrecision {
  Fp32,  // (packed index, float32) per entry, 8 bytes
  Fp16,  // patch position and the coefficient as binary16 in one uint, 4 bytes
};
// "fp32" / "fp16"; InvalidArgument names the option otherwise.
Result<DecodePrecision> parse_decode_precision(const std::string& name);

class ResidualDecoder {
 public:
  // Needs c.coefficients; `gpu` must outlive the decoder.
  // group_by_sample: let the separable path regroup entries by sample
  // (off: walk the raw entries in one binding, skipping zero weights).
  // Fp16 needs the grouped separable path and a patch position of at most
  // 16 bits; Unsupported otherwise (never a silent fp32 decode).
  // binding_bytes: the most bytes one storage binding of grouped entries or
  // offsets may hold; 0 means the device's maxStorageBufferRange. Larger
  // data is split into chunks of blocks (runtime/entry_chunks.h), each
  // decoded by its own dispatch; a smaller value splits sooner (tests).
  static Result<std::unique_ptr<ResidualDecoder>> create(const Context& ctx, const GpuContainer& gpu,
                                                         const container::ContainerView& c, bool group_by_sample = true,
                                                         DecodePrecision precision = DecodePrecision::Fp32,
                                                         uint64_t binding_bytes = 0);
  // Whether the decode create() picks for these coefficients reads the raw
  // entries and block table (Mallat, and separable without grouping); the
  // grouped separable decode uploads its own copies (UploadOptions).
  static bool reads_raw_coefficients(const container::CoefficientsView& c, bool group_by_sample) {
    return !(group_by_sample && c.decomposition() == container::BlockDecomposition::Separable);
  }
  // Entries per block for `fraction` of each block (decode::budget_entry_count).
  Status set_budget(double fraction);
  // Builds (CPU) and uploads the synthesis table (Mallat) or row (separable) of a view.
  Status set_view(const std::vector<decode::GridWeight>& weights);
  // Separable path only: decode just these blocks from now on (e.g. those of
  // faces that can face the camera); the others keep what they last held.
  // An empty optional restores "all blocks". InvalidArgument on the Mallat path.
  Status set_decode_list(const std::optional<std::vector<uint32_t>>& blocks);
  // The atlas slot record() writes, below kResidualSlots (packed: layer
  // slot; tiled: layers 3 slot .. 3 slot + 2). The Mallat path writes slot 0
  // only (InvalidArgument for another).
  Status set_slot(uint32_t slot);
  bool separable() const { return separable_; }
  // Separable path: the patch shape has a build-time unrolled shader.
  bool unrolled() const { return unrolled_; }
  // Separable path: entries regrouped by sample so a view visits only the
  // samples its synthesis row uses.
  bool grouped() const { return grouped_; }
  // Grouped path: the storage bindings the entries are split across (one
  // dispatch each); 1 when they fit one binding, 0 without grouping.
  size_t entry_chunk_count() const { return chunks_.size(); }
  DecodePrecision precision() const { return precision_; }
  // Fp16: coefficients of the current budget prefix beyond the half range,
  // clamped to ±65504 when packed (0 for Fp32).
  uint64_t fp16_clamped() const { return fp16_clamped_; }
  // Clears the residual atlas (Mallat path) and dispatches the decode, with
  // the barriers that make the result visible to the fragment shader.
  void record(VkCommandBuffer cb) const;
  double last_table_ms() const { return table_ms_; }

 private:
  ResidualDecoder(const Context& ctx, const GpuContainer& gpu) : ctx_(ctx), gpu_(gpu) {}
  Status create_table_path(const container::ContainerView& c);
  Status create_separable_path(const container::ContainerView& c);
  Status group_entries(const std::vector<uint32_t>& limits);
  Status create_pipeline(std::span<const uint32_t> spirv, std::span<const uint32_t> spec, uint32_t push_bytes,
                         size_t binding_count);
  // A descriptor set of the first binding_count bindings; bindings 7-9 hold
  // `chunk`'s buffers (the decode list's where the shader does not read them).
  struct Chunk;
  Result<DescriptorSet> make_set(size_t binding_count, const Chunk* chunk) const;
  Status create_chunks();
  const Context& ctx_;
  const GpuContainer& gpu_;
  const container::CoefficientsView* view_ = nullptr;
  bool separable_ = false;
  bool unrolled_ = false;
  bool grouped_ = false;             // separable: entries regrouped by sample (patch_decode.comp GROUPED)
  DecodePrecision precision_ = DecodePrecision::Fp32;
  uint64_t fp16_clamped_ = 0;
  // Grouped path: per chunk of blocks (chunk_plan_[k]) its offsets, entries and set.
  struct Chunk {
    // Its blocks' records (a slice of the block table, from block
    // first_block), its per-sample offsets and its grouped entries.
    Buffer blocks, sample_offsets, grouped_entries;
    DescriptorSet set;
  };
  std::vector<Chunk> chunks_;
  std::vector<EntryChunk> chunk_plan_;  // the blocks of chunks_[k]
  std::vector<uint32_t> list_begin_;  // chunk k decodes decode_list[list_begin_[k] .. list_begin_[k + 1])
  uint64_t binding_bytes_ = 0;
  uint32_t slot_ = 0;  // the atlas slot record() writes (set_slot)
  std::optional<SynthesisTable> table_;  // Mallat path
  std::optional<SampleSynthesis> row_;   // separable path
  Buffer table_buffer_, limits_, decode_list_;
  uint32_t decode_count_ = 0;
  VkOwner<VkDescriptorSetLayout> set_layout_;
  VkOwner<VkPipelineLayout> layout_;
  VkOwner<VkPipeline> pipeline_;
  DescriptorSet set_;  // the Mallat and ungrouped paths: one set
  std::vector<uint8_t> push_;
  double table_ms_ = 0;
};

}  // namespace wtex::runtime
