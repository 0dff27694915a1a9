// The residual decode of blocks stored with the Mallat (wavedecn)
// decomposition, for files written before the separable one
// (shaders/residual_decode.comp; docs/runtime.md, "Decode design"): per
// view a synthesis table of whole n-D rows (CPU, runtime/synthesis_table.h),
// then one workgroup per block contracts every entry of its budget prefix
// with it, O(entries × m²). It clears and writes atlas slot 0, every block.
#pragma once

#include "runtime/pipeline_util.h"
#include "runtime/residual_decoder.h"
#include "runtime/synthesis_table.h"
#include "shaders/runtime_layout.h"

namespace wtex::runtime {

class MallatDecoder : public ResidualDecoder {
 public:
  // ResidualDecoder::create checks the raw coefficients the decode reads.
  static Result<std::unique_ptr<MallatDecoder>> create(const Context& ctx, const GpuContainer& gpu,
                                                       const container::ContainerView& c);
  uint32_t slot_count() const override { return 1; }
  bool decodes_block_subsets() const override { return false; }
  Status set_budget(double fraction) override;
  // `slot` must be 0; every block is decoded whatever `blocks` holds.
  Result<uint64_t> prepare(uint32_t slot, const std::vector<decode::GridWeight>& weights,
                           const std::optional<std::vector<uint32_t>>& blocks) override;
  // Clears slot 0 (faces without blocks stay 0), then decodes.
  void record(VkCommandBuffer cb) const override;
  double last_table_ms() const override { return table_ms_; }
  std::string describe() const override { return "mallat (n-D table)"; }

 private:
  MallatDecoder(const Context& ctx, const GpuContainer& gpu) : ctx_(ctx), gpu_(gpu) {}
  Status create_pipeline(const container::ContainerView& c);
  void record_clear(VkCommandBuffer cb) const;

  const Context& ctx_;
  const GpuContainer& gpu_;
  const container::CoefficientsView* view_ = nullptr;
  std::optional<SynthesisTable> table_;
  Buffer table_buffer_, limits_;
  ComputePipeline pipeline_;
  DescriptorSet set_;
  gpu::DecodePush push_{};
  double table_ms_ = 0;
};

}  // namespace wtex::runtime
