// One process's samples (cluster.h) as the stages see them: its own faces'
// samples, with the face flags and the valid-sample count of the whole
// encode, so that the container's atlas and the budget's raw bytes are the
// same on every process.
#pragma once

#include <cstdint>
#include <vector>

#include "encoder/core/sample_store.h"

namespace wtex::encoder {

class ShardSampleStore final : public SampleStore {
 public:
  // `observed`: one flag per face of the mesh, over every process.
  ShardSampleStore(const SampleStore& local, std::vector<uint8_t> observed, uint64_t valid_samples)
      : local_(local), observed_(std::move(observed)), valid_(valid_samples) {}

  size_t face_count() const override { return local_.face_count(); }
  bool face_observed(size_t face) const override { return observed_[face] != 0; }
  uint64_t valid_samples() const override { return valid_; }
  // Only for this process's faces: another's have no samples here.
  Status visit(size_t face, const SampleVisitor& visit) const override { return local_.visit(face, visit); }
  Status scatter(const ResidualContext& ctx, size_t face, const ChannelBlocks& blocks,
                 std::vector<uint8_t>& present) const override {
    return local_.scatter(ctx, face, blocks, present);
  }
  bool streams() const override { return local_.streams(); }
  bool in_memory() const override { return local_.in_memory(); }

 private:
  const SampleStore& local_;
  std::vector<uint8_t> observed_;
  uint64_t valid_;
};

}  // namespace wtex::encoder
