#include "runtime/atlas_slots.h"

#include <algorithm>

namespace wtex::runtime {

AtlasSlots::AtlasSlots(uint32_t block_count, bool per_sample_slots)
    : block_count_(block_count), per_sample_(per_sample_slots) {}

void AtlasSlots::forget(uint32_t slot) {
  if (slot < kResidualSlots) slots_[slot] = Slot{};
}

void AtlasSlots::forget_all() {
  for (Slot& s : slots_) s = Slot{};
}

bool AtlasSlots::holds_blend(const std::vector<decode::GridWeight>& weights) const {
  const Slot& s0 = slots_[0];
  return s0.holds == Slot::Holds::Blend && s0.blend.size() == weights.size() &&
         std::equal(weights.begin(), weights.end(), s0.blend.begin(), [](const auto& a, const auto& b) {
           return a.flat_index == b.flat_index && a.weight == b.weight;
         });
}

// A view of several samples of which no slot holds one, and which slot 0's
// blend does not cover either.
bool AtlasSlots::is_jump(const std::vector<decode::GridWeight>& used) const {
  const Slot& s0 = slots_[0];
  bool held = false, blend_of_these = s0.holds == Slot::Holds::Blend;
  for (const decode::GridWeight& w : used) {
    for (const Slot& s : slots_) held |= s.holds == Slot::Holds::Sample && s.sample == w.flat_index;
    blend_of_these &= std::any_of(s0.blend.begin(), s0.blend.end(),
                                  [&](const decode::GridWeight& b) { return b.flat_index == w.flat_index; });
  }
  return used.size() > 1 && !held && !blend_of_these;
}

SlotPlan AtlasSlots::plan(const std::vector<decode::GridWeight>& weights, std::span<const uint32_t> visible) {
  SlotPlan out;
  std::vector<decode::GridWeight> used;  // a weight of 0 needs no slot
  for (const decode::GridWeight& w : weights)
    if (w.weight != 0.0f) used.push_back(w);
  if (per_sample_ && !used.empty() && used.size() <= kResidualSlots && !holds_blend(weights) && !is_jump(used))
    plan_per_sample(used, visible, out);
  else
    plan_blend(weights, visible, out);
  return out;
}

void AtlasSlots::plan_per_sample(const std::vector<decode::GridWeight>& used, std::span<const uint32_t> visible,
                                 SlotPlan& out) {
  // Keep the slots that hold a sample the view uses, give the others to
  // the samples no slot holds yet.
  int slot_of[kResidualSlots] = {-1, -1};
  bool taken[kResidualSlots] = {};
  for (size_t i = 0; i < used.size(); ++i)
    for (uint32_t k = 0; k < kResidualSlots; ++k)
      if (!taken[k] && slots_[k].holds == Slot::Holds::Sample && slots_[k].sample == used[i].flat_index) {
        slot_of[i] = int(k);
        taken[k] = true;
        break;
      }
  for (size_t i = 0; i < used.size(); ++i) {
    if (slot_of[i] >= 0) continue;
    for (uint32_t k = 0; k < kResidualSlots; ++k)
      if (!taken[k]) {
        slot_of[i] = int(k);
        taken[k] = true;
        slots_[k] = Slot{Slot::Holds::Sample, used[i].flat_index, {}, {}};
        ++out.new_samples;
        break;
      }
  }
  for (size_t i = 0; i < used.size(); ++i) {
    const uint32_t k = uint32_t(slot_of[i]);  // used.size() <= kResidualSlots: every sample got a slot
    add_decode(k, {{used[i].flat_index, 1.0f}}, visible, out);
    out.draw_weights[k] = used[i].weight;
  }
}

void AtlasSlots::plan_blend(const std::vector<decode::GridWeight>& weights, std::span<const uint32_t> visible,
                            SlotPlan& out) {
  if (!holds_blend(weights)) {
    slots_[0] = Slot{Slot::Holds::Blend, 0, weights, {}};
    ++out.new_samples;
  }
  add_decode(0, weights, visible, out);
  out.draw_weights[0] = 1.0f;
}

void AtlasSlots::add_decode(uint32_t slot, std::vector<decode::GridWeight> weights, std::span<const uint32_t> visible,
                            SlotPlan& out) {
  Slot& s = slots_[slot];
  if (s.decoded.size() != block_count_) s.decoded.assign(block_count_, 0);
  std::vector<uint32_t> missing;
  for (uint32_t b : visible)
    if (b < block_count_ && !s.decoded[b]) missing.push_back(b);
  if (missing.empty()) return;
  out.decodes.push_back({slot, std::move(weights), std::move(missing)});
}

void AtlasSlots::decoded(const SlotDecode& d) {
  Slot& s = slots_[d.slot];
  if (s.decoded.size() != block_count_) s.decoded.assign(block_count_, 0);
  for (uint32_t b : d.blocks) s.decoded[b] = 1;
}

}  // namespace wtex::runtime
