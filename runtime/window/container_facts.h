// The overlay's "container" panel: method, ratio, bytes per section and the
// sampling axes, from the opened container alone.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/container/container_reader.h"

namespace wtex::runtime::window {

struct ContainerFacts {
  std::string file, method;
  uint64_t file_bytes = 0;
  // The container does not record the session's sample count, so the ratio
  // is against an upper bound of the raw data: every texel of every observed
  // face at every grid sample, 3 bytes each, over the file less its mesh.
  double ratio_upper_bound = 0;
  std::vector<std::pair<std::string, uint64_t>> sections;
  std::vector<std::string> axes;  // "turntable_deg: 36 samples, periodic, deg"
  uint64_t entries = 0, entry_bytes = 0, blocks = 0;
};

ContainerFacts container_facts(const container::ContainerView& c, const std::string& file, uint64_t file_bytes);

// Entries the budget keeps over all blocks (decode::budget_entry_count) and
// their size in the GPU entry buffer.
struct BudgetFootprint {
  uint64_t entries = 0, bytes = 0;
};
BudgetFootprint budget_footprint(const container::ContainerView& c, double budget);

}  // namespace wtex::runtime::window
