// The atlas-slot policy of Viewer::render (runtime/atlas_slots.h), without
// Vulkan: which decodes a sequence of views needs and with what weights the
// draw sums the slots.
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "runtime/atlas_slots.h"

namespace {
using wtex::decode::GridWeight;
using wtex::runtime::AtlasSlots;
using wtex::runtime::SlotPlan;

constexpr uint32_t kBlocks = 6;

std::vector<uint32_t> all_blocks() {
  std::vector<uint32_t> b(kBlocks);
  std::iota(b.begin(), b.end(), 0u);
  return b;
}

// Plans `weights` over every block and reports every decode as done.
SlotPlan show(AtlasSlots& slots, const std::vector<GridWeight>& weights,
              const std::vector<uint32_t>& visible = all_blocks()) {
  SlotPlan p = slots.plan(weights, visible);
  for (const auto& d : p.decodes) slots.decoded(d);
  return p;
}

TEST(AtlasSlots, ASampledViewDecodesItsSampleOnceAtWeightOne) {
  AtlasSlots slots(kBlocks, true);
  SlotPlan p = show(slots, {{4, 1.0f}});
  ASSERT_EQ(p.decodes.size(), 1u);
  EXPECT_EQ(p.decodes[0].slot, 0u);
  ASSERT_EQ(p.decodes[0].weights.size(), 1u);
  EXPECT_EQ(p.decodes[0].weights[0].flat_index, 4u);
  EXPECT_EQ(p.decodes[0].weights[0].weight, 1.0f);
  EXPECT_EQ(p.decodes[0].blocks, all_blocks());
  EXPECT_EQ(p.new_samples, 1u);
  EXPECT_EQ(p.draw_weights[0], 1.0f);
  EXPECT_EQ(p.draw_weights[1], 0.0f);
  // The same view again decodes nothing.
  p = show(slots, {{4, 1.0f}});
  EXPECT_TRUE(p.decodes.empty());
  EXPECT_EQ(p.new_samples, 0u);
  EXPECT_EQ(p.draw_weights[0], 1.0f);
}

TEST(AtlasSlots, MovingBetweenTwoHeldSamplesDecodesNothingAndCrossingDecodesOne) {
  AtlasSlots slots(kBlocks, true);
  show(slots, {{0, 1.0f}});
  // Between 0 and 1: only sample 1 is new, into the free slot.
  SlotPlan p = show(slots, {{0, 0.75f}, {1, 0.25f}});
  ASSERT_EQ(p.decodes.size(), 1u);
  EXPECT_EQ(p.decodes[0].slot, 1u);
  EXPECT_EQ(p.decodes[0].weights[0].flat_index, 1u);
  EXPECT_EQ(p.new_samples, 1u);
  EXPECT_EQ(p.draw_weights[0], 0.75f);
  EXPECT_EQ(p.draw_weights[1], 0.25f);
  // Further on between the same two: no decode, new draw weights.
  p = show(slots, {{0, 0.4f}, {1, 0.6f}});
  EXPECT_TRUE(p.decodes.empty());
  EXPECT_EQ(p.draw_weights[0], 0.4f);
  EXPECT_EQ(p.draw_weights[1], 0.6f);
  // Across to (1, 2): sample 1 keeps its slot, 2 replaces 0.
  p = show(slots, {{1, 0.9f}, {2, 0.1f}});
  ASSERT_EQ(p.decodes.size(), 1u);
  EXPECT_EQ(p.decodes[0].slot, 0u);
  EXPECT_EQ(p.decodes[0].weights[0].flat_index, 2u);
  EXPECT_EQ(p.draw_weights[1], 0.9f);
  EXPECT_EQ(p.draw_weights[0], 0.1f);
}

TEST(AtlasSlots, AJumpDecodesTheBlendOnceThenTheSamplesApart) {
  AtlasSlots slots(kBlocks, true);
  const std::vector<GridWeight> jump = {{7, 0.5f}, {8, 0.5f}};
  SlotPlan p = show(slots, jump);
  ASSERT_EQ(p.decodes.size(), 1u);
  EXPECT_EQ(p.decodes[0].slot, 0u);
  EXPECT_EQ(p.decodes[0].weights.size(), 2u);  // the blend itself
  EXPECT_EQ(p.draw_weights[0], 1.0f);
  EXPECT_EQ(p.draw_weights[1], 0.0f);
  // The very same view: the blend is held.
  EXPECT_TRUE(show(slots, jump).decodes.empty());
  // Moving on between the same samples: decoded apart, one per slot.
  p = show(slots, {{7, 0.25f}, {8, 0.75f}});
  ASSERT_EQ(p.decodes.size(), 2u);
  EXPECT_NE(p.decodes[0].slot, p.decodes[1].slot);
  EXPECT_EQ(p.new_samples, 2u);
  EXPECT_EQ(p.draw_weights[0] + p.draw_weights[1], 1.0f);
}

TEST(AtlasSlots, WithoutPerSampleSlotsEveryNewBlendIsDecodedIntoSlotZero) {
  AtlasSlots slots(kBlocks, false);
  SlotPlan p = show(slots, {{0, 1.0f}});
  ASSERT_EQ(p.decodes.size(), 1u);
  EXPECT_EQ(p.decodes[0].slot, 0u);
  p = show(slots, {{0, 0.5f}, {1, 0.5f}});
  ASSERT_EQ(p.decodes.size(), 1u);
  EXPECT_EQ(p.decodes[0].slot, 0u);
  EXPECT_EQ(p.new_samples, 1u);
  EXPECT_TRUE(show(slots, {{0, 0.5f}, {1, 0.5f}}).decodes.empty());
  EXPECT_EQ(show(slots, {{0, 0.4f}, {1, 0.6f}}).decodes.size(), 1u);  // new weights: decoded again
}

TEST(AtlasSlots, MoreSamplesThanSlotsBlendInSlotZero) {
  AtlasSlots slots(kBlocks, true);
  SlotPlan p = show(slots, {{0, 0.25f}, {1, 0.25f}, {2, 0.25f}, {3, 0.25f}});
  ASSERT_EQ(p.decodes.size(), 1u);
  EXPECT_EQ(p.decodes[0].slot, 0u);
  EXPECT_EQ(p.decodes[0].weights.size(), 4u);
  EXPECT_EQ(p.draw_weights[0], 1.0f);
}

TEST(AtlasSlots, BlocksThatTurnVisibleAreToppedUpAndAFailedDecodeIsForgotten) {
  AtlasSlots slots(kBlocks, true);
  SlotPlan p = show(slots, {{3, 1.0f}}, {0, 1, 2});
  ASSERT_EQ(p.decodes.size(), 1u);
  EXPECT_EQ(p.decodes[0].blocks, (std::vector<uint32_t>{0, 1, 2}));
  // The camera turned: blocks 2 and 3 visible, only 3 is missing.
  p = show(slots, {{3, 1.0f}}, {2, 3});
  ASSERT_EQ(p.decodes.size(), 1u);
  EXPECT_EQ(p.decodes[0].blocks, (std::vector<uint32_t>{3}));
  EXPECT_EQ(p.new_samples, 0u);  // a top-up, not a new sample
  // A decode that failed leaves its slot empty: the next view decodes it whole.
  p = slots.plan({{5, 1.0f}}, all_blocks());
  ASSERT_EQ(p.decodes.size(), 1u);
  slots.failed(p.decodes[0].slot);
  p = show(slots, {{5, 1.0f}});
  ASSERT_EQ(p.decodes.size(), 1u);
  EXPECT_EQ(p.decodes[0].blocks, all_blocks());
  EXPECT_EQ(p.new_samples, 1u);
  // forget_all (a new budget): everything is decoded again.
  slots.forget_all();
  EXPECT_EQ(show(slots, {{5, 1.0f}}).decodes.size(), 1u);
}

}  // namespace
