// The residual decode of blocks stored with the separable decomposition
// (shaders/patch_decode.comp; docs/runtime.md, "Decode design"): per view,
// the synthesis row of the sampling axes (CPU, runtime/sample_synthesis.h),
// then one invocation per (face, channel) block contracts the block's budget
// prefix with it and runs the m×m 2-D inverse. It writes any atlas slot and
// any subset of the blocks (those facing the camera). Entries are
// regrouped by sample once per budget (runtime/grouped_entries.h) unless
// grouping is off, and split into chunks of blocks that each fit one
// storage binding (runtime/entry_chunks.h), one dispatch per chunk.
// An atlas with mixed patch sides (docs/container.md §2.3) gets one
// pipeline per side (its own m and spatial levels; unrolled where a build
// exists) and one pass of dispatches per side over that side's blocks.
#pragma once

#include <optional>

#include "runtime/residual_decoder.h"
#include "runtime/entry_chunks.h"
#include "runtime/pipeline_util.h"
#include "runtime/sample_synthesis.h"
#include "shaders/runtime_layout.h"

namespace wtex::runtime {

class SeparableDecoder : public ResidualDecoder {
 public:
  // ResidualDecoder::create checks the raw coefficients a decode needs.
  static Result<std::unique_ptr<SeparableDecoder>> create(const Context& ctx, const GpuContainer& gpu,
                                                          const container::ContainerView& c,
                                                          const DecoderOptions& options);
  uint32_t slot_count() const override { return kResidualSlots; }
  bool decodes_block_subsets() const override { return true; }
  Status set_budget(double fraction) override;
  Result<uint64_t> prepare(uint32_t slot, const std::vector<decode::GridWeight>& weights,
                           const std::optional<std::vector<uint32_t>>& blocks) override;
  void record(VkCommandBuffer cb) const override;
  double last_table_ms() const override { return table_ms_; }
  std::string describe() const override;
  uint64_t fp16_clamped() const override { return fp16_clamped_; }

 private:
  SeparableDecoder(const Context& ctx, const GpuContainer& gpu) : ctx_(ctx), gpu_(gpu) {}
  Status create_buffers();
  Status create_chunks();
  Status create_pipelines(const container::ContainerView& c);
  Status create_pipeline(const container::ContainerView& c, uint32_t side);
  Status create_sets();
  // A descriptor set over `chunk`'s buffers, or over the raw entries
  // (ungrouped; null chunk).
  struct Chunk;
  Result<DescriptorSet> make_set(const Chunk* chunk) const;
  Status set_decode_list(const std::optional<std::vector<uint32_t>>& blocks);
  // The decode list in pass order (and chunk order within a pass); sets
  // each pass's ranges.
  std::vector<uint32_t> order_for_passes(std::vector<uint32_t> list);
  Status set_view(const std::vector<decode::GridWeight>& weights);
  Status group_entries(const std::vector<uint32_t>& limits);

  const Context& ctx_;
  const GpuContainer& gpu_;
  const container::CoefficientsView* view_ = nullptr;
  bool unrolled_ = false;  // every patch side has a build-time unrolled shader
  bool grouped_ = false;   // entries regrouped by sample (patch_decode.comp GROUPED)
  DecodePrecision precision_ = DecodePrecision::Fp32;
  uint64_t binding_bytes_ = 0;
  uint64_t fp16_clamped_ = 0;
  std::optional<double> budget_;  // the fraction the limits and grouped entries hold; empty until set
  std::optional<SampleSynthesis> row_;
  // Grouped: per chunk of blocks (chunk_plan_[k]) its blocks' records (a
  // slice of the block table, from block first_block), its per-sample
  // offsets, its grouped entries and its descriptor set.
  struct Chunk {
    Buffer blocks, sample_offsets, grouped_entries;
    DescriptorSet set;
  };
  std::vector<Chunk> chunks_;
  std::vector<EntryChunk> chunk_plan_;
  // One pass per patch side: its pipeline and its range of the decode list
  // (blocks of faces of that side), split by chunk when grouped: chunk k
  // decodes decode_list[list_begin[k] .. list_begin[k + 1]).
  struct SidePass {
    uint32_t side = 0;
    ComputePipeline pipeline;
    uint32_t list_begin = 0, list_end = 0;
    std::vector<uint32_t> chunk_begin;
  };
  std::vector<SidePass> passes_;
  std::vector<uint8_t> block_pass_;  // per block: the pass of its face's side
  Buffer row_buffer_, limits_, decode_list_;
  std::optional<std::vector<uint32_t>> uploaded_list_;  // what decode_list_ holds (nullopt: every block)
  bool list_uploaded_ = false;
  uint32_t decode_count_ = 0;
  uint32_t slot_ = 0;  // the atlas slot record() writes
  DescriptorSet set_;  // ungrouped: the one set
  gpu::PatchDecodePush push_{};
  double table_ms_ = 0;
};

}  // namespace wtex::runtime
