// GPU residual decode of the current view (shaders/residual_decode.comp):
// one workgroup per (face, channel) block, contracting the block's budget
// prefix with the view's synthesis table into the residual atlas.
#pragma once

#include <memory>

#include "runtime/gpu_container.h"
#include "runtime/synthesis_table.h"

namespace wtex::runtime {

class ResidualDecoder {
 public:
  // Needs c.coefficients; `gpu` must outlive the decoder.
  static Result<std::unique_ptr<ResidualDecoder>> create(const Context& ctx, const GpuContainer& gpu,
                                                         const container::ContainerView& c);
  // Entries per block for `fraction` of each block (decode::budget_entry_count).
  Status set_budget(double fraction);
  // Builds (CPU) and uploads the synthesis table of a view.
  Status set_view(const std::vector<decode::GridWeight>& weights);
  // Clears the residual atlas and dispatches the decode, with the barriers
  // that make the result visible to the fragment shader.
  void record(VkCommandBuffer cb) const;
  double last_table_ms() const { return table_ms_; }

 private:
  ResidualDecoder(const Context& ctx, const GpuContainer& gpu) : ctx_(ctx), gpu_(gpu) {}
  const Context& ctx_;
  const GpuContainer& gpu_;
  const container::CoefficientsView* view_ = nullptr;
  std::optional<SynthesisTable> table_;
  Buffer table_buffer_, limits_;
  VkOwner<VkDescriptorSetLayout> set_layout_;
  VkOwner<VkPipelineLayout> layout_;
  VkOwner<VkPipeline> pipeline_;
  VkOwner<VkDescriptorPool> pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  uint32_t push_[8] = {};
  double table_ms_ = 0;
};

}  // namespace wtex::runtime
