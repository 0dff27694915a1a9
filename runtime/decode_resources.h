// What the two residual decodes (runtime/separable_decoder.h,
// runtime/mallat_decoder.h) share: their common bindings
// (shaders/decode_layout.h), their device buffers, the per-block budget
// limits, and the barrier after a decode's atlas writes.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include "runtime/gpu_container.h"
#include "runtime/pipeline_util.h"

namespace wtex::runtime {

// The bindings both decode shaders declare (WTEX_DECODE_BLOCKS ..
// WTEX_DECODE_ATLAS_IMAGE), followed by a decode's own.
std::vector<BindingSpec> decode_bindings(std::initializer_list<BindingSpec> own);
// Writes those common bindings: `blocks` is the block table the shader
// reads (the container's, or one chunk's copy), `row` the view's synthesis
// row or table.
void write_common_bindings(const Context& ctx, VkDescriptorSet set, const GpuContainer& gpu, VkBuffer blocks,
                           VkBuffer limits, VkBuffer row);

// A device-local storage buffer of at least 16 bytes (a binding always has
// something behind it), filled later with update_buffer.
Result<Buffer> create_decode_buffer(const Context& ctx, uint64_t bytes, const std::string& name);

// Entries each block decodes under `fraction` of its entries
// (decode::budget_entry_count), uploaded into `limits`; InvalidArgument
// outside (0, 1].
Result<std::vector<uint32_t>> upload_budget_limits(const Context& ctx, const container::CoefficientsView& view,
                                                   uint32_t block_count, double fraction, const Buffer& limits);

// After the decode's dispatches: its atlas writes become visible to the
// draw's fetches and to read-backs.
void barrier_after_decode(VkCommandBuffer cb, const GpuContainer& gpu);

}  // namespace wtex::runtime
