// Which decoded residual the atlas slots hold, and what a view must decode
// into them: the atlas-slot policy of Viewer::render, Vulkan-free so it is
// unit-tested alone (tests/runtime/headless/atlas_slots_test.cpp).
//
// A view blends up to a few grid samples (common/decode/view_interpolation.h).
// With per-sample slots a view blending at most kResidualSlots samples has
// each sample decoded on its own (weight 1) into a slot, and the draw sums
// the slots with the view's weights; a slot keeps its sample and the blocks
// decoded for it, so a view moving between the same two samples decodes
// nothing (or only blocks that turned to face the camera), and crossing to
// the next pair decodes one sample. A view where no slot holds either of its
// samples (a jump) gets its blend in one decode into slot 0, as fast as a
// view can be shown there; moving on between the same samples then decodes
// the two apart. Without per-sample slots (the Mallat decode, or turned off
// for a benchmark), and for views blending more samples, the view's blend is
// decoded into slot 0, again whenever the weights change.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "common/decode/view_interpolation.h"

namespace wtex::runtime {

// Slots of the residual atlas (runtime/gpu_container.h holds the images).
inline constexpr uint32_t kResidualSlots = 2;

// One decode a view needs: `weights` into atlas slot `slot`, for the
// visible blocks the slot does not hold yet.
struct SlotDecode {
  uint32_t slot = 0;
  std::vector<decode::GridWeight> weights;
  std::vector<uint32_t> blocks;  // never empty: a slot that lacks nothing needs no decode
};

struct SlotPlan {
  std::vector<SlotDecode> decodes;                   // in this order; report each with decoded() or failed()
  std::array<float, kResidualSlots> draw_weights{};  // what the draw multiplies each slot by
  uint32_t new_samples = 0;  // slots that started on a new grid sample or blend for this view
};

class AtlasSlots {
 public:
  // per_sample_slots: one grid sample per slot where a view allows it
  // (above); off: the view's blend in slot 0.
  AtlasSlots(uint32_t block_count, bool per_sample_slots);

  // What `weights` (the view's, zero weights included) need for the blocks
  // in `visible`. The slots take on their new contents at once; their
  // blocks count as decoded only once decoded() says so.
  SlotPlan plan(const std::vector<decode::GridWeight>& weights, std::span<const uint32_t> visible);
  // The decode ran: its slot now holds its blocks.
  void decoded(const SlotDecode& d);
  // The decode failed part-way: the slot holds nothing it can vouch for.
  void failed(uint32_t slot) { forget(slot); }
  void forget(uint32_t slot);
  void forget_all();

 private:
  // What one slot holds: nothing, one grid sample at weight 1, or a view's
  // blend; and, per block, whether it was decoded for that content.
  struct Slot {
    enum class Holds { Nothing, Sample, Blend } holds = Holds::Nothing;
    uint32_t sample = 0;                    // Holds::Sample
    std::vector<decode::GridWeight> blend;  // Holds::Blend
    std::vector<uint8_t> decoded;           // per block
  };
  bool holds_blend(const std::vector<decode::GridWeight>& weights) const;
  bool is_jump(const std::vector<decode::GridWeight>& used) const;
  void plan_per_sample(const std::vector<decode::GridWeight>& used, std::span<const uint32_t> visible, SlotPlan& out);
  void plan_blend(const std::vector<decode::GridWeight>& weights, std::span<const uint32_t> visible, SlotPlan& out);
  // Adds the decode of `weights` into `slot` for the visible blocks it lacks.
  void add_decode(uint32_t slot, std::vector<decode::GridWeight> weights, std::span<const uint32_t> visible,
                  SlotPlan& out);

  uint32_t block_count_ = 0;
  bool per_sample_ = true;
  std::array<Slot, kResidualSlots> slots_;
};

}  // namespace wtex::runtime
