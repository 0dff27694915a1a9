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
  // The file less its mesh section (padded to the section alignment), the
  // bytes wtex-encode's and wtex-eval's ratio divides by.
  uint64_t bytes_without_mesh = 0;
  // Their raw bytes are the session's valid texel samples × 3, which the
  // container does not record: the ratio is known only with the session's
  // count (raw_bytes > 0).
  uint64_t raw_bytes = 0;
  std::vector<std::pair<std::string, uint64_t>> sections;
  std::vector<std::string> axes;  // "turntable_deg: 36 samples, periodic, deg"
  uint64_t entries = 0, entry_bytes = 0, blocks = 0;
};

ContainerFacts container_facts(const container::ContainerView& c, const std::string& file, uint64_t file_bytes);

// The overlay's ratio line: raw / bytes without the mesh as wtex-encode
// prints it when raw_bytes is known, otherwise where to get it.
std::string ratio_text(const ContainerFacts& f);

// Entries the budget keeps over all blocks (decode::budget_entry_count) and
// their size in the GPU entry buffer.
struct BudgetFootprint {
  uint64_t entries = 0, bytes = 0;
};
BudgetFootprint budget_footprint(const container::ContainerView& c, double budget);

}  // namespace wtex::runtime::window
